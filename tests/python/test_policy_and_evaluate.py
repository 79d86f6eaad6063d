"""tac2motion.evaluate against `tac2motion eval`, tac2motion.Policy against
the policy's own env, the TorchScript export against the C++ inference."""

import csv
import os
import tempfile
import unittest

import numpy as np

import tac2motion
from t2m_test_support import HYBRID, SOURCE, cli_error, run_cli


class EvaluateTest(unittest.TestCase):
    def test_matches_the_eval_command(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "eval.csv")
            run_cli("eval", "--policy", HYBRID, "--lid", "cylinder", "--agents",
                    "3", "--steps", "90", "--seed", "11", "--csv", path)
            with open(path) as f:
                rows = list(csv.DictReader(f))
        table = tac2motion.evaluate(policy=HYBRID, lids="cylinder", agents=3,
                                    steps=90, seed=11, trace=True)
        cyl = table["lids"]["cylinder"]
        row = next(r for r in rows if r["shape"] == "cylinder")
        self.assertAlmostEqual(cyl["rs"]["mean"], float(row["rs_mean"]), places=4)
        self.assertAlmostEqual(cyl["sr"]["mean"], float(row["sr_mean"]), places=4)
        self.assertEqual(cyl["lid_rotation"].shape, (3, 90))
        # The trace ends where RS says: RS = rotation / steps.
        self.assertAlmostEqual(cyl["lid_rotation"][:, -1].mean() / 90,
                               cyl["rs"]["mean"], places=5)
        self.assertGreater(cyl["rs"]["mean"], 0.02)  # the hybrid turns the lid

    def test_a_controller_by_name_and_the_choice_errors(self):
        self.assertIn("mpc", tac2motion.controllers())
        zero = tac2motion.evaluate(controller="zero", lids="square", agents=2,
                                   steps=20)
        self.assertEqual(zero["lids"]["square"]["sr"]["mean"], 0.0)
        self.assertLess(abs(zero["lids"]["square"]["rs"]["mean"]), 0.01)
        with self.assertRaisesRegex(ValueError, "exactly one of policy"):
            tac2motion.evaluate(agents=1)
        with self.assertRaisesRegex(ValueError, "^unknown lid shape 'triangle'"):
            tac2motion.evaluate(controller="zero", lids="triangle", agents=1)
        # Issue 60: the command line's ranges for every front end.
        with self.assertRaisesRegex(ValueError, r"^agents must be in \[1, 100000\]"):
            tac2motion.evaluate(controller="zero", agents=10**6, steps=1)
        with self.assertRaisesRegex(ValueError, r"^threads must be in \[1, 256\]"):
            tac2motion.evaluate(controller="zero", agents=1, steps=1, threads=10**5)


class PolicyTest(unittest.TestCase):
    def test_acts_in_its_own_env_in_batches_and_rows(self):
        policy = tac2motion.Policy(HYBRID)
        env = tac2motion.VectorEnv(policy=HYBRID, num_envs=3)
        obs, _ = env.reset(seed=4)
        self.assertEqual(policy.obs_dim, obs.shape[1])
        batch = policy.act(obs)
        self.assertEqual(batch.shape, (3, 22))
        self.assertTrue(np.all(np.abs(batch) <= 1.0))
        # One row alone and in a batch agree (to BLAS rounding).
        np.testing.assert_allclose(policy(obs[1]), batch[1], atol=1e-6)
        self.assertIn("lid", policy.config_yaml)
        with self.assertRaisesRegex(ValueError, "obs: expected shape"):
            policy.act(np.zeros((2, 7), np.float32))
        with self.assertRaisesRegex(ValueError, r"^obs: expected \[obs_dim\] or \[N, obs_dim\], got 0-d$"):
            policy.act(np.array(1.0, np.float32))

    def test_an_unreadable_file_is_the_command_lines_one_line(self):
        with tempfile.NamedTemporaryFile(suffix=".pt") as bad:
            bad.write(b"not a policy")
            bad.flush()
            expected = cli_error("policy", "info", bad.name)
            with self.assertRaises(RuntimeError) as caught:
                tac2motion.Policy(bad.name)
            self.assertEqual(str(caught.exception), expected)


class ExportTest(unittest.TestCase):
    def test_torchscript_module_acts_as_the_cpp_inference(self):
        import torch
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "policy_ts.pt")
            out, _ = run_cli("policy", "export", HYBRID, "--out", path)
            self.assertIn("TorchScript", out)
            module = torch.jit.load(path)
        policy = tac2motion.Policy(HYBRID)
        env = tac2motion.VectorEnv(policy=HYBRID, num_envs=4)
        obs, _ = env.reset(seed=9)
        rng = np.random.default_rng(0)
        checked = 0
        for _ in range(10):  # observations along a real rollout
            expected = policy.act(obs)
            got = module(torch.from_numpy(obs.copy())).detach().numpy()
            np.testing.assert_allclose(got, expected, atol=2e-6)
            checked += obs.shape[0]
            obs, *_ = env.step(np.clip(expected + 0.3 * rng.standard_normal(
                expected.shape), -1, 1).astype(np.float32))
        self.assertEqual(checked, 40)
        self.assertEqual(module.obs_dim, policy.obs_dim)
        self.assertEqual(module.config_yaml, policy.config_yaml)
        with self.assertRaisesRegex(Exception, "expected observations of"):
            module(torch.zeros(1, 5))

    # Issue 59: ONNX for a robot computer without libtorch, run here by
    # OpenCV's DNN module (python3-opencv) against the C++ inference.
    def test_onnx_graph_acts_as_the_cpp_inference_under_opencv(self):
        import cv2
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "policy.onnx")
            out, _ = run_cli("policy", "export", HYBRID, "--out", path)
            self.assertIn("agrees with TorchScript under OpenCV", out)
            self.assertEqual(sorted(os.listdir(tmp)), ["policy.onnx"])  # no temporaries
            net = cv2.dnn.readNetFromONNX(path)
        policy = tac2motion.Policy(HYBRID)
        env = tac2motion.VectorEnv(policy=HYBRID, num_envs=4)
        obs, _ = env.reset(seed=9)
        rng = np.random.default_rng(1)
        for _ in range(10):
            expected = policy.act(obs)
            net.setInput(obs.copy(), "obs")
            np.testing.assert_allclose(net.forward(), expected, atol=2e-5)
            obs, *_ = env.step(np.clip(expected + 0.3 * rng.standard_normal(
                expected.shape), -1, 1).astype(np.float32))


if __name__ == "__main__":
    unittest.main()
