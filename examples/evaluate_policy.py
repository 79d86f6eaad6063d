#!/usr/bin/python3
"""Evaluate a committed policy on every lid and plot the lid's rotation
over time (mean ± std over agents), with the paper's RS/RT/SR table.

    PYTHONPATH=build/python /usr/bin/python3 examples/evaluate_policy.py \
        models/tac2motion_hybrid_cylinder.pt --lids cylinder --out rs.png
"""

import argparse
import math

import matplotlib
matplotlib.use("Agg")  # headless: write a file, open no window
import matplotlib.pyplot as plt
import numpy as np

import tac2motion


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("policy")
    p.add_argument("--lids", default="", help="comma-separated (default: all)")
    p.add_argument("--agents", type=int, default=20)
    p.add_argument("--steps", type=int, default=600)
    p.add_argument("--seed", type=int, default=20240)
    p.add_argument("--out", default="lid_rotation.png")
    a = p.parse_args()
    table = tac2motion.evaluate(policy=a.policy, lids=a.lids, agents=a.agents,
                                steps=a.steps, seed=a.seed, trace=True)
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    print(f"{table['method']}: {a.agents} agents x {a.steps} steps")
    for lid, r in table["lids"].items():
        rotation = r["lid_rotation"]  # [agents, steps] rad
        t = np.arange(1, rotation.shape[1] + 1) * r["policy_dt"]
        mean, std = rotation.mean(0), rotation.std(0)
        left.plot(t, mean, label=lid)
        left.fill_between(t, mean - std, mean + std, alpha=0.2)
        # RS over time: the rotation rate over a 1 s window, rad/s.
        w = max(1, round(1.0 / r["policy_dt"]))
        rate = (mean[w:] - mean[:-w]) / (w * r["policy_dt"])
        right.plot(t[w:], rate, label=lid)
        rt = r["rt"]
        print(f"  {lid}: RS {r['rs']['mean']:.4f} rad/step ({r['rs_per_s']:.2f} rad/s), "
              f"RT {rt['mean']:.2f} s ({rt['count']}/{rt['of']}), SR {r['sr']['mean']:.2f}")
    left.axhline(2 * math.pi, ls=":", c="grey")
    left.set(xlabel="time (s)", ylabel="lid rotation (rad)", title="rotation")
    right.set(xlabel="time (s)", ylabel="rad/s (1 s window)", title="RS over time")
    left.legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
