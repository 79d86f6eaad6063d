"""The batched lid-twisting env with Gymnasium's vector-env interface.

    env = tac2motion.VectorEnv("configs/v2/tac2motion_cylinder.yaml", num_envs=8)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(actions)

Semantics are the C++ trainer's (Gymnasium 0.29's same-step auto-reset): a
row that is done already holds the next episode's first observation; the
last one is info["final_observation"][i] where info["_final_observation"][i].
Arrays are read-only views of the env's buffers (no copy) that the next
step() overwrites: copy what you keep (or pass copy=True).
"""

import numpy as np

from . import _core
from .spaces import Box


class VectorEnv:
    metadata = {"autoreset_mode": "same-step"}
    render_mode = None

    def __init__(self, config="", overrides=None, num_envs=8, num_threads=2,
                 seed=0, policy="", copy=False):
        """config: a YAML file (configs/*.yaml; "" = the defaults);
        overrides: {"lid.shape": "square"} or ["lid.shape=square"];
        policy: run in a policy file's own training config instead."""
        # Named errors instead of pybind's generic "incompatible arguments".
        for name, value in (("config", config), ("policy", policy)):
            if not isinstance(value, str):
                raise TypeError(f"VectorEnv: {name} must be a path (str), "
                                f"got {type(value).__name__}")
        for name, value in (("num_envs", num_envs), ("num_threads", num_threads),
                            ("seed", seed)):
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
                raise TypeError(f"VectorEnv: {name} must be an int, got "
                                f"{type(value).__name__}")
        if seed < 0:
            raise ValueError(f"VectorEnv: seed must be >= 0, got {seed}")
        self._env = _core.BatchedEnv(config, overrides, policy, int(num_envs),
                                     int(num_threads), int(seed))
        self._copy = copy
        self._seed = seed
        self.num_envs = self._env.num_envs
        n, obs_dim = self.num_envs, self._env.obs_dim
        self.single_observation_space = Box(-np.inf, np.inf, (obs_dim,))
        self.single_action_space = Box(-1.0, 1.0, (self._env.action_dim,))
        self.observation_space = Box(-np.inf, np.inf, (n, obs_dim))
        self.action_space = Box(-1.0, 1.0, (n, self._env.action_dim))
        self.state_dim = self._env.state_dim
        self.policy_dt = self._env.policy_dt  # s per step
        self.reward_term_names = self._env.reward_term_names
        self.layout = self._env.layout

    @property
    def _live(self):
        if self._env is None:
            raise RuntimeError("VectorEnv is closed: make a new one")
        return self._env

    def _out(self, array):
        return array.copy() if self._copy else array

    def reset(self, seed=None, options=None):
        """Fresh episodes in every env, deterministic from `seed` (default:
        the constructor's seed)."""
        if options:
            raise ValueError("reset: options are not supported (use overrides "
                             "when making the env)")
        env = self._live
        if seed is not None:
            self._seed = int(seed)
        env.reset(self._seed)
        return self._out(env.obs()), {"state": self._out(env.state())}

    def step(self, actions):
        """actions: [num_envs, 22] in [-1, 1] (float32 or convertible)."""
        env = self._live
        env.step(actions)
        terminated, truncated = env.terminated(), env.truncated()
        done = terminated | truncated
        info = {
            "state": self._out(env.state()),
            "reward_terms": env.reward_terms(),
            "lid_delta": self._out(env.lid_delta()),
            "final_observation": self._out(env.final_obs()),
            "final_state": self._out(env.final_state()),
            "_final_observation": done.copy(),
        }
        if done.any():
            info["episode"] = {int(i): env.finished_episode(int(i))
                               for i in np.flatnonzero(done)}
        return (self._out(env.obs()), self._out(env.reward()),
                self._out(terminated), self._out(truncated), info)

    @property
    def physics_resets(self):
        """NaN/instability resets so far (counted, each logged by the env)."""
        return self._live.physics_resets

    def close(self):
        self._env = None

    def __repr__(self):
        if self._env is None:
            return "tac2motion.VectorEnv(closed)"
        return (f"tac2motion.VectorEnv({self.num_envs} envs, obs "
                f"{self.single_observation_space.shape}, {self.policy_dt:.4f} s/step)")
