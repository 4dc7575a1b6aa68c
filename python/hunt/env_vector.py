"""hunt.VectorEnv: K episodes of one environment stepped together in C++ (docs/python.md
"hunt.VectorEnv"), on `threads` threads with the GIL released; the results do not depend on the
number of threads.

Arrays are (K, agents, ...) for the learning agents in agent order (robots by file order, then
the evader); with single_agent=True (one learner) the agent axis is dropped and the class is
Gymnasium's vector API exactly (a gymnasium.vector.VectorEnv when Gymnasium is importable): it
steps as gymnasium.vector.SyncVectorEnv over hunt.SingleAgentEnv copies does, seed for seed.
Autoreset is Gymnasium 1.x's: next-step (the default) or same-step.
"""

import os as _os

import numpy as _np

from . import _hunt
from .env_setup import EnvChoices, check_render_mode, next_seed, render_fps, seed_of
from .env_spaces import Box, np_random

try:
    import gymnasium as _gym
    from gymnasium.vector import AutoresetMode as _AutoresetMode

    _Base = _gym.vector.VectorEnv
except ImportError:
    _gym = _AutoresetMode = None
    _Base = object

_MODES = ("next_step", "same_step")
_INFO_KEYS = ("tick", "seen", "captured", "failed")


def _rebuild(kwargs, state):
    env = VectorEnv(**kwargs)
    env._restore(state)
    return env


class VectorEnv(_Base):
    def __init__(self, world, num_envs, *, threads=None, agents="robots", single_agent=False, features=None,
                 k_robots=2, normalize=False, action_mode="turn_step", normalize_actions=False, step_reward=-1.0,
                 capture_reward=100.0, reward_fn=None, max_cycles=None, autoreset_mode="next_step",
                 render_mode=None, render_size=(400, 400), render_overlays=()):
        self._choices = c = EnvChoices(world, agents, features, k_robots, normalize, action_mode, normalize_actions,
                                       step_reward, capture_reward)
        self.world = c.world
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, _np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs: expected a positive integer, got {num_envs!r}")
        if threads is None:
            threads = min(int(num_envs), _os.cpu_count() or 1)
        if isinstance(threads, bool) or not isinstance(threads, (int, _np.integer)) or threads < 1:
            raise ValueError(f"threads: expected a positive integer, got {threads!r}")
        mode = getattr(autoreset_mode, "value", autoreset_mode)
        mode = {"NextStep": "next_step", "SameStep": "same_step"}.get(mode, mode)
        if mode not in _MODES:
            raise ValueError(f"autoreset_mode: {autoreset_mode!r} is not one of {', '.join(_MODES)}")
        self.single_agent = bool(single_agent)
        if self.single_agent and len(c.agents) != 1:
            raise ValueError(f"single_agent=True needs exactly one learning agent, not {len(c.agents)} ({c.agents})")
        if reward_fn is not None and not callable(reward_fn):
            raise ValueError("reward_fn must be callable: reward_fn(env, observations, infos) -> rewards")
        if check_render_mode(render_mode) not in (None, "rgb_array"):
            raise ValueError("render_mode: a VectorEnv renders None or 'rgb_array'")
        self.num_envs = int(num_envs)
        self.agents = list(c.agents)
        self.reward_fn = reward_fn
        self.render_mode = render_mode
        self.render_size = (int(render_size[0]), int(render_size[1]))
        self.render_overlays = list(render_overlays)
        self._max_cycles = c.max_cycles(max_cycles)  # 0: the world's max_steps
        self._same_step = mode == "same_step"
        self.metadata = {"name": "hunt_v1", "render_modes": ["rgb_array"], "render_fps": render_fps(self.world),
                         "autoreset_mode": (_AutoresetMode.SAME_STEP if self._same_step else _AutoresetMode.NEXT_STEP)
                         if _AutoresetMode else mode}
        self._core = _hunt.VectorEnvCore(c.setup, self.num_envs, int(threads))
        self._core.max_cycles = self._max_cycles
        L, D = len(self.agents), c.setup.obs_size
        low, high = _np.zeros((L, D), _np.float32), _np.zeros((L, D), _np.float32)
        for i, a in enumerate(self.agents):
            space = c.observation_spaces[a]
            low[i, :space.shape[0]], high[i, :space.shape[0]] = space.low, space.high
        alow = _np.stack([c.action_spaces[a].low for a in self.agents])
        ahigh = _np.stack([c.action_spaces[a].high for a in self.agents])
        if self.single_agent:
            low, high, alow, ahigh = low[0], high[0], alow[0], ahigh[0]
        K = self.num_envs
        self.single_observation_space = Box(low, high)
        self.single_action_space = Box(alow, ahigh)
        self.observation_space = Box(_np.broadcast_to(low, (K,) + low.shape), _np.broadcast_to(high, (K,) + high.shape))
        self.action_space = Box(_np.broadcast_to(alow, (K,) + alow.shape), _np.broadcast_to(ahigh, (K,) + ahigh.shape))
        self.state_space = c.state_space
        self._rngs = [None] * K
        self._next_seeds = _np.zeros(K, _np.uint64)
        self._started = False

    @property
    def threads(self):
        return self._core.threads

    @property
    def np_random(self):
        """The episodes' generators (the next seeds of each episode come from its own)."""
        return tuple(self._rngs)

    @property
    def unwrapped(self):
        return self

    @property
    def max_cycles(self):
        return self._max_cycles or None

    def reset(self, *, seed=None, options=None):
        """seed: an int s (episode k gets s + k, as Gymnasium's vector environments do), a list of
        K seeds (None entries: the next of that episode's sequence), or None (the next of each
        sequence; the first reset: the world's seed + k). options={"reset_mask": bool (K,)}
        resets only those episodes."""
        K = self.num_envs
        mask = None
        if options and "reset_mask" in options:
            mask = _np.asarray(options["reset_mask"])
            if mask.shape != (K,) or mask.dtype != _np.bool_ or not mask.any():
                raise ValueError(f"options['reset_mask']: expected a bool array of shape ({K},) with a True")
            if not self._started and not mask.all():
                raise ValueError("options['reset_mask']: the first reset resets every episode")
        if seed is None:
            seeds = [None] * K
        elif isinstance(seed, (int, _np.integer)) and not isinstance(seed, bool):
            seeds = [seed_of(seed) + k for k in range(K)]
        else:
            seeds = list(seed)
            if len(seeds) != K:
                raise ValueError(f"seed: expected {K} seeds, got {len(seeds)}")
        episode = _np.zeros(K, _np.uint64)
        for k in range(K):
            if mask is not None and not mask[k]:
                continue
            if seeds[k] is not None:
                s = seed_of(seeds[k])
            elif self._rngs[k] is None:
                s = (self.world.seed + k) % 2**64
            else:
                s = int(self._next_seeds[k])
            episode[k] = s
            if seeds[k] is not None or self._rngs[k] is None:
                self._rngs[k] = np_random(s)[0]
            self._next_seeds[k] = next_seed(self._rngs[k])
        out = self._core.reset(episode, [] if mask is None else [bool(m) for m in mask], self._max_cycles)
        self._started = True
        return self._answer(out, reset_only=True)

    def step(self, actions):
        """actions: (K, agents, 2) numbers ((K, 2) with single_agent). Returns (observations,
        rewards, terminations, truncations, infos)."""
        if not self._started:
            raise ValueError("VectorEnv: reset() before step()")
        a = _np.asarray(actions)
        if self.single_agent:
            if a.shape != (self.num_envs, 2):
                raise ValueError(f"actions: expected shape ({self.num_envs}, 2), got {a.shape}")
            a = a[:, None, :]
        out = self._core.step(a, self._next_seeds, self._same_step)
        for k in _np.flatnonzero(out["reset"]):
            self._next_seeds[k] = next_seed(self._rngs[k])
        return self._answer(out, reset_only=False)

    def _answer(self, out, reset_only):
        obs, rewards, terms, truncs = out["obs"], out["rewards"], out["terminated"], out["truncated"]
        if self.reward_fn is not None and not reset_only:
            rewards = self._rewards(out)
        if self.single_agent:
            obs, rewards, terms, truncs = obs[:, 0], rewards[:, 0], terms[:, 0], truncs[:, 0]
            infos = self._gymnasium_infos(out, reset_only)
        else:
            infos = {k: out[k] for k in ("tick", "captured", "seen", "failed", "active", "stepped", "reset", "seed")}
            if self._same_step and not reset_only:
                infos.update({k: out[k] for k in out if k.startswith("final_")})
        return (obs, infos) if reset_only else (obs, rewards, terms, truncs, infos)

    def _gymnasium_infos(self, out, reset_only):
        """The infos of the single-agent form as gymnasium.vector.SyncVectorEnv gathers them from
        SingleAgentEnv's: each key with its `_key` mask of the episodes that gave one (a reset of
        some episodes: those), and with same-step autoreset `final_obs` / `final_info` of the
        episodes that ended."""
        reset, K = out["reset"], self.num_envs
        given = reset if reset_only and not reset.all() else _np.ones(K, _np.bool_)
        infos = {}
        for key in _INFO_KEYS:
            v = out[key] if out[key].ndim == 1 else out[key][:, 0]
            infos[key], infos["_" + key] = _np.where(given, v, _np.zeros_like(v)), given.copy()
        if self._same_step and not reset_only and reset.any():
            final = _np.full(K, None, dtype=object)
            for k in _np.flatnonzero(reset):
                final[k] = out["final_obs"][k, 0]
            fi = {}
            for key in _INFO_KEYS:
                v = out["final_" + key]
                fi[key], fi["_" + key] = v if v.ndim == 1 else v[:, 0], reset.copy()
            infos.update(final_obs=final, _final_obs=reset.copy(), final_info=fi, _final_info=reset.copy())
        return infos

    def _rewards(self, out):
        """reward_fn(env, observations, infos) -> rewards, for the agents that acted (the others get 0).
        With same-step autoreset, the observations of an episode that ended are its final ones."""
        obs = out["obs"]
        if self._same_step and out["reset"].any():
            obs = _np.where(out["reset"][:, None, None], out["final_obs"], obs)
        view = dict(tick=out["tick"], captured=out["captured"], seen=out["seen"], failed=out["failed"],
                    terminated=out["terminated"], truncated=out["truncated"], stepped=out["stepped"])
        if self.single_agent:
            view = {k: (v[:, 0] if v.ndim == 2 else v) for k, v in view.items()}
            obs = obs[:, 0]
        r = _np.asarray(self.reward_fn(self, obs, view), dtype=_np.float64)
        shape = (self.num_envs,) if self.single_agent else (self.num_envs, len(self.agents))
        if r.shape != shape:
            raise ValueError(f"reward_fn returned shape {r.shape}, expected {shape}")
        if not _np.all(_np.isfinite(r)):
            raise ValueError("reward_fn returned non-finite rewards")
        stepped = out["stepped"][:, 0] if self.single_agent else out["stepped"]
        r = _np.where(stepped, r, 0.0)
        return r[:, None] if self.single_agent else r

    def positions(self):
        """float64 (K, n+1, 2): every agent's position in each episode (robots, then the evader)."""
        return self._core.positions()

    def state(self):
        """float32 (K, state size): each episode's global state (ParallelEnv.state())."""
        return self._core.state()

    def render(self):
        """A tuple of K frames (render_mode 'rgb_array'), else None."""
        if self.render_mode != "rgb_array":
            return None
        return tuple(self._core.render(k, self.render_size, self.render_overlays) for k in range(self.num_envs))

    def close(self, **kwargs):
        """Nothing to release (the episodes are freed with the environment)."""
        self.closed = True

    def __repr__(self):
        return f"hunt.VectorEnv({self.world.name}, num_envs={self.num_envs}, threads={self.threads})"

    # -- pickling: the recipe, the generators, and every episode's actions replayed --------------

    def __reduce__(self):
        kwargs = dict(self._choices.kwargs, world=self.world, num_envs=self.num_envs, threads=self.threads,
                      single_agent=self.single_agent, reward_fn=self.reward_fn, max_cycles=self.max_cycles,
                      autoreset_mode="same_step" if self._same_step else "next_step", render_mode=self.render_mode,
                      render_size=self.render_size, render_overlays=list(self.render_overlays))
        state = {"rngs": self._rngs, "next_seeds": self._next_seeds.copy(), "started": self._started,
                 "episodes": [self._core.history(k) + (self._core.needs_reset(k),) for k in range(self.num_envs)],
                 "spaces": (self.single_action_space.__dict__, self.action_space.__dict__)}
        return _rebuild, (kwargs, state)

    def _restore(self, state):
        self._rngs, self._next_seeds, self._started = state["rngs"], state["next_seeds"], state["started"]
        self.single_action_space.__dict__.update(state["spaces"][0])
        self.action_space.__dict__.update(state["spaces"][1])
        for k, (started, seed, actions, given, needs_reset) in enumerate(state["episodes"]):
            if started:
                self._core.replay(k, seed, actions, given)
                self._core.set_needs_reset(k, needs_reset)
