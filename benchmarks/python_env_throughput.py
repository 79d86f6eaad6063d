#!/usr/bin/python3
"""Python's cost over the C++ batched env: policy steps/s of
tac2motion.VectorEnv (zero actions, the step and its info dict) against
`tac2motion env rollout --controller zero` on the same envs, threads and
steps, interleaved, median of --repeats.

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_env_throughput.py
"""

import argparse
import re
import statistics
import subprocess
import time

import numpy as np

import tac2motion


def python_rate(config, envs, threads, steps, copy):
    env = tac2motion.VectorEnv(config, num_envs=envs, num_threads=threads,
                               seed=1, copy=copy)
    env.reset(seed=1)
    actions = np.zeros((envs, 22), np.float32)
    start = time.perf_counter()
    for _ in range(steps):
        env.step(actions)
    return envs * steps / (time.perf_counter() - start)


def cli_rate(program, config, envs, threads, steps):
    out = subprocess.run([program, "env", "rollout", "--config", config,
                          "--controller", "zero", "--envs", str(envs),
                          "--threads", str(threads), "--steps", str(steps)],
                         capture_output=True, text=True, check=True).stdout
    return float(re.search(r"(\d+) policy steps/s", out).group(1))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--program", default="build/apps/tac2motion")
    p.add_argument("--config", default="configs/tac2motion_cylinder.yaml")
    p.add_argument("--envs", type=int, default=128)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--steps", type=int, default=200)
    p.add_argument("--repeats", type=int, default=5)
    a = p.parse_args()
    rates = {"C++ env rollout": [], "Python views": [], "Python copy=True": []}
    for _ in range(a.repeats):
        rates["C++ env rollout"].append(cli_rate(a.program, a.config, a.envs,
                                                 a.threads, a.steps))
        rates["Python views"].append(python_rate(a.config, a.envs, a.threads,
                                                 a.steps, False))
        rates["Python copy=True"].append(python_rate(a.config, a.envs,
                                                     a.threads, a.steps, True))
    base = statistics.median(rates["C++ env rollout"])
    print(f"{a.config}: {a.envs} envs, {a.threads} threads, {a.steps} steps, "
          f"median of {a.repeats}")
    for name, r in rates.items():
        m = statistics.median(r)
        print(f"  {name:18s} {m:8.0f} policy steps/s ({m / base:.2f} of C++)")


if __name__ == "__main__":
    main()
