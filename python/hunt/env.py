"""hunt.ParallelEnv: a world as a multi-agent environment in PettingZoo's Parallel API
conventions (without depending on PettingZoo or Gymnasium).

Agents: "robot_<id>" for each robot of the world, in file order; the world's team strategy is
replaced by the actions. Each tick every robot gets an action (turn in radians, step length),
clipped to [-pi, pi] and [0, max_step]; the evader keeps the world's strategy.

Observation per robot: float32 (12,) = the nine sector distances of its range sensor
(sector 0 starts behind it, anticlockwise), then evader seen (0/1: a sector's nearest hit is
the evader), the evader's centre distance and its bearing in the robot's frame (radians, both
0 when unseen).

Rewards: `step_reward` to every robot each tick (default -1) and `capture_reward` to every
robot on the tick of capture (default +100); pass `reward_fn(env, outcome) -> {agent: reward}`
to replace both. Terminations: all True when the episode ends by capture (or another ending of
the world's strategies); truncations: all True when it reaches max_steps. After the last step
env.agents is empty; reset() starts a new episode.
"""

import numpy as _np

from . import _hunt

_OBS_SIZE = 12


class Box:
    """A minimal stand-in for gymnasium.spaces.Box (low, high, shape, dtype, sample, contains)."""

    def __init__(self, low, high, dtype):
        self.low = _np.asarray(low, dtype=dtype)
        self.high = _np.asarray(high, dtype=dtype)
        self.shape = self.low.shape
        self.dtype = _np.dtype(dtype)

    def sample(self, rng=None):
        rng = rng or _np.random.default_rng()
        return rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = _np.asarray(x)
        return x.shape == self.shape and bool(_np.all(x >= self.low) and _np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.tolist()}, {self.high.tolist()}, {self.shape}, {self.dtype})"


class ParallelEnv:
    metadata = {"name": "hunt_v0", "render_modes": ["rgb_array"]}

    def __init__(self, world, step_reward=-1.0, capture_reward=100.0, reward_fn=None,
                 render_size=(400, 400)):
        from . import load_world, World
        self.world = world if isinstance(world, World) else load_world(world)
        self._core = _hunt.EnvCore(self.world)
        self.possible_agents = [f"robot_{i}" for i in self._core.robot_ids]
        self.agents = []
        self.step_reward = float(step_reward)
        self.capture_reward = float(capture_reward)
        self.reward_fn = reward_fn
        self.render_mode = "rgb_array"
        self.render_size = tuple(render_size)
        inf = _np.inf
        self._obs_spaces, self._act_spaces = {}, {}
        for a, step, rng in zip(self.possible_agents, self._core.robot_max_step, self._core.sensing_range):
            self._obs_spaces[a] = Box([0.0] * 9 + [0.0, 0.0, -_np.pi], [rng] * 9 + [1.0, inf, _np.pi], _np.float32)
            self._act_spaces[a] = Box([-_np.pi, 0.0], [_np.pi, step], _np.float64)

    def observation_space(self, agent):
        return self._obs_spaces[agent]

    def action_space(self, agent):
        return self._act_spaces[agent]

    @property
    def outcome(self):
        """The current episode's outcome: "running", "captured", "timeout", ... (summary.json's words)."""
        return self._core.outcome

    @property
    def tick(self):
        return self._core.tick

    def positions(self):
        """float64 (n+1)×2: the robots in file order, then the evader."""
        return self._core.positions()

    def headings(self):
        """float64 (n+1): the true headings (radians), robots then the evader."""
        return _np.asarray(self._core.headings())

    def reset(self, seed=None, options=None):
        """Starts an episode of `seed` (the world's own seed when None): same seed, same episode."""
        obs = self._core.reset(seed)
        self.agents = list(self.possible_agents)
        return {a: obs[i] for i, a in enumerate(self.agents)}, {a: {} for a in self.agents}

    def step(self, actions):
        """actions: {agent: (turn, step)}; an agent left out stays (0, 0)."""
        if not self.agents:
            raise ValueError("ParallelEnv: the episode has ended; call reset()")
        a = _np.zeros((len(self.possible_agents), 2))
        for i, name in enumerate(self.possible_agents):
            act = actions.get(name)
            if act is not None:
                a[i] = act
        obs = self._core.step(a)
        outcome = self._core.outcome
        agents = self.agents
        if self.reward_fn is not None:
            rewards = dict(self.reward_fn(self, outcome))
        else:
            r = self.step_reward + (self.capture_reward if outcome == "captured" else 0.0)
            rewards = dict.fromkeys(agents, r)
        ended = outcome != "running"
        truncated = outcome == "timeout"
        terminations = dict.fromkeys(agents, ended and not truncated)
        truncations = dict.fromkeys(agents, truncated)
        observations = {name: obs[i] for i, name in enumerate(agents)}
        infos = {name: {} for name in agents}
        if ended:
            self.agents = []
        return observations, rewards, terminations, truncations, infos

    def render(self, overlays=()):
        """The scene now as an H×W×3 uint8 array (size: render_size)."""
        return self._core.render(self.render_size, list(overlays))

    def close(self):
        pass
