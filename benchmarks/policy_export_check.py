#!/usr/bin/python3
"""The TorchScript export against the C++ inference, on observations of a
real rollout in each policy's own env: the largest action difference, and
the median time of a 16-row batch through each.

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/policy_export_check.py \
        models/tac2motion_hybrid_cylinder.pt models/baseline_cylinder.pt
"""

import argparse
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np
import torch

import tac2motion


def median_ms(fn, calls=200, repeats=5):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        times.append((time.perf_counter() - start) / calls * 1e3)
    return statistics.median(times)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("policies", nargs="+")
    p.add_argument("--program", default="build/apps/tac2motion")
    p.add_argument("--envs", type=int, default=16)
    p.add_argument("--steps", type=int, default=25)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        for path in a.policies:
            out = os.path.join(tmp, "ts.pt")
            subprocess.run([a.program, "policy", "export", path, "--out", out],
                           check=True, capture_output=True)
            module = torch.jit.load(out)
            policy = tac2motion.Policy(path)
            env = tac2motion.VectorEnv(policy=path, num_envs=a.envs)
            obs, _ = env.reset(seed=3)
            rng = np.random.default_rng(0)
            worst, seen = 0.0, 0
            for _ in range(a.steps):
                cpp = policy.act(obs)
                ts = module(torch.from_numpy(obs.copy())).detach().numpy()
                worst = max(worst, float(np.abs(cpp - ts).max()))
                seen += len(obs)
                noisy = cpp + 0.3 * rng.standard_normal(cpp.shape)
                obs, *_ = env.step(np.clip(noisy, -1, 1).astype(np.float32))
            batch = torch.from_numpy(obs.copy())
            print(f"{path}: {seen} observations, max |a_torchscript - a_cpp| "
                  f"{worst:.2e}; {a.envs}-row batch median: TorchScript "
                  f"{median_ms(lambda: module(batch)):.3f} ms, Policy.act "
                  f"{median_ms(lambda: policy.act(obs)):.3f} ms")


if __name__ == "__main__":
    main()
