"""The spaces of hunt's environments, and their random generators.

When Gymnasium is importable, `Box` is a `gymnasium.spaces.Box` (so PettingZoo, SuperSuit,
RLlib and Gymnasium's own checks accept it); without it, a stand-in with the same interface:
`low`, `high`, `shape`, `dtype`, `np_random`, `seed()`, `sample()`, `contains()` / `in`, `==`,
pickling. Either way `sample()` draws its values in batches from the space's generator, so a
random policy costs little beside a step; the same seed gives the same samples.

`np_random(seed)` is Gymnasium's seeding (a PCG64 generator of `SeedSequence(seed)`), so a
seeded space or environment draws what Gymnasium's would.
"""

import numpy as _np

try:
    import gymnasium as _gym
except ImportError:  # the stand-ins below keep the same interface
    _gym = None

_SAMPLE_BATCH = 256      # samples drawn at once
_SAMPLE_VALUES = 1 << 16  # at most this many values at once (a batched vector space is large)


def np_random(seed=None):
    """(generator, seed entropy) as gymnasium.utils.seeding.np_random(seed) gives them."""
    if seed is not None:
        if isinstance(seed, _np.integer):
            seed = int(seed)
        if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    seq = _np.random.SeedSequence(seed)
    return _np.random.Generator(_np.random.PCG64(seq)), seq.entropy


class _BatchedSample:
    """sample() from a batch drawn at once from np_random (refilled when used up, or when the
    generator was reseeded or replaced)."""

    _batch = None
    _batch_at = 0
    _batch_rng = None

    def _draw(self):
        rng = self.np_random
        if self._batch is None or self._batch_at >= len(self._batch) or self._batch_rng is not rng:
            n = max(1, min(_SAMPLE_BATCH, _SAMPLE_VALUES // max(1, int(_np.prod(self.shape)))))
            u = rng.random((n,) + self.shape)
            low = self.low.astype(_np.float64)
            batch = _np.clip(low + (self.high.astype(_np.float64) - low) * u, self.low, self.high).astype(self.dtype)
            self._batch = list(batch)  # its rows: a list index is a fifth of an array's
            self._batch_at = 0
            self._batch_rng = rng
        x = self._batch[self._batch_at]
        self._batch_at += 1
        return x



if _gym is not None:

    class Box(_BatchedSample, _gym.spaces.Box):
        """A bounded gymnasium.spaces.Box whose sample() draws in batches."""

        def __init__(self, low, high, dtype=_np.float32, seed=None):
            super().__init__(low=_np.asarray(low, dtype=dtype), high=_np.asarray(high, dtype=dtype), dtype=dtype, seed=seed)

        def seed(self, seed=None):
            self._batch = None
            return super().seed(seed)

        def sample(self, mask=None, probability=None):
            # The next row of the current batch in a few attribute reads (a random rollout
            # calls this once per agent per step), else the long way.
            batch, i = self._batch, self._batch_at
            if (batch is not None and i < len(batch) and self._batch_rng is self._np_random
                    and mask is None and probability is None):
                self._batch_at = i + 1
                return batch[i]
            if mask is not None or probability is not None:
                return super().sample(mask=mask, probability=probability)
            return self._draw()

else:

    class Box(_BatchedSample):
        """A bounded box of floats, the interface of gymnasium.spaces.Box that hunt uses."""

        def __init__(self, low, high, dtype=_np.float32, seed=None):
            self.dtype = _np.dtype(dtype)
            self.low = _np.asarray(low, dtype=self.dtype)
            self.high = _np.asarray(high, dtype=self.dtype)
            if self.low.shape != self.high.shape:
                raise ValueError(f"Box: low {self.low.shape} and high {self.high.shape} differ in shape")
            if not (_np.all(_np.isfinite(self.low)) and _np.all(_np.isfinite(self.high))):
                raise ValueError("Box: the bounds must be finite")
            if _np.any(self.low > self.high):
                raise ValueError("Box: low above high")
            self.shape = self.low.shape
            self._np_random = None
            if seed is not None:
                self.seed(seed)

        @property
        def np_random(self):
            if self._np_random is None:
                self.seed()
            return self._np_random

        @np_random.setter
        def np_random(self, rng):
            self._np_random = rng

        def seed(self, seed=None):
            self._np_random, entropy = np_random(seed)
            self._batch = None
            return [entropy if seed is None else seed]

        def sample(self, mask=None, probability=None):
            # The next row of the current batch in a few attribute reads (a random rollout
            # calls this once per agent per step), else the long way.
            batch, i = self._batch, self._batch_at
            if (batch is not None and i < len(batch) and self._batch_rng is self._np_random
                    and mask is None and probability is None):
                self._batch_at = i + 1
                return batch[i]
            if mask is not None or probability is not None:
                raise ValueError("Box.sample: masks and probabilities are for discrete spaces")
            return self._draw()

        def is_bounded(self, manner="both"):
            return True

        def contains(self, x):
            if not isinstance(x, _np.ndarray):
                try:
                    x = _np.asarray(x, dtype=self.dtype)
                except (ValueError, TypeError):
                    return False
            return bool(_np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                        and _np.all(x >= self.low) and _np.all(x <= self.high))

        def __contains__(self, x):
            return self.contains(x)

        def __eq__(self, other):
            return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                    and _np.allclose(self.low, other.low) and _np.allclose(self.high, other.high))

        def __hash__(self):
            return hash((self.shape, str(self.dtype)))

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
