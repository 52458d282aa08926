"""otec-crl in Python: the OTEC environments with the Gymnasium API — one regime's monthly
samples, and the closed-cycle plant's life hour by hour —, the thermal regimes as numpy arrays,
and checkpoints with their policy (docs/python.md).

    import otec_crl
    env = otec_crl.make_env("configs/paper.yaml", "T2", split="eval")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    life = otec_crl.make_life_env()          # or gymnasium.make("otec_crl/PlantLife-v0")

With Gymnasium installed, importing otec_crl registers "otec_crl/Otec-v0" (make_env's
arguments as keywords) and "otec_crl/PlantLife-v0" (make_life_env's).

The environment, the regimes and the rewards are the C++ trainer's own (the extension
module ``otec_crl._core``); this file adds the Gymnasium surface and the policy.
"""

from __future__ import annotations

import os

import numpy as np

from . import _core
from ._core import InputError, RunError

__all__ = ["Box", "Checkpoint", "Experiment", "InputError", "LifeEnv", "OtecEnv", "RunError", "load_checkpoint",
           "make_env", "make_life_env", "regimes"]

try:
    import gymnasium
    from gymnasium.spaces import Box
    _EnvBase = gymnasium.Env
except ImportError:  # the same surface without gymnasium: shape, low, high, dtype, sample, contains
    gymnasium = None
    _EnvBase = object

    class Box:
        """A box in R^n, as gymnasium.spaces.Box: bounded axes sample uniformly, unbounded normally."""

        def __init__(self, low, high, shape, dtype=np.float32, seed=None):
            self.shape = tuple(shape)
            self.dtype = np.dtype(dtype)
            self.low = np.full(self.shape, low, dtype=self.dtype)
            self.high = np.full(self.shape, high, dtype=self.dtype)
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            bounded = np.isfinite(self.low) & np.isfinite(self.high)
            x = self.np_random.normal(size=self.shape)
            x[bounded] = self.np_random.uniform(self.low[bounded], self.high[bounded])
            return x.astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype) and
                    bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

        def __contains__(self, x):
            return self.contains(x)

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def _set_items(overrides):
    """make_env(..., env__plant="open_cycle") -> ["env.plant=open_cycle"], the CLI's --set."""
    items = []
    for key, value in overrides.items():
        if isinstance(value, bool):
            text = "true" if value else "false"
        elif isinstance(value, (list, tuple)):
            text = "[" + ", ".join(str(v) for v in value) + "]"
        else:
            text = str(value)
        items.append(key.replace("__", ".") + "=" + text)
    return items


class Experiment:
    """A config file (with --set style overrides) and the regimes it builds, loaded once.

    Keyword overrides name a config key with "__" for each dot: ``ppo__gamma=0.9``.
    Errors in the config raise InputError with the CLI's one-line message.
    """

    def __init__(self, config, **overrides):
        self.config_path = os.fspath(config)
        self._core = _core.Experiment(self.config_path, _set_items(overrides))

    @classmethod
    def from_checkpoint(cls, checkpoint):
        """The config a checkpoint was trained with (its stored text), as `otec-crl eval` uses it."""
        experiment = cls.__new__(cls)
        experiment.config_path = checkpoint.path
        experiment._core = _core.Experiment.from_text(checkpoint.config, checkpoint.path + " (stored config)")
        return experiment

    @property
    def regime_names(self):
        return self._core.regime_names

    @property
    def config_yaml(self):
        """The resolved config, every key with its value, as `otec-crl config` prints it."""
        return self._core.config_yaml

    def make_env(self, regime, split="train", render_mode=None):
        return OtecEnv(self, regime, split, render_mode)

    def regimes(self):
        """Per regime name: its arrays, references and statistics (see otec_crl.regimes)."""
        return {name: self._core.regime(name) for name in self.regime_names}


def _experiment(config, overrides):
    if isinstance(config, Experiment):
        if overrides:
            raise TypeError("overrides apply when loading a config; pass them to Experiment()")
        return config
    return Experiment(config, **overrides)


def make_env(config, regime, split="train", render_mode=None, **overrides):
    """The environment of one regime's split ("train" or "eval"), either plant (env.plant).

    `config` is a YAML path or an Experiment (to share one load between environments).
    An episode is one pass over the split's samples in order; it is truncated (never
    terminated) after the last one.
    """
    return _experiment(config, overrides).make_env(regime, split, render_mode)


def regimes(config, **overrides):
    """The config's regimes as numpy arrays, per regime name a dict of

    name, description, flow_penalty, pressure_penalty, standardization {mean, std (4,),
    cold_mean, cold_std}, stats (Table III), and per split "train" / "eval": size,
    features (n, 4) °C [mean, std, min, max], observations (n, obs) float32 as the agent
    sees them, dt_hat, warm, cold (°C), lat, lon, dates (ISO strings), oracle_rewards and
    random_rewards per sample, oracle and random (their means, as `otec-crl regimes`).
    The arrays are read-only views of the C++ data (dates and references are computed).
    """
    return _experiment(config, overrides).regimes()


class _NativeEnv(_EnvBase):
    """What both environments share: a C++ environment (``self._env``) behind the Gymnasium
    contract — step() only inside an episode, no rendering, close() releases it."""

    metadata = {"render_modes": []}

    def _seed(self, seed):
        """reset()'s seed seeds ``np_random``, as gymnasium.Env.reset does."""
        if gymnasium is not None:
            super().reset(seed=seed)
        elif seed is not None:
            self.np_random = np.random.default_rng(seed)

    def step(self, action):
        if self._ended:
            raise RuntimeError("step() after the episode ended (or before reset()): call reset()")
        obs, reward, terminated, truncated, info = self._open_env().step(action)
        self._ended = terminated or truncated
        return obs, reward, terminated, truncated, info

    def render(self):
        return None

    def close(self):
        self._env = None

    def _open_env(self):
        if self._env is None:
            raise RuntimeError("the environment is closed")
        return self._env


class OtecEnv(_NativeEnv):
    """Gymnasium environment over one regime split; see make_env.

    Observation: the standardized window features (and T_c with features.cold_water),
    float32. Action: one value in [-1, 1] per control of the plant (``action_names``: f, p,
    tau for the paper's plant; warm flow, flash depth, cold flow for the open cycle), clipped
    and mapped to controls by env.action_map. The dynamics are
    deterministic: reset's seed only seeds ``np_random``; options={"position": k} starts
    the episode at sample k.
    """

    def __init__(self, experiment, regime, split="train", render_mode=None):
        if render_mode is not None:
            raise ValueError(f"render_mode: {render_mode!r} is not supported; this environment draws nothing (None)")
        self.render_mode = None
        self.regime = regime
        self.split = split
        self.experiment = experiment
        self._env = experiment._core.env(regime, split)
        self.observation_space = Box(-np.inf, np.inf, shape=(self._env.observation_size,), dtype=np.float32)
        self.action_space = Box(-1.0, 1.0, shape=(self._env.action_size,), dtype=np.float32)
        self._ended = True
        if gymnasium is None:
            self.np_random = np.random.default_rng()

    @property
    def length(self):
        """Samples in the split: the episode's length in steps."""
        return self._env.length

    @property
    def plant(self):
        """env.plant: the plant table's entry this environment runs (docs/plant.md)."""
        return self._env.plant

    @property
    def action_names(self):
        """The plant's controls, in the action's order; step's info carries each by name."""
        return list(self._env.action_names)

    def reset(self, *, seed=None, options=None):
        self._seed(seed)
        position = int((options or {}).get("position", 0))
        obs, info = self._open_env().reset(position)
        self._ended = False
        return obs, info

    def rollout_rewards(self, actions):
        """The rewards of (n, 3) actions from sample 0, stepped in C++ without Python."""
        return self._open_env().rollout(actions)

    def mean_reward(self, actions):
        """`otec-crl eval`'s number for one action per sample: mean reward (Eq. 15)."""
        return self._open_env().mean_reward(actions)


class LifeEnv(_NativeEnv):
    """Gymnasium environment of the closed-cycle plant's life, hour by hour; see make_life_env.

    Observation: what the operator's SCADA shows (measured warm and deep water, last hour's
    gross and net kW, the setpoints in force, both pressures, hours since cleaning, a cleaning
    under way, hours since recalibration, the clock, life.history_hours of history), float32,
    on fixed scales. Action: warm flow, cold flow and evaporator pressure in [-1, 1] and the
    cleaning decision as life.cleaning_action reads it (at life.cleaning_hour once a day).
    Reward: the hour's net kWh / closed_cycle.reward_scale_kw, less life.trip_penalty for an
    hour the pumps ran while the cycle stalled. An episode is life.episode_hours, truncated,
    never terminated; the plant's life goes on across episodes. reset(seed=s) starts a new
    life: seed s's evaluation sea and sensor (the ones ``otec-crl life`` evaluates seed s on)
    and a freshly cleaned plant; reset() without a seed goes on with the same life.
    """

    action_names = ["warm_flow", "cold_flow", "evaporator_pressure", "clean"]

    def __init__(self, config=None, task=None, render_mode=None, **overrides):
        if render_mode is not None:
            raise ValueError(f"render_mode: {render_mode!r} is not supported; this environment draws nothing (None)")
        self.render_mode = None
        self.task = task
        path = None if config is None else os.fspath(config)
        self._env = _core.LifeEnv(path, _set_items(overrides), task or "")
        self.observation_space = Box(-np.inf, np.inf, shape=(self._env.observation_size,), dtype=np.float32)
        self.action_space = Box(-1.0, 1.0, shape=(len(self.action_names),), dtype=np.float32)
        self._ended = True
        self._life_seed = None
        if gymnasium is None:
            self.np_random = np.random.default_rng()

    @property
    def task_names(self):
        """life.tasks' names: the seasons make_life_env(task=...) can run alone."""
        return list(self._env.task_names)

    @property
    def config_yaml(self):
        """The resolved config, every key with its value, as `otec-crl config` prints it."""
        return self._env.config_yaml

    def reset(self, *, seed=None, options=None):
        self._seed(seed)
        if seed is None and self._life_seed is None:
            seed = 0  # the first life of an unseeded environment
        if seed is not None:
            self._life_seed = int(seed)
        obs, info = self._open_env().reset(seed)
        info["life_seed"] = self._life_seed
        self._ended = False
        return obs, info

    def rollout_rewards(self, actions, seed=0):
        """The rewards of (n, 4) actions through a new life of `seed` (episodes back to back),
        stepped in C++ without Python; this environment's own life is left as it is."""
        return self._open_env().rollout(actions, seed)


def make_life_env(config=None, task=None, render_mode=None, **overrides):
    """The closed-cycle plant's life hour by hour (docs/plant_life.md), from `config` (a YAML
    path such as configs/plant_life.yaml; None: that file's data and plant, the rest defaults) with
    --set style keyword overrides (``life__cleaning_action="interval"``). task=None runs the
    evaluation year(s), each hour under its season's conditions; a life.tasks name runs that
    season alone under its conditions.
    """
    return LifeEnv(config, task, render_mode, **overrides)


def _register_with_gymnasium():
    """gymnasium.make("otec_crl/Otec-v0", config=..., regime=...) and
    gymnasium.make("otec_crl/PlantLife-v0"), as users of every other benchmark expect."""
    if gymnasium is None:
        return
    registered = getattr(gymnasium, "registry", {})
    for env_id, entry_point in (("otec_crl/Otec-v0", "otec_crl:make_env"),
                                ("otec_crl/PlantLife-v0", "otec_crl:make_life_env")):
        if env_id not in registered:
            gymnasium.register(id=env_id, entry_point=entry_point)


class Checkpoint:
    """A checkpoint (after_<task>.nc) with the actor as numpy arrays and its policy.

    actor / critic: lists of (weight (out, in), bias (out,)) float32 per layer, cut from the
    flat `parameters` by the layout of docs/checkpoints.md; log_std (3,); standardization: per regime
    (the names in `regimes`) mean and std of the four features; config: the run's resolved
    YAML, as stored. A SAC checkpoint (`learner` "sac", docs/sac.md) has an actor whose last
    layer gives the mean then log σ, and two critics of [observation; action] (`critics`); its
    log_std is None (σ depends on the state).
    """

    def __init__(self, fields):
        self.__dict__.update(fields)
        if self.learner == "sac":
            self.actor, offset = _layers(self.parameters, self.observation_size, self.hidden, 2 * self.action_size, 0)
            self.log_std = None
            self.critics = []
            for _ in range(2):
                critic, offset = _layers(self.parameters, self.observation_size + self.action_size, self.hidden, 1,
                                         offset)
                self.critics.append(critic)
            self.critic = self.critics[0]
            end = offset
        else:
            self.actor, offset = _layers(self.parameters, self.observation_size, self.hidden, self.action_size, 0)
            self.log_std = self.parameters[offset:offset + self.action_size]
            self.log_std_offset = offset
            self.critic_offset = offset + self.action_size
            self.critic, end = _layers(self.parameters, self.observation_size, self.hidden, 1, self.critic_offset)
        if end != self.parameters.size:
            raise InputError(f"{self.path}: {self.parameters.size} parameters, the layout needs {end}")

    def policy(self, obs):
        """The deterministic action for one observation or a batch (n, obs): the Gaussian's
        mean, or tanh of it for a tanh_gaussian policy (`distribution`) and for SAC's."""
        x = np.asarray(obs, dtype=np.float32)
        activation = np.tanh if self.activation == "tanh" else (lambda z: np.maximum(z, np.float32(0)))
        for weight, bias in self.actor[:-1]:
            x = activation(x @ weight.T + bias)
        weight, bias = self.actor[-1]
        mean = (x @ weight.T + bias)[..., :self.action_size]
        return np.tanh(mean) if self.distribution == "tanh_gaussian" or self.learner == "sac" else mean

    def __repr__(self):
        return (f"Checkpoint({self.method} λ={self.lambda_:g} seed {self.seed}, "
                f"after {self.trained_through}, {self.path})")


def _layers(flat, inputs, hidden, outputs, offset):
    """Per layer, the weight (out x in, stored column-major) then the bias, back to back."""
    layers = []
    for width in list(hidden) + [outputs]:
        weight = flat[offset:offset + width * inputs].reshape((width, inputs), order="F")
        offset += width * inputs
        layers.append((weight, flat[offset:offset + width]))
        offset += width
        inputs = width
    return layers, offset


def load_checkpoint(path):
    """Reads a checkpoint file; raises InputError naming it if it is not one."""
    return Checkpoint(_core.checkpoint_fields(os.fspath(path)))


_register_with_gymnasium()
