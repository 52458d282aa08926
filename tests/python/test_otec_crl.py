"""The Python module otec_crl: the Gymnasium contract, the regimes' arrays, checkpoints and
errors, against the C++ CLI (OTEC_CRL_BIN) and the repository's configs (OTEC_SOURCE_DIR).
Run by ctest (label python) with PYTHONPATH=build/python."""

import csv
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import otec_crl

SOURCE = os.environ.get("OTEC_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
BINARY = os.environ.get("OTEC_CRL_BIN", os.path.join(SOURCE, "build", "otec-crl"))
PAPER = os.path.join(SOURCE, "configs", "paper.yaml")
SMOKE = os.path.join(SOURCE, "configs", "smoke.yaml")
OPEN_CYCLE = os.path.join(SOURCE, "configs", "open_cycle.yaml")
PAPER_EXPERIMENT = otec_crl.Experiment(PAPER)
RUN = tempfile.TemporaryDirectory()  # one PPO+EWC run of configs/paper.yaml, trained once for the checkpoint tests
CHECKPOINT = os.path.join(RUN.name, "checkpoints", "ppo_ewc_l5000_s43", "after_T3.nc")


def setUpModule():
    subprocess.run([BINARY, "-q", "train", PAPER, "--methods", "ppo_ewc", "--seeds", "43", "--out", RUN.name,
                    "--force"], check=True, capture_output=True)


def tearDownModule():
    RUN.cleanup()


def cli_error(*args):
    """The one line the CLI prints for bad input, without its "otec-crl: error: " prefix."""
    run = subprocess.run([BINARY, *args], capture_output=True, text=True)
    assert run.returncode == 2, (run.returncode, run.stderr)
    lines = [line for line in run.stderr.splitlines() if line.startswith("otec-crl: error: ")]
    assert len(lines) == 1, run.stderr
    return lines[0][len("otec-crl: error: "):]


def run_episode(env, act):
    obs, info = env.reset()
    steps = [(obs, None, False, False, info)]
    while not (steps[-1][2] or steps[-1][3]):
        steps.append(env.step(act(steps[-1][0])))
    return steps


class Spaces(unittest.TestCase):
    def test_shapes_bounds_and_dtypes(self):
        env = PAPER_EXPERIMENT.make_env("T2")
        self.assertEqual(env.observation_space.shape, (4,))
        self.assertEqual(env.observation_space.dtype, np.float32)
        self.assertTrue(np.all(np.isneginf(env.observation_space.low)))
        self.assertTrue(np.all(np.isposinf(env.observation_space.high)))
        self.assertEqual(env.action_space.shape, (3,))
        self.assertEqual(env.action_space.dtype, np.float32)
        np.testing.assert_array_equal(env.action_space.low, [-1, -1, -1])
        np.testing.assert_array_equal(env.action_space.high, [1, 1, 1])
        self.assertIsNone(env.render_mode)
        self.assertIsNone(env.render())

    def test_cold_water_feature_widens_the_observation(self):
        env = otec_crl.make_env(PAPER, "T1", features__cold_water=True)
        self.assertEqual(env.observation_space.shape, (5,))
        obs, _ = env.reset()
        self.assertEqual(obs.shape, (5,))

    def test_action_samples_are_seeded_and_inside_the_box(self):
        env = PAPER_EXPERIMENT.make_env("T1")
        env.action_space.seed(7)
        first = [env.action_space.sample() for _ in range(50)]
        env.action_space.seed(7)
        again = [env.action_space.sample() for _ in range(50)]
        np.testing.assert_array_equal(first, again)
        self.assertTrue(all(env.action_space.contains(a) for a in first))
        self.assertGreater(np.ptp(np.array(first)), 1.5)  # spread over [-1, 1], not a constant
        self.assertFalse(env.action_space.contains(np.array([0, 0, 1.5], dtype=np.float32)))
        self.assertFalse(env.action_space.contains(np.zeros(4, dtype=np.float32)))
        self.assertTrue(env.observation_space.contains(env.reset()[0]))


class ResetStep(unittest.TestCase):
    def test_episode_walks_the_split_in_order_and_truncates_at_its_end(self):
        env = PAPER_EXPERIMENT.make_env("T3", "eval")
        arrays = PAPER_EXPERIMENT.regimes()["T3"]["eval"]
        steps = run_episode(env, lambda obs: np.zeros(3, dtype=np.float32))
        self.assertEqual(len(steps) - 1, arrays["size"])
        self.assertEqual(env.length, arrays["size"])
        for t, (obs, reward, terminated, truncated, info) in enumerate(steps[1:]):
            self.assertIsInstance(obs, np.ndarray)
            self.assertEqual(obs.dtype, np.float32)
            self.assertIsInstance(reward, float)
            self.assertIs(terminated, False)
            self.assertIs(truncated, t == arrays["size"] - 1)
            self.assertEqual(info["position"], t)
            self.assertEqual(info["date"], arrays["dates"][t])
            self.assertEqual(info["dt_hat"], arrays["dt_hat"][t])
            # the next sample's observation; after truncation the last one again
            np.testing.assert_array_equal(obs, arrays["observations"][min(t + 1, arrays["size"] - 1)])
        np.testing.assert_array_equal(steps[0][0], arrays["observations"][0])
        with self.assertRaisesRegex(RuntimeError, "call reset"):
            env.step(np.zeros(3))

    def test_step_before_reset_and_after_close_are_refused(self):
        env = PAPER_EXPERIMENT.make_env("T1")
        with self.assertRaisesRegex(RuntimeError, "call reset"):
            env.step(np.zeros(3))
        env.reset()
        env.close()
        with self.assertRaisesRegex(RuntimeError, "closed"):
            env.reset()

    def test_reset_with_a_seed_is_deterministic(self):
        env = PAPER_EXPERIMENT.make_env("T2")

        def first_steps(seed):
            obs, info = env.reset(seed=seed)
            draws = env.np_random.random(3)
            out = [obs]
            for _ in range(20):
                out.append(env.step(np.array([0.3, -0.2, 0.9]))[0])
            return np.array(out), draws

        a, da = first_steps(11)
        b, db = first_steps(11)
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(da, db)
        self.assertFalse(np.array_equal(da, first_steps(12)[1]))

    def test_options_position_starts_the_episode_there(self):
        env = PAPER_EXPERIMENT.make_env("T2", "eval")
        arrays = PAPER_EXPERIMENT.regimes()["T2"]["eval"]
        obs, info = env.reset(options={"position": 190})
        np.testing.assert_array_equal(obs, arrays["observations"][190])
        self.assertEqual(info["position"], 190)
        truncated = [env.step(np.zeros(3))[3] for _ in range(5)]
        self.assertEqual(truncated, [False, False, False, False, True])
        with self.assertRaisesRegex(otec_crl.InputError, "options.position: 195 is outside"):
            env.reset(options={"position": 195})

    def test_info_carries_the_controls_of_eq_3(self):
        env = PAPER_EXPERIMENT.make_env("T1")
        env.reset()
        _, reward, _, _, info = env.step(np.array([0.5, -1.5, -0.25], dtype=np.float64))
        self.assertEqual((info["f"], info["p"], info["tau"]), (0.75, 0.0, 0.375))  # affine map, clipped
        alpha = 0.0  # T1's flow penalty; β = 0 too
        self.assertAlmostEqual(info["power"], info["dt_hat"] * 0.75 * 0.375 - 0.1 * 0.75**2, places=12)
        self.assertAlmostEqual(reward, info["power"] - alpha * 0.75, places=12)

    def test_bad_actions_raise(self):
        env = PAPER_EXPERIMENT.make_env("T1")
        env.reset()
        with self.assertRaisesRegex(otec_crl.InputError, "action: expected 3 values, got 2"):
            env.step(np.zeros(2))
        with self.assertRaisesRegex(otec_crl.InputError, "action: component 1 is not finite"):
            env.step(np.array([0.0, np.nan, 0.0]))

    def test_open_cycle_plant_reports_its_kilowatts(self):
        env = otec_crl.make_env(OPEN_CYCLE, "T2", "eval")
        obs, _ = env.reset()
        _, reward, _, _, info = env.step(np.array([1.0, -0.5, 1.0]))  # a shallow flash: the turbine has a drop
        for key in ("warm_flow", "flash_depth", "cold_flow", "net_kw", "gross_kw", "pumping_kw", "vacuum_kw",
                    "fresh_water_m3_per_day", "warm", "cold"):
            self.assertIn(key, info)
        self.assertEqual((info["warm_flow"], info["flash_depth"], info["cold_flow"]), (1.0, 0.25, 1.0))
        # The vacuum compressor's load on the gas of the deaerated flows (plant.gas_release).
        self.assertGreater(info["vacuum_kw"], 0.0)
        self.assertAlmostEqual(info["net_kw"], info["gross_kw"] - info["vacuum_kw"] - info["pumping_kw"], places=9)
        self.assertGreater(info["gross_kw"], 0.0)
        self.assertGreater(info["fresh_water_m3_per_day"], 0.0)
        self.assertGreater(info["warm"], info["cold"])


class Parity(unittest.TestCase):
    def test_random_rollout_equals_the_cpp_env_bit_for_bit(self):
        env = PAPER_EXPERIMENT.make_env("T4", "train")
        env.action_space.seed(3)
        env.reset(seed=3)
        actions, rewards = [], []
        for t in range(env.length):
            a = env.action_space.sample()
            actions.append(a)
            rewards.append(env.step(a)[1])
        actions = np.array(actions)
        np.testing.assert_array_equal(np.array(rewards), env.rollout_rewards(actions))
        self.assertEqual(sum(rewards) / len(rewards), env.mean_reward(actions))

    def test_checkpoint_policy_reproduces_eval(self):
        with tempfile.TemporaryDirectory() as out:
            folder = os.path.dirname(CHECKPOINT)
            subprocess.run([BINARY, "eval", "--checkpoints", folder, "--all", "--out", out], check=True,
                           capture_output=True)
            with open(os.path.join(out, "rewards.csv"), newline="") as f:
                rows = list(csv.DictReader(f))
        c = otec_crl.load_checkpoint(CHECKPOINT)
        experiment = otec_crl.Experiment.from_checkpoint(c)
        for regime in experiment.regime_names:
            row = next(r for r in rows if r["trained_through"] == "T3" and r["task"] == regime)
            env = experiment.make_env(regime, "eval")
            rewards = [s[1] for s in run_episode(env, c.policy)[1:]]
            self.assertLess(abs(sum(rewards) / len(rewards) - float(row["avg_reward"])), 1e-6)
            # The batch policy over the split is the same actions.
            arrays = experiment.regimes()[regime]["eval"]
            self.assertLess(abs(env.mean_reward(c.policy(arrays["observations"])) - float(row["avg_reward"])), 1e-6)

    def test_the_layout_matters_row_major_weights_miss_eval(self):
        # A check that the parity can fail: the reading docs/checkpoints.md warns against.
        c = otec_crl.load_checkpoint(CHECKPOINT)
        arrays = PAPER_EXPERIMENT.regimes()["T2"]["eval"]
        env = PAPER_EXPERIMENT.make_env("T2", "eval")
        right = env.mean_reward(c.policy(arrays["observations"]))
        c.actor = [(w.ravel(order="F").reshape(w.shape, order="C"), b) for w, b in c.actor]
        self.assertGreater(abs(env.mean_reward(c.policy(arrays["observations"])) - right), 1e-3)


class Regimes(unittest.TestCase):
    def test_arrays_match_the_cli_feature_dump(self):
        regimes = otec_crl.regimes(PAPER)
        self.assertEqual(list(regimes), ["T1", "T2", "T3", "T4"])
        with tempfile.TemporaryDirectory() as out:
            path = os.path.join(out, "features.csv")
            subprocess.run([BINARY, "regimes", PAPER, "--out", out, "--features", path], check=True,
                           capture_output=True)
            with open(path, newline="") as f:
                rows = list(csv.DictReader(f))
            with open(os.path.join(out, "regimes.csv"), newline="") as f:
                table = {r["regime"]: r for r in csv.DictReader(f)}
        for name, regime in regimes.items():
            for split in ("train", "eval"):
                arrays = regime[split]
                mine = [r for r in rows if r["regime"] == name and r["split"] == split]
                self.assertEqual(len(mine), arrays["size"])
                self.assertEqual(arrays["features"].shape, (arrays["size"], 4))
                self.assertEqual(arrays["observations"].dtype, np.float32)
                for i in (0, arrays["size"] // 2, arrays["size"] - 1):
                    self.assertEqual(mine[i]["time"], arrays["dates"][i])
                    self.assertAlmostEqual(float(mine[i]["mean"]), arrays["features"][i, 0], places=9)
                    self.assertAlmostEqual(float(mine[i]["lat"]), arrays["lat"][i], places=9)
                    self.assertAlmostEqual(float(mine[i]["z_max"]), float(arrays["observations"][i, 3]), places=5)
            z = (regime["train"]["features"] - regime["standardization"]["mean"]) / regime["standardization"]["std"]
            np.testing.assert_allclose(regime["train"]["observations"], z, rtol=0, atol=1e-5)
            self.assertAlmostEqual(regime["eval"]["oracle"], float(table[name]["oracle_eval"]), places=9)
            self.assertAlmostEqual(regime["eval"]["random"], float(table[name]["random_eval"]), places=9)
            self.assertEqual(regime["eval"]["oracle"], sum(regime["eval"]["oracle_rewards"]) / regime["eval"]["size"])

    def test_arrays_are_read_only_views_that_outlive_their_experiment(self):
        arrays = otec_crl.Experiment(PAPER).regimes()["T1"]["train"]  # the Experiment is dropped here
        for key in ("observations", "dt_hat", "features", "lat"):
            self.assertFalse(arrays[key].flags.owndata, key)
            self.assertFalse(arrays[key].flags.writeable, key)
        with self.assertRaises(ValueError):
            arrays["dt_hat"][0] = 1.0
        self.assertTrue(np.all(np.isfinite(arrays["observations"])))
        self.assertEqual(arrays["observations"].shape, (arrays["size"], 4))


class Checkpoints(unittest.TestCase):
    def test_round_trip_from_a_fresh_training(self):
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([BINARY, "train", SMOKE, "--out", out, "--set", "experiment.seeds=[5]", "--set",
                            "experiment.methods=[ppo]"], check=True, capture_output=True)
            folder = os.path.join(out, "checkpoints", "ppo_l0_s5")
            names = sorted(os.listdir(folder))
            c = otec_crl.load_checkpoint(os.path.join(folder, names[-1]))
            self.assertEqual((c.method, c.lambda_, c.seed), ("ppo", 0.0, 5))
            self.assertEqual(c.trained_through, c.task_order[-1])
            self.assertEqual(c.config, open(os.path.join(out, "config.resolved.yaml")).read())
            # The R row eval computes from the checkpoint is the row train wrote for it.
            experiment = otec_crl.Experiment.from_checkpoint(c)
            for k, regime in enumerate(experiment.regime_names):
                obs = experiment.regimes()[regime]["eval"]["observations"]
                mean = experiment.make_env(regime, "eval").mean_reward(c.policy(obs))
                self.assertLess(abs(mean - c.rewards[-1][k]), 1e-6)

    def test_a_sac_checkpoint_reproduces_its_rows(self):
        # SAC's layout: the actor's last layer gives μ then log σ; two critics of [s; a].
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([BINARY, "train", SMOKE, "--out", out, "--set", "experiment.seeds=[5]", "--set",
                            "experiment.methods=[sac]", "--set", "sac.update_after=16", "--set", "sac.update_every=16",
                            "--set", "sac.start_steps=32", "--set", "sac.batch_size=16"], check=True,
                           capture_output=True)
            folder = os.path.join(out, "checkpoints", "sac_l0_s5")
            c = otec_crl.load_checkpoint(os.path.join(folder, sorted(os.listdir(folder))[-1]))
            self.assertEqual((c.method, c.learner), ("sac", "sac"))
            self.assertIsNone(c.log_std)
            self.assertEqual(c.actor[-1][0].shape, (2 * c.action_size, c.hidden[-1]))
            self.assertEqual(c.critics[1][0][0].shape, (c.hidden[0], c.observation_size + c.action_size))
            experiment = otec_crl.Experiment.from_checkpoint(c)
            for k, regime in enumerate(experiment.regime_names):
                obs = experiment.regimes()[regime]["eval"]["observations"]
                mean = experiment.make_env(regime, "eval").mean_reward(c.policy(obs))
                self.assertLess(abs(mean - c.rewards[-1][k]), 1e-6)

    def test_the_readme_layout_read_with_netcdf4(self):
        try:
            import netCDF4
        except ImportError:
            self.skipTest("python3-netcdf4 is not installed")
        c = otec_crl.load_checkpoint(CHECKPOINT)
        with netCDF4.Dataset(CHECKPOINT) as nc:
            flat = nc["parameters"][:].data
            np.testing.assert_array_equal(flat, c.parameters)
            np.testing.assert_array_equal(nc["log_std"][:].data, c.log_std)
            self.assertEqual(nc.log_std_offset, c.log_std_offset)
            self.assertEqual(nc.critic_offset, c.critic_offset)
            self.assertEqual(nc.config_yaml, c.config)
            np.testing.assert_array_equal(nc["standardization_mean"][:].data[1], c.standardization[1]["mean"])
            # The reading of docs/checkpoints.md: per layer "out x in", weight column-major then bias.
            offset = 0
            for (weight, bias), shape in zip(c.actor, nc.actor_layers.split(",")):
                rows, cols = (int(v) for v in shape.split("x"))
                w = flat[offset:offset + rows * cols].reshape((rows, cols), order="F")
                offset += rows * cols
                np.testing.assert_array_equal(w, weight)
                np.testing.assert_array_equal(flat[offset:offset + rows], bias)
                offset += rows
            self.assertEqual(offset, nc.log_std_offset)
        self.assertEqual([w.shape for w, _ in c.actor], [(256, 4), (256, 256), (3, 256)])
        self.assertEqual([w.shape for w, _ in c.critic], [(256, 4), (256, 256), (1, 256)])

    def test_a_file_that_is_not_a_checkpoint_raises_input_error(self):
        with self.assertRaisesRegex(otec_crl.InputError, "configs/paper.yaml"):
            otec_crl.load_checkpoint(PAPER)


class PlantLife(unittest.TestCase):
    """make_life_env: the plant's life through the Gymnasium API, against the C++ stepping and
    the committed results/plant_life (whose evaluation year of seed 42 is the env's life 42)."""

    CONFIG = os.path.join(SOURCE, "configs", "plant_life.yaml")
    RUN = np.array([0.0, 0.0, 0.5, 1.0], dtype=np.float32)  # f_w = f_c = 0.5, u_e = 0.75, clean after 60 days

    def test_spaces_and_episodes(self):
        env = otec_crl.make_life_env(self.CONFIG)
        self.assertEqual(env.observation_space.shape, (16 + 2 * 6,))
        self.assertEqual(env.observation_space.dtype, np.float32)
        self.assertEqual(env.action_space.shape, (4,))
        self.assertEqual(env.action_names, ["warm_flow", "cold_flow", "evaporator_pressure", "clean"])
        self.assertEqual(env.task_names, ["winter", "spring", "summer", "autumn"])
        obs, info = env.reset(seed=42)
        self.assertEqual(obs.dtype, np.float32)
        self.assertTrue(env.observation_space.contains(obs))
        self.assertEqual(info["life_seed"], 42)
        self.assertGreater(info["reading_warm"], 15.0)  # the first reading, not an empty one
        steps = 0
        while True:
            obs, reward, terminated, truncated, info = env.step(self.RUN)
            steps += 1
            self.assertFalse(terminated)
            if truncated:
                break
        self.assertEqual(steps, 336)  # life.episode_hours
        # The life goes on across episodes: the next one starts where the plant stands.
        obs, info = env.reset()
        self.assertEqual(info["hour"], 336)
        self.assertEqual(info["hours_since_cleaning"], 336)
        with self.assertRaises(RuntimeError):
            otec_crl.make_life_env(self.CONFIG).step(self.RUN)

    def test_python_steps_give_the_cpp_rollouts_rewards_bit_for_bit(self):
        env = otec_crl.make_life_env(self.CONFIG)
        rng = np.random.default_rng(5)
        actions = rng.uniform(-1, 1, size=(700, 4)).astype(np.float32)
        env.reset(seed=7)
        rewards = []
        for a in actions:
            _, reward, _, truncated, _ = env.step(a)
            rewards.append(reward)
            if truncated:
                env.reset()
        np.testing.assert_array_equal(np.array(rewards), env.rollout_rewards(actions, seed=7))
        # A seed is a life: the same seed the same sea, another seed another.
        first = [otec_crl.make_life_env(self.CONFIG).reset(seed=s)[1]["reading_warm"] for s in (7, 7, 8)]
        self.assertEqual(first[0], first[1])
        self.assertNotEqual(first[0], first[2])

    def test_otec_world_tasks_are_their_own_plants_with_the_task_one_hot(self):
        world = os.path.join(SOURCE, "configs", "otec_world.yaml")
        with self.assertRaisesRegex(otec_crl.InputError, "several sites"):
            otec_crl.make_life_env(world)
        names = otec_crl.make_life_env(world, task="tarawa").task_names
        kw = {}
        for index, task in enumerate(names):
            env = otec_crl.make_life_env(world, task=task)
            self.assertEqual(env.observation_space.shape, (16 + 2 * 6 + len(names),))
            obs, _ = env.reset(seed=42)
            # The task's one-hot ends the observation.
            np.testing.assert_array_equal(obs[-len(names):], np.eye(len(names), dtype=np.float32)[index])
            for _ in range(48):
                _, _, _, _, info = env.step(self.RUN)
            kw[task] = info["net_kwh"]
        # Martinique's 16 MW plant against Mini-OTEC's 50 kW barge at the same setpoints.
        self.assertGreater(kw["martinique"], 100 * kw["keahole_mini"])

    def test_life_42_is_the_evaluation_year_of_seed_42_in_the_committed_results(self):
        trace = {}
        with open(os.path.join(SOURCE, "results", "plant_life", "life_trace.csv")) as f:
            for r in csv.DictReader(f):
                if r["method"] == "esc_schedule" and r["seed"] == "42":
                    trace[int(r["hour"])] = r
        self.assertEqual(len(trace), 8760)
        env = otec_crl.make_life_env(self.CONFIG)
        _, info = env.reset(seed=42)
        for hour in range(8760):
            reading = info["reading_warm"]
            _, _, _, truncated, info = env.step(self.RUN)
            # The sea and the sensor do not depend on the controller.
            self.assertEqual(info["warm"], float(trace[hour]["warm_c"]), hour)
            self.assertEqual(info["cold"], float(trace[hour]["cold_c"]), hour)
            self.assertEqual(reading, float(trace[hour]["measured_warm_c"]), hour)
            if truncated:
                _, reset_info = env.reset()
                info.update(reading_warm=reset_info["reading_warm"])

    def test_a_task_runs_its_season_under_its_conditions(self):
        env = otec_crl.make_life_env(self.CONFIG, task="summer")
        _, info = env.reset(seed=42)
        self.assertEqual(info["task"], "summer")
        year = otec_crl.make_life_env(self.CONFIG)
        year.reset(seed=42)
        # Untreated summer water fouls 4e-6 m² K/W a day; the chlorinated winter 5.5e-8.
        for _ in range(48):
            _, _, _, _, summer = env.step(self.RUN)
            _, _, _, _, winter = year.step(self.RUN)
        self.assertAlmostEqual((summer["fouling"] - 1.5e-5) / (47 / 24), 4e-6, delta=1e-7)
        self.assertAlmostEqual((winter["fouling"] - 1.5e-5) / (47 / 24), 5.5e-8, delta=1e-8)
        self.assertGreater(summer["warm"], winter["warm"] + 3.0)
        with self.assertRaises(otec_crl.InputError) as e:
            otec_crl.make_life_env(self.CONFIG, task="monsoon")
        self.assertIn("task: 'monsoon' is not one of life.tasks", str(e.exception))
        with self.assertRaises(otec_crl.InputError) as e:
            otec_crl.make_life_env(life__cleaning_action="hourly")
        self.assertIn("life.cleaning_action", str(e.exception))

    def test_registered_with_gymnasium_when_it_is_importable(self):
        # Gymnasium is not a Debian package: a stand-in with its register/make contract
        # (entry points "module:function", keywords to the function) on the path.
        with tempfile.TemporaryDirectory() as stub:
            os.makedirs(os.path.join(stub, "gymnasium", "spaces"))
            with open(os.path.join(stub, "gymnasium", "__init__.py"), "w") as f:
                f.write(GYMNASIUM_STUB)
            with open(os.path.join(stub, "gymnasium", "spaces", "__init__.py"), "w") as f:
                f.write("from gymnasium import Box\n")
            script = ("import gymnasium, numpy as np, otec_crl\n"
                      "print(sorted(gymnasium.registry))\n"
                      f"life = gymnasium.make('otec_crl/PlantLife-v0', config={self.CONFIG!r}, task='spring')\n"
                      "obs, info = life.reset(seed=1)\n"
                      "print(type(life).__name__, obs.shape, info['task'])\n"
                      f"env = gymnasium.make('otec_crl/Otec-v0', config={SMOKE!r}, regime='T2')\n"
                      "print(type(env).__name__, env.reset(seed=0)[0].shape)\n")
            path = os.pathsep.join([stub, os.environ.get("PYTHONPATH", "")])
            run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                                 env=dict(os.environ, PYTHONPATH=path))
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertEqual(run.stdout.splitlines(), [
                "['otec_crl/Otec-v0', 'otec_crl/PlantLife-v0']", "LifeEnv (28,) spring", "OtecEnv (4,)"])


GYMNASIUM_STUB = """
import importlib
import numpy as np

registry = {}


class Env:
    def reset(self, *, seed=None, options=None):
        self.np_random = np.random.default_rng(seed)


class Box:
    def __init__(self, low, high, shape, dtype=np.float32):
        self.shape, self.dtype = tuple(shape), np.dtype(dtype)
        self.low, self.high = np.full(self.shape, low, self.dtype), np.full(self.shape, high, self.dtype)

    def contains(self, x):
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))


def register(id, entry_point, **kwargs):
    if id in registry:
        raise ValueError("already registered: " + id)
    registry[id] = (entry_point, kwargs.get("kwargs", {}))


def make(id, **kwargs):
    entry_point, defaults = registry[id]
    module, name = entry_point.split(":")
    return getattr(importlib.import_module(module), name)(**dict(defaults, **kwargs))
"""


class Errors(unittest.TestCase):
    def test_config_errors_carry_the_cli_message(self):
        with tempfile.TemporaryDirectory() as out:
            bad = os.path.join(out, "bad.yaml")
            with open(bad, "w") as f:
                f.write("ppo:\n  n_steps: 0\n")
            cases = [
                ((bad,), {}, ("regimes", bad)),
                ((PAPER,), {"ppo__gamma": 2}, ("regimes", PAPER, "--set", "ppo.gamma=2")),
                ((os.path.join(out, "missing.yaml"),), {}, ("regimes", os.path.join(out, "missing.yaml"))),
                ((PAPER,), {"ppo__gama": 0.9}, ("regimes", PAPER, "--set", "ppo.gama=0.9")),
            ]
            for args, overrides, cli in cases:
                with self.assertRaises(otec_crl.InputError) as caught:
                    otec_crl.make_env(*args, "T1", **overrides)
                self.assertEqual(str(caught.exception), cli_error(*cli))
                self.assertIsInstance(caught.exception, ValueError)

    def test_unknown_regime_and_split(self):
        with self.assertRaisesRegex(otec_crl.InputError, r"no regime 'T9' \(have: T1, T2, T3, T4\)"):
            PAPER_EXPERIMENT.make_env("T9")
        with self.assertRaisesRegex(otec_crl.InputError, "split: 'test' is not train or eval"):
            PAPER_EXPERIMENT.make_env("T1", "test")
        with self.assertRaisesRegex(ValueError, "render_mode"):
            PAPER_EXPERIMENT.make_env("T1", render_mode="human")


if __name__ == "__main__":
    unittest.main(verbosity=2)
