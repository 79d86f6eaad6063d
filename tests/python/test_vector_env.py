"""tac2motion.VectorEnv against the C++ env: values for the same seed,
reproducibility, auto-reset and timeouts, zero-copy views, errors."""

import re
import threading
import time
import unittest

import numpy as np

import tac2motion
from t2m_test_support import CONFIG, SOURCE, cli_error, run_cli


class VectorEnvTest(unittest.TestCase):
    def make(self, **kw):
        kw.setdefault("num_envs", 4)
        return tac2motion.VectorEnv(CONFIG, **kw)

    def test_shapes_dtypes_and_spaces(self):
        env = self.make()
        obs, info = env.reset(seed=1)
        self.assertEqual(obs.shape, (4, env.single_observation_space.shape[0]))
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(info["state"].shape, (4, env.state_dim))
        self.assertEqual(env.single_action_space.shape, (22,))
        self.assertAlmostEqual(env.policy_dt, 0.1, places=6)  # v2: 10 Hz
        obs, reward, terminated, truncated, info = env.step(
            np.zeros((4, 22), np.float32))
        self.assertEqual(reward.shape, (4,))
        self.assertEqual(terminated.dtype, np.bool_)
        self.assertEqual(set(info["reward_terms"]), set(env.reward_term_names))
        self.assertIn("rr", env.reward_term_names)
        # The weighted terms sum to the reward.
        total = sum(info["reward_terms"].values())
        np.testing.assert_allclose(total, reward, rtol=1e-4, atol=1e-5)

    def test_a_coupled_hand_takes_eighteen_actions(self):
        # hand.actuation coupled: one J0 action per FF..LF finger.
        env = self.make(num_envs=2, overrides={"hand.actuation": "coupled"})
        self.assertEqual(env.single_action_space.shape, (18,))
        env.reset(seed=1)
        env.step(np.zeros((2, 18), np.float32))
        with self.assertRaisesRegex(ValueError, "actions"):
            env.step(np.zeros((2, 22), np.float32))

    def test_matches_the_cpp_rollout_for_the_same_seed(self):
        out, _ = run_cli("env", "rollout", "--config", CONFIG, "--controller",
                         "zero", "--envs", "4", "--steps", "40", "--seed", "3")
        rotation = float(re.search(r"lid rotation per env: (\S+) rad", out).group(1))
        reward = float(re.search(r"mean reward/step (\S+):", out).group(1))
        line = re.search(r"mean reward/step \S+:(.*)", out).group(1).split()
        cli_terms = {k: float(v) for k, v in zip(line[::2], line[1::2])}
        env = self.make(seed=3)
        env.reset(seed=3)
        lid, rewards = np.zeros(4), []
        terms = {k: 0.0 for k in env.reward_term_names}
        for _ in range(40):
            _, r, _, _, info = env.step(np.zeros((4, 22), np.float32))
            lid += info["lid_delta"]
            rewards.append(r.copy())
            for k, v in info["reward_terms"].items():
                terms[k] += float(v.mean()) / 40
        self.assertAlmostEqual(lid.mean(), rotation, delta=6e-4)
        self.assertAlmostEqual(float(np.mean(rewards)), reward, delta=6e-5)
        self.assertGreaterEqual(len(cli_terms), 4)  # the non-zero terms
        for k, v in cli_terms.items():
            self.assertAlmostEqual(terms[k], v, delta=6e-5, msg=k)

    def test_a_random_action_rollout_is_reproducible(self):
        def rollout(seed):
            env = self.make(seed=seed)
            obs, _ = env.reset(seed=seed)
            rng = np.random.default_rng(7)
            trace = [obs.copy()]
            for _ in range(15):
                a = rng.uniform(-1, 1, (4, 22)).astype(np.float32)
                obs, r, _, _, _ = env.step(a)
                trace += [obs.copy(), r.copy()]
            return np.concatenate([t.ravel() for t in trace])
        a, b, c = rollout(5), rollout(5), rollout(6)
        np.testing.assert_array_equal(a, b)
        self.assertFalse(np.array_equal(a, c))

    def test_timeouts_auto_reset_and_keep_the_final_observation(self):
        # 3 policy steps of the config's (v2: 10 Hz) rate.
        env = self.make(overrides={"control.episode_seconds": 0.3})
        env.reset(seed=2)
        for step in range(3):
            obs, _, terminated, truncated, info = env.step(
                np.zeros((4, 22), np.float32))
        done = terminated | truncated
        self.assertTrue(truncated.all() or done.all())
        self.assertTrue(info["_final_observation"].all())
        self.assertEqual(info["episode"][0]["steps"], 3)
        # The row holds the next episode's first observation, not the last.
        self.assertFalse(np.array_equal(obs, info["final_observation"]))

    def test_outputs_are_read_only_views_unless_copied(self):
        env = self.make()
        obs, _ = env.reset(seed=1)
        self.assertFalse(obs.flags.writeable)
        with self.assertRaises(ValueError):
            obs[0, 0] = 1.0
        first = obs.copy()
        env.step(np.full((4, 22), 0.5, np.float32))
        self.assertFalse(np.array_equal(first, obs))  # the view follows the env
        copied = self.make(copy=True)
        o, _ = copied.reset(seed=1)
        self.assertTrue(o.flags.writeable)

    def test_the_gil_is_released_while_stepping(self):
        # Another Python thread runs inside step(): its clock readings fall
        # in the middle of a step's interval, which a held GIL forbids.
        env = tac2motion.VectorEnv(CONFIG, num_envs=128, num_threads=1)
        env.reset(seed=1)
        actions = np.zeros((128, 22), np.float32)
        stamps, stop = [], threading.Event()

        def tick():
            while not stop.is_set():
                stamps.append(time.perf_counter())
                time.sleep(0.0005)
        ticker = threading.Thread(target=tick)
        ticker.start()
        try:
            inside = 0
            for _ in range(5):
                t0 = time.perf_counter()
                env.step(actions)
                t1 = time.perf_counter()
                self.assertGreater(t1 - t0, 0.01)  # long enough to tell
                lo, hi = t0 + 0.25 * (t1 - t0), t0 + 0.75 * (t1 - t0)
                inside += sum(lo < t < hi for t in stamps)
        finally:
            stop.set()
            ticker.join()
        self.assertGreater(inside, 0)

    def test_bad_actions_are_value_errors_naming_the_problem(self):
        env = self.make()
        env.reset(seed=1)
        with self.assertRaisesRegex(ValueError, r"^actions: expected shape \(4, 22\), got \(4, 5\)$"):
            env.step(np.zeros((4, 5), np.float32))
        bad = np.zeros((4, 22), np.float32)
        bad[2, 7] = np.nan
        with self.assertRaisesRegex(ValueError, r"non-finite value .* row 2, column 7"):
            env.step(bad)

    def test_config_errors_are_the_command_lines_one_line(self):
        expected = cli_error("env", "rollout", "--config", CONFIG, "--set",
                             "lid.radius=-1", "--steps", "1")
        with self.assertRaises(ValueError) as caught:
            self.make(overrides=["lid.radius=-1"])
        self.assertEqual(str(caught.exception), expected)
        self.assertNotIn("\n", expected)
        with self.assertRaisesRegex(ValueError, "no such file"):
            tac2motion.VectorEnv(SOURCE + "/configs/none.yaml")
        with self.assertRaisesRegex(ValueError, "not a string"):
            self.make(overrides="lid.radius=0.03")

    # Issue 60: the CLI's limits in Python too, and named errors.
    def test_the_command_lines_limits_and_named_errors(self):
        with self.assertRaisesRegex(ValueError, r"^num_threads must be in \[1, 256\], got 100000$"):
            self.make(num_threads=100000)
        with self.assertRaisesRegex(ValueError, r"^num_envs must be in \[1, 100000\], got 1000000$"):
            self.make(num_envs=10**6)
        with self.assertRaisesRegex(TypeError, "^VectorEnv: num_envs must be an int, got str$"):
            self.make(num_envs="4")
        with self.assertRaisesRegex(ValueError, "seed must be >= 0"):
            self.make(seed=-1)
        env = self.make()
        env.close()
        self.assertEqual(repr(env), "tac2motion.VectorEnv(closed)")
        for call in (lambda: env.reset(seed=0), lambda: env.step(np.zeros((4, 22))),
                     lambda: env.physics_resets):
            with self.assertRaisesRegex(RuntimeError, "^VectorEnv is closed"):
                call()


if __name__ == "__main__":
    unittest.main()
