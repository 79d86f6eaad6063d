#!/usr/bin/python3
"""How much of the action interface a policy uses (issue 32): the smoothed
action's magnitude per joint, how often it saturates, the joint-target speed
that implies (action_scale x |a_ema| / policy dt) and the lid speed reached,
on the policy's own env, deterministic actions, after the grasp settles.

  PYTHONPATH=build/python /usr/bin/python3 benchmarks/action_authority.py \
      POLICY [--envs 16] [--seconds 5] [--settle 1] [--action-scale 0.1]

A policy whose actions sit at the clip turns the lid as fast as the
interface lets its joints move: its lid speed over its mean target speed is
what a slower interface (10 Hz x 0.1 rad = 1 rad/s per joint) would give.
"""
import argparse

import numpy as np
import tac2motion


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("policy")
    ap.add_argument("--envs", type=int, default=16)
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--settle", type=float, default=1.0, help="s skipped")
    ap.add_argument("--action-scale", type=float, default=0.1,
                    help="rad per unit action, as the policy was trained")
    ap.add_argument("--seed", type=int, default=3)
    args = ap.parse_args()

    env = tac2motion.VectorEnv(policy=args.policy, num_envs=args.envs)
    policy = tac2motion.Policy(args.policy)
    dt = env.policy_dt
    obs, _ = env.reset(seed=args.seed)
    ema = np.zeros((args.envs, policy.action_dim))
    magnitudes, lid = [], 0.0
    steps, settle = int(round(args.seconds / dt)), int(round(args.settle / dt))
    for t in range(steps):
        action = policy.act(obs)
        ema = 0.75 * action + 0.25 * ema  # the env's action smoothing
        obs, _, _, _, info = env.step(action.astype(np.float32))
        if t >= settle:
            magnitudes.append(np.abs(ema))
            lid += float(np.mean(info["lid_delta"]))
    a = np.array(magnitudes)
    speed = args.action_scale * a.mean() / dt
    lid_speed = lid / ((steps - settle) * dt)
    print(f"{args.policy}: policy at {1 / dt:.0f} Hz, {args.envs} envs x "
          f"{args.seconds:g} s (first {args.settle:g} s skipped)")
    print(f"  mean |a_ema| {a.mean():.3f}; |a_ema| > 0.9 in {100 * (a > 0.9).mean():.1f}% "
          f"of joint-steps; per joint {np.round(a.mean(axis=(0, 1)), 2).tolist()}")
    print(f"  mean joint-target speed {speed:.2f} rad/s (interface limit "
          f"{args.action_scale / dt:.2f} rad/s); lid {lid_speed:.2f} rad/s; "
          f"lid per target speed {lid_speed / speed:.2f}")


if __name__ == "__main__":
    main()
