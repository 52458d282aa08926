#!/usr/bin/env python3
"""The Python binding against the C++ trainer (docs/python.md).

1. Every checkpoint under --checkpoints: its deterministic policy (otec_crl.load_checkpoint,
   numpy) stepped through otec_crl.make_env on each regime's eval split must give the mean
   reward of `otec-crl eval`'s rewards.csv row to --tolerance (1e-6).
2. A seeded random-action rollout per regime and split through the binding's step() must
   give the C++ environment's rewards (Env.rollout, a loop in C++) and eval's mean
   (Env.mean_reward) bit for bit.

    PYTHONPATH=build/python python3 scripts/python_parity.py [--checkpoints results/paper/checkpoints]

Exit 0 when both hold, 1 when one does not, 2 on bad input.
"""

import argparse
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def import_module(build):
    sys.path.insert(0, os.path.join(build, "python"))
    try:
        import otec_crl
    except ImportError as e:
        sys.exit(f"python_parity: cannot import otec_crl from {build}/python ({e}); build it with scripts/setup.sh")
    return otec_crl


def eval_rows(binary, checkpoints):
    """`otec-crl eval --all` into a temporary folder: {(method, λ, seed, trained_through, cycle, task): reward}."""
    with tempfile.TemporaryDirectory() as out:
        run = subprocess.run([binary, "eval", "--checkpoints", checkpoints, "--all", "--out", out],
                             capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"python_parity: otec-crl eval failed:\n{run.stderr}")
        with open(os.path.join(out, "rewards.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
    return {(r["method"], float(r["lambda"]), int(r["seed"]), r["trained_through"], r.get("cycle", ""), r["task"]):
            float(r["avg_reward"]) for r in rows}


def episode_mean(env, act):
    """Mean reward of one episode from sample 0, summed in order as eval sums."""
    obs, _ = env.reset()
    total, steps, ended = 0.0, 0, False
    while not ended:
        obs, reward, terminated, truncated, _ = env.step(act(obs))
        total += reward
        steps += 1
        ended = terminated or truncated
    return total / steps, steps


def checkpoint_paths(directory):
    for folder, _, files in sorted(os.walk(directory)):
        for name in sorted(files):
            if name.startswith("after_") and name.endswith(".nc"):
                yield os.path.join(folder, name)


def policy_parity(otec_crl, binary, checkpoints, tolerance):
    expected = eval_rows(binary, checkpoints)
    worst, compared, failures = 0.0, 0, []
    for path in checkpoint_paths(checkpoints):
        c = otec_crl.load_checkpoint(path)
        experiment = otec_crl.Experiment.from_checkpoint(c)
        cycle = str(c.cycle) if c.cycle > 0 else ""
        for regime in experiment.regime_names:
            reward, _ = episode_mean(experiment.make_env(regime, "eval"), c.policy)
            key = (c.method, c.lambda_, c.seed, c.trained_through, cycle, regime)
            if key not in expected:
                failures.append(f"{path}: no eval row for {regime}")
                continue
            diff = abs(reward - expected[key])
            worst, compared = max(worst, diff), compared + 1
            if diff > tolerance:
                failures.append(f"{path} on {regime}: Python {reward!r}, eval {expected[key]!r} (|Δ| {diff:.3g})")
    print(f"policy parity: {compared} checkpoint × regime means, max |Python − eval| = {worst:.3g}"
          f" (tolerance {tolerance:g})")
    return failures


def random_rollout_parity(otec_crl, config, seed):
    failures, steps = [], 0
    experiment = otec_crl.Experiment(config)
    for regime in experiment.regime_names:
        for split in ("train", "eval"):
            env = experiment.make_env(regime, split)
            env.action_space.seed(seed)
            env.reset(seed=seed)
            actions, rewards, ended = [], [], False
            while not ended:
                a = env.action_space.sample()
                _, reward, terminated, truncated, _ = env.step(a)
                actions.append(a)
                rewards.append(reward)
                ended = terminated or truncated
            actions, rewards = np.array(actions), np.array(rewards)
            steps += len(rewards)
            native = env.rollout_rewards(actions)
            if not np.array_equal(rewards, native):
                n = int(np.sum(rewards != native))
                failures.append(f"{regime} {split}: {n} of {len(rewards)} step rewards differ from the C++ env's")
            if sum(rewards.tolist()) / len(rewards) != env.mean_reward(actions):
                failures.append(f"{regime} {split}: the mean differs from the C++ mean_reward")
    print(f"random rollout parity ({config}, seed {seed}): {steps} steps compared bit for bit")
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--checkpoints", default=os.path.join(ROOT, "results/paper/checkpoints"),
                        help="checkpoint directory (default: results/paper/checkpoints)")
    parser.add_argument("--config", default=os.path.join(ROOT, "configs/paper.yaml"),
                        help="config of the random rollouts (default: configs/paper.yaml)")
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="build directory (default: build)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the random actions (default: 0)")
    parser.add_argument("--tolerance", type=float, default=1e-6, help="policy parity tolerance (default: 1e-6)")
    args = parser.parse_args()
    binary = os.path.join(args.build, "otec-crl")
    for path, what in ((args.checkpoints, "--checkpoints"), (args.config, "--config"), (binary, "--build")):
        if not os.path.exists(path):
            print(f"python_parity: {what} {path}: no such file or directory", file=sys.stderr)
            return 2
    otec_crl = import_module(args.build)
    failures = policy_parity(otec_crl, binary, args.checkpoints, args.tolerance)
    failures += random_rollout_parity(otec_crl, args.config, args.seed)
    for f in failures:
        print("MISMATCH " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
