"""hunt.ParallelEnv: a world as a multi-agent environment with PettingZoo's Parallel API
(docs/python.md "hunt.ParallelEnv").

When PettingZoo and Gymnasium are importable it is a `pettingzoo.ParallelEnv` whose spaces are
`gymnasium.spaces.Box`; without them the same class stands alone with stand-in spaces of the
same interface. The learning agents are named `robot_<id>` (robots in file order) and
`evader_0`; whoever does not learn keeps the world's strategy. What they observe, how their
actions read and their rewards are chosen when it is built (hunt/env_setup.py); the stepping
is compiled (python/src/env_episode.h).
"""

import warnings as _warnings

import numpy as _np

from . import _hunt
from .env_setup import EnvChoices, check_render_mode, checked_reward, next_seed, render_fps, seed_of
from .env_spaces import np_random

try:
    import pettingzoo as _pz

    _Base = _pz.ParallelEnv
except ImportError:
    _Base = object


def _rebuild(kwargs, state):
    env = ParallelEnv(**kwargs)
    env._restore(state)
    return env


class ParallelEnv(_Base):
    metadata = {"name": "hunt_v1", "render_modes": ["human", "ansi", "rgb_array"], "render_fps": 1.0,
                "is_parallelizable": True}

    def __init__(self, world, *, agents="robots", features=None, k_robots=2, normalize=False,
                 action_mode="turn_step", normalize_actions=False, step_reward=-1.0, capture_reward=100.0,
                 reward_fn=None, max_cycles=None, render_mode=None, render_size=(400, 400), render_overlays=()):
        self._choices = EnvChoices(world, agents, features, k_robots, normalize, action_mode, normalize_actions,
                                   step_reward, capture_reward)
        self.world = self._choices.world
        if reward_fn is not None and not callable(reward_fn):
            raise ValueError("reward_fn must be callable: reward_fn(env, agent, observation, info) -> float")
        self.reward_fn = reward_fn
        self.max_cycles = max_cycles
        self.render_mode = check_render_mode(render_mode)
        self.render_size = (int(render_size[0]), int(render_size[1]))
        self.render_overlays = list(render_overlays)
        self.metadata = dict(ParallelEnv.metadata, render_fps=render_fps(self.world))
        self.possible_agents = list(self._choices.agents)
        self.agents = []
        self.observation_spaces = dict(self._choices.observation_spaces)
        self.action_spaces = dict(self._choices.action_spaces)
        self.state_space = self._choices.state_space
        self._core = _hunt.EnvCore(self._choices.setup)
        self._np_random = None
        self._np_random_seed = None

    # -- PettingZoo's Parallel API -------------------------------------------------------------

    def observation_space(self, agent):
        return self.observation_spaces[agent]

    def action_space(self, agent):
        return self.action_spaces[agent]

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    @property
    def unwrapped(self):
        return self

    @property
    def max_cycles(self):
        """Ticks an episode lasts at most (None: the world's max_steps); read at each reset."""
        return self._max_cycles

    @max_cycles.setter
    def max_cycles(self, value):
        self._choices.max_cycles(value)
        self._max_cycles = None if value is None else int(value)

    @property
    def np_random(self):
        """The environment's generator: seeded by reset(seed), else by the world's seed; the
        seed of each episode after the first is drawn from it."""
        if self._np_random is None:
            self._np_random, self._np_random_seed = np_random(self.world.seed)
        return self._np_random

    def reset(self, seed=None, options=None):
        """A new episode. seed: that episode (as `hunt run --seed SEED`: the world's random
        conditions drawn for it), and the generator the next episodes' seeds come from; None:
        the next seed of that sequence (the world's own seed on the first reset)."""
        if seed is not None:
            episode = seed_of(seed)
            self._np_random, self._np_random_seed = np_random(episode)
        elif self._np_random is None:
            episode = self.world.seed
            self._np_random, self._np_random_seed = np_random(episode)
        else:
            episode = next_seed(self._np_random)
        obs, infos, self.agents = self._core.reset(episode, self._choices.max_cycles(self._max_cycles))
        if self.render_mode == "human":
            self.render()
        return obs, infos

    def step(self, actions):
        """actions: {agent: 2 numbers}, for agents of env.agents only (an agent left out stays).
        Returns (observations, rewards, terminations, truncations, infos), keyed by the agents
        that were acting."""
        obs, rewards, terms, truncs, infos, self.agents = self._core.step(actions)
        if self.reward_fn is not None:
            rewards = {a: self._reward(a, obs[a], infos[a]) for a in obs}
        if self.render_mode == "human":
            self.render()
        return obs, rewards, terms, truncs, infos

    def _reward(self, agent, observation, info):
        return checked_reward(self.reward_fn(self, agent, observation, info), agent)

    def state(self):
        """The global state now (state_space: each agent's x, y, cos and sin of its heading,
        failed; then the tick): what a centralised critic sees."""
        return self._core.state()

    def render(self):
        """rgb_array: the scene as an H×W×3 uint8 array (render_size = (W, H), render_overlays);
        ansi: the agents' poses as text; human: that text printed (returns None)."""
        if self.render_mode is None:
            _warnings.warn("ParallelEnv.render(): render_mode is None (pass render_mode='rgb_array', "
                           "'ansi' or 'human'); nothing rendered", stacklevel=2)
            return None
        if self.render_mode == "rgb_array":
            return self._core.render(self.render_size, self.render_overlays)
        text = self.text()
        if self.render_mode == "ansi":
            return text
        print(text)
        return None

    def close(self):
        """Nothing to release (the episode is freed with the environment)."""

    # -- hunt's own ------------------------------------------------------------------------------

    @property
    def outcome(self):
        """The episode's outcome: running, captured, timeout, ... (summary.json's words)."""
        return self._core.outcome

    @property
    def tick(self):
        return self._core.tick

    @property
    def episode_seed(self):
        """The seed of the current episode (`hunt run --seed` of it gives the same world)."""
        return self._core.seed

    def positions(self):
        """float64 (n+1)×2: every agent's position, robots in file order, then the evader."""
        return self._core.positions()

    def headings(self):
        """float64 (n+1): every agent's heading (radians), robots then the evader."""
        return self._core.headings()

    def observation_labels(self, agent):
        """One name per value of the agent's observation ("sectors[0]", "evader.bearing", ...)."""
        return list(self._choices.observation_labels[agent])

    def text(self):
        """The agents' poses now, one line each (render mode ansi)."""
        pos, head = self.positions(), self.headings()
        names = ["robot_%d" % i for i in self.world.robot_ids] + ["evader_0"]
        lines = [f"{self.world.name}: tick {self.tick}, {self.outcome}"]
        for name, p, h in zip(names, pos, head):
            who = "acting" if name in self.agents else ("done" if name in self.possible_agents else "world strategy")
            lines.append(f"  {name:<10} x {p[0]:8.3f}  y {p[1]:8.3f}  heading {_np.degrees(h):6.1f}  {who}")
        return "\n".join(lines)

    def __str__(self):
        return self.metadata["name"]

    # -- pickling: the recipe, the generators, and the episode's actions replayed ----------------

    def _kwargs(self):
        return dict(self._choices.kwargs, world=self.world, reward_fn=self.reward_fn, max_cycles=self._max_cycles,
                    render_mode=self.render_mode, render_size=self.render_size,
                    render_overlays=list(self.render_overlays))

    def __reduce__(self):
        started = self._core.started
        state = {
            "np_random": self._np_random, "np_random_seed": self._np_random_seed,
            "spaces": (self.observation_spaces, self.action_spaces),
            "episode": (self._core.seed, self._core.horizon, *self._core.history()) if started else None,
        }
        return _rebuild, (self._kwargs(), state)

    def _restore(self, state):
        self._np_random, self._np_random_seed = state["np_random"], state["np_random_seed"]
        obs_spaces, act_spaces = state["spaces"]
        for a in self.possible_agents:  # their generators too, so samples go on as they would have
            self.observation_spaces[a].__dict__.update(obs_spaces[a].__dict__)
            self.action_spaces[a].__dict__.update(act_spaces[a].__dict__)
        if state["episode"] is not None:
            seed, horizon, actions, given = state["episode"]
            self._core.replay(seed, horizon, actions, given)
            self.agents = self._core.agents
