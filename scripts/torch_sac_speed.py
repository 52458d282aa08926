#!/usr/bin/env python3
"""Env steps per second of a plain PyTorch SAC on the paper's T1, beside otec-crl's.

The independent implementation docs/performance.md measures otec-crl's SAC against: the same
networks (network.hidden, ReLU), minibatch, optimizers and Continual World's schedule as
`otec-crl train --methods sac` (docs/sac.md), written the usual way in PyTorch and stepped
through the same environment (otec_crl.make_env), on one thread. It then times
`otec-crl train --methods sac --threads 1` on the same steps and prints both rates.

    PYTHONPATH=build/python python3 scripts/torch_sac_speed.py [--steps 10000] [--hidden 256,256]

Needs Debian's python3-torch (not installed by scripts/setup.sh: it is a measurement, not a
dependency), and an optimized BLAS behind it (libopenblas0-pthread: Debian's torch takes its
BLAS from the system, and the reference one makes it ≈ 40× slower). Exit 0 on success, 1 when
otec-crl fails, 2 on bad input or a missing module.
"""

import argparse
import copy
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LOG_STD_MIN, LOG_STD_MAX = -20.0, 2.0


def mlp(nn, sizes):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i + 2 < len(sizes):
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)


def torch_sac(torch, env, steps, hidden, sac):
    """Trains SAC for `steps` env steps; returns the seconds it took."""
    nn = torch.nn
    obs_dim, act_dim = env.observation_space.shape[0], env.action_space.shape[0]
    actor = mlp(nn, [obs_dim, *hidden, 2 * act_dim])
    critics = [mlp(nn, [obs_dim + act_dim, *hidden, 1]) for _ in range(2)]
    targets = [copy.deepcopy(q) for q in critics]
    log_alpha = torch.tensor([sac["initial_log_alpha"]], requires_grad=True)
    actor_opt = torch.optim.Adam(actor.parameters(), lr=sac["learning_rate"])
    critic_opt = torch.optim.Adam([p for q in critics for p in q.parameters()], lr=sac["learning_rate"])
    alpha_opt = torch.optim.Adam([log_alpha], lr=sac["learning_rate"])
    target_entropy = -float(act_dim)
    size, batch = steps, sac["batch_size"]
    buf = {k: np.zeros((size, d), np.float32) for k, d in
           [("o", obs_dim), ("a", act_dim), ("r", 1), ("o2", obs_dim), ("d", 1)]}

    def policy(o):
        out = actor(o)
        mu, log_std = out[:, :act_dim], out[:, act_dim:].clamp(LOG_STD_MIN, LOG_STD_MAX)
        u = mu + log_std.exp() * torch.randn_like(mu)
        a = torch.tanh(u)
        logp = (-0.5 * ((u - mu) / log_std.exp()) ** 2 - log_std - 0.5 * np.log(2 * np.pi)).sum(1)
        logp -= (2 * (np.log(2) - u - torch.nn.functional.softplus(-2 * u))).sum(1)
        return a, logp

    def update(n):
        idx = np.random.randint(0, n, batch)
        o, a, r, o2, d = (torch.as_tensor(buf[k][idx]) for k in ("o", "a", "r", "o2", "d"))
        alpha = log_alpha.exp().detach()
        with torch.no_grad():
            a2, logp2 = policy(o2)
            x2 = torch.cat([o2, a2], 1)
            q_next = torch.min(targets[0](x2), targets[1](x2)).squeeze(1) - alpha * logp2
            y = r.squeeze(1) + sac["gamma"] * (1 - d.squeeze(1)) * q_next
        x = torch.cat([o, a], 1)
        q_loss = sum(0.5 * ((q(x).squeeze(1) - y) ** 2).mean() for q in critics)
        pi, logp = policy(o)
        xp = torch.cat([o, pi], 1)
        pi_loss = (alpha * logp - torch.min(critics[0](xp), critics[1](xp)).squeeze(1)).mean()
        alpha_loss = -(log_alpha * (logp.detach() + target_entropy)).mean()
        # The three losses' gradients at the same parameters, each to its own group.
        critic_opt.zero_grad()
        q_loss.backward()
        for p, g in zip(actor.parameters(), torch.autograd.grad(pi_loss, list(actor.parameters()))):
            p.grad = g
        alpha_opt.zero_grad()
        alpha_loss.backward()
        critic_opt.step()
        actor_opt.step()
        alpha_opt.step()
        with torch.no_grad():
            for q, t in zip(critics, targets):
                for p, pt in zip(q.parameters(), t.parameters()):
                    pt.mul_(sac["polyak"]).add_((1 - sac["polyak"]) * p)

    start = time.perf_counter()
    o, _ = env.reset(seed=42)
    for t in range(steps):
        if t < sac["start_steps"]:
            a = np.random.uniform(-1, 1, act_dim).astype(np.float32)
        else:
            with torch.no_grad():
                a = policy(torch.as_tensor(o[None, :]))[0][0].numpy()
        o2, r, terminated, truncated, _ = env.step(a)
        for k, v in (("o", o), ("a", a), ("r", r), ("o2", o2), ("d", float(terminated))):
            buf[k][t] = v
        o = env.reset()[0] if terminated or truncated else o2
        if t >= sac["update_after"] and t % sac["update_every"] == 0:
            for _ in range(sac["update_every"]):
                update(t + 1)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=10000, help="env steps of T1 (default 10000)")
    parser.add_argument("--hidden", default="256,256", help="hidden widths of every network (default 256,256)")
    parser.add_argument("--config", default=os.path.join(ROOT, "configs", "paper.yaml"))
    parser.add_argument("--binary", default=os.path.join(ROOT, "build", "otec-crl"))
    args = parser.parse_args()
    if args.steps < 1:
        print("torch_sac_speed: --steps must be positive", file=sys.stderr)
        sys.exit(2)
    try:
        hidden = [int(w) for w in args.hidden.split(",")]
    except ValueError:
        hidden = []
    if not hidden or min(hidden) < 1:
        print(f"torch_sac_speed: --hidden {args.hidden}: expected positive widths like 256,256", file=sys.stderr)
        sys.exit(2)
    try:
        import torch
        import otec_crl
    except ImportError as e:
        print(f"torch_sac_speed: {e} (python3-torch from Debian; otec_crl from build/python)", file=sys.stderr)
        sys.exit(2)
    torch.set_num_threads(1)
    torch.manual_seed(42)
    np.random.seed(42)
    experiment = otec_crl.Experiment(args.config)
    env = experiment.make_env("T1", "train")
    sac = dict(learning_rate=1e-3, batch_size=128, gamma=0.99, polyak=0.995, start_steps=10000,
               update_after=1000, update_every=50, initial_log_alpha=1.0)
    torch_seconds = torch_sac(torch, env, args.steps, hidden, sac)
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        run = subprocess.run([args.binary, "-q", "train", args.config, "--methods", "sac", "--tasks", "T1",
                              "--seeds", "42", "--threads", "1", "--set",
                              f"experiment.timesteps_per_task={args.steps}", "--set",
                              f"network.hidden=[{args.hidden}]", "--out", out],
                             capture_output=True, text=True)
        ours = time.perf_counter() - start
    if run.returncode != 0:
        print(f"torch_sac_speed: otec-crl failed:\n{run.stderr}", file=sys.stderr)
        sys.exit(1)
    print(f"PyTorch {torch.__version__} SAC: {args.steps} env steps in {torch_seconds:.1f} s, "
          f"{args.steps / torch_seconds:.0f} env steps/s")
    print(f"otec-crl SAC (the whole train command): {args.steps} env steps in {ours:.2f} s, "
          f"{args.steps / ours:.0f} env steps/s, {torch_seconds / ours:.1f}x")


if __name__ == "__main__":
    main()
