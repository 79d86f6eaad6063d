"""A Box space with Gymnasium's attribute names (gymnasium is not a
dependency: Debian does not ship it). Code written against gymnasium.spaces.Box
that reads low/high/shape/dtype or calls sample()/contains() works on it."""

import numpy as np


class Box:
    def __init__(self, low, high, shape, dtype=np.float32, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, self.dtype), self.shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        """Uniform in [low, high] where both are finite, else standard normal."""
        bounded = np.isfinite(self.low) & np.isfinite(self.high)
        out = self._rng.standard_normal(self.shape)
        uniform = self._rng.uniform(np.where(bounded, self.low, 0),
                                    np.where(bounded, self.high, 1))
        return np.where(bounded, uniform, out).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and bool(np.all(x >= self.low))
                and bool(np.all(x <= self.high)))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
