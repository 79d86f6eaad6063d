#!/usr/bin/python3
"""A small PPO in PyTorch on tac2motion's batched env: the loop a Python
user plugs their own algorithm into. Asymmetric actor-critic as in the C++
trainer (the critic sees the privileged state), GAE, clipped objective, and
the timeout bootstrap from info["final_state"].

    PYTHONPATH=build/python /usr/bin/python3 examples/train_ppo.py \
        --config configs/v2/tac2motion_cylinder.yaml --iterations 50

This is a teaching example, not the toolkit's trainer (`tac2motion train`
is faster: its rollouts and update never leave C++).
"""

import argparse
import time

import numpy as np
import torch
from torch import nn

import tac2motion


def mlp(inputs, outputs, hidden=(256, 128)):
    layers, width = [], inputs
    for h in hidden:
        layers += [nn.Linear(width, h), nn.ELU()]
        width = h
    return nn.Sequential(*layers, nn.Linear(width, outputs))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="configs/v2/tac2motion_cylinder.yaml")
    p.add_argument("--num-envs", type=int, default=32)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--horizon", type=int, default=32, help="steps per rollout")
    p.add_argument("--iterations", type=int, default=20)
    p.add_argument("--epochs", type=int, default=4)
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default="", help="save the actor (state_dict) here")
    a = p.parse_args()
    torch.manual_seed(a.seed)

    env = tac2motion.VectorEnv(a.config, num_envs=a.num_envs,
                               num_threads=a.threads, seed=a.seed)
    n, obs_dim = env.num_envs, env.single_observation_space.shape[0]
    act_dim, state_dim = env.single_action_space.shape[0], env.state_dim
    actor, critic = mlp(obs_dim, act_dim), mlp(state_dim, 1)
    log_std = nn.Parameter(torch.full((act_dim,), -0.5))
    optim = torch.optim.Adam([*actor.parameters(), *critic.parameters(),
                              log_std], lr=a.lr)
    gamma, lam, clip = 0.99, 0.95, 0.2

    obs, info = env.reset(seed=a.seed)
    obs, state = torch.tensor(obs), torch.tensor(info["state"])
    print(f"{env}; reward terms {env.reward_term_names}")
    for it in range(1, a.iterations + 1):
        start = time.time()
        buf = {k: [] for k in ("obs", "state", "act", "logp", "rew", "done", "value")}
        lid = 0.0
        with torch.no_grad():
            for _ in range(a.horizon):
                mean = actor(obs)
                dist = torch.distributions.Normal(mean, log_std.exp())
                action = dist.sample()
                o, r, term, trunc, info = env.step(action.clamp(-1, 1).numpy())
                reward = torch.tensor(r)
                # A timeout is not a failure: bootstrap from the final state.
                timeout = torch.tensor(trunc & ~term)
                if timeout.any():
                    final_v = critic(torch.tensor(info["final_state"])).squeeze(-1)
                    reward = reward + gamma * final_v * timeout
                for k, v in (("obs", obs), ("state", state), ("act", action),
                             ("logp", dist.log_prob(action).sum(-1)),
                             ("rew", reward), ("done", torch.tensor(term | trunc)),
                             ("value", critic(state).squeeze(-1))):
                    buf[k].append(v)
                lid += float(info["lid_delta"].mean())
                obs, state = torch.tensor(o), torch.tensor(info["state"])
            next_value = critic(state).squeeze(-1)
        # GAE over the horizon.
        adv, last = torch.zeros(a.horizon, n), torch.zeros(n)
        for t in reversed(range(a.horizon)):
            nv = next_value if t == a.horizon - 1 else buf["value"][t + 1]
            live = 1.0 - buf["done"][t].float()
            delta = buf["rew"][t] + gamma * nv * live - buf["value"][t]
            last = delta + gamma * lam * live * last
            adv[t] = last
        ret = adv + torch.stack(buf["value"])
        flat = {k: torch.stack(v).reshape(a.horizon * n, -1).squeeze(-1)
                for k, v in buf.items()}
        adv, ret = adv.reshape(-1), ret.reshape(-1)
        adv = (adv - adv.mean()) / (adv.std() + 1e-8)
        for _ in range(a.epochs):
            dist = torch.distributions.Normal(actor(flat["obs"]), log_std.exp())
            ratio = (dist.log_prob(flat["act"]).sum(-1) - flat["logp"]).exp()
            policy_loss = -torch.min(ratio * adv,
                                     ratio.clamp(1 - clip, 1 + clip) * adv).mean()
            value_loss = (critic(flat["state"]).squeeze(-1) - ret).pow(2).mean()
            loss = policy_loss + 0.5 * value_loss - 0.001 * dist.entropy().sum(-1).mean()
            optim.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_([*actor.parameters(), *critic.parameters()], 1.0)
            optim.step()
        steps = a.horizon * n
        print(f"iteration {it}: mean reward {flat['rew'].mean():.4f}, lid "
              f"{lid / a.horizon:.4f} rad/step, value loss {value_loss:.4f}, "
              f"{steps / (time.time() - start):.0f} steps/s", flush=True)
    if a.out:
        torch.save(actor.state_dict(), a.out)
        print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
