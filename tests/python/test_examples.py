"""The examples run as a user runs them, on a tiny budget."""

import os
import re
import subprocess
import sys
import tempfile
import unittest

from t2m_test_support import HYBRID, SOURCE


def run_example(name, *args):
    env = dict(os.environ)
    done = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", name),
                           *args], cwd=SOURCE, env=env, capture_output=True,
                          text=True, timeout=600)
    if done.returncode != 0:
        raise AssertionError(f"{name} failed:\n{done.stdout}\n{done.stderr}")
    return done.stdout


class ExamplesTest(unittest.TestCase):
    def test_train_ppo_runs_iterations_and_saves_the_actor(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "actor.pt")
            text = run_example("train_ppo.py", "--num-envs", "8", "--horizon",
                               "8", "--iterations", "2", "--out", out)
            self.assertEqual(len(re.findall(r"^iteration \d+: mean reward", text,
                                            re.M)), 2)
            self.assertGreater(os.path.getsize(out), 1000)

    def test_evaluate_policy_prints_the_table_and_plots(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "rs.png")
            text = run_example("evaluate_policy.py", HYBRID, "--lids", "cylinder",
                               "--agents", "2", "--steps", "120", "--out", out)
            self.assertRegex(text, r"cylinder: RS 0\.\d+ rad/step")
            with open(out, "rb") as png:
                self.assertEqual(png.read(8), b"\x89PNG\r\n\x1a\n")


if __name__ == "__main__":
    unittest.main()
