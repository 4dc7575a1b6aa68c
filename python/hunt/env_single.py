"""hunt.SingleAgentEnv: one agent of a world learns, every other agent keeps the world's strategy
(docs/python.md "hunt.SingleAgentEnv"): Gymnasium's Env API, a `gymnasium.Env` when Gymnasium is
importable (registered as "hunt/SingleAgent-v0", so gymnasium.make builds it). It is a
hunt.ParallelEnv of that one learner, read back as single values.
"""

from .env import ParallelEnv
from .env_setup import RENDER_MODES, check_render_mode, checked_reward

try:
    import gymnasium as _gym

    _Base = _gym.Env
except ImportError:
    _gym = None
    _Base = object

ENV_ID = "hunt/SingleAgent-v0"


def _rebuild(kwargs, inner):
    env = SingleAgentEnv(**kwargs)
    env._env = inner
    env._np_random = inner._np_random
    env.observation_space = inner.observation_space(env.agent)
    env.action_space = inner.action_space(env.agent)
    return env


class SingleAgentEnv(_Base):
    metadata = {"render_modes": list(RENDER_MODES), "render_fps": 1.0}

    def __init__(self, world, agent=None, *, reward_fn=None, render_mode=None, **options):
        """agent: the learner's name (robot_<id> or evader_0; None: the world's first robot).
        reward_fn(env, observation, info) -> float replaces the built-in reward. The other
        options are ParallelEnv's (features, k_robots, normalize, action_mode,
        normalize_actions, step_reward, capture_reward, max_cycles, render_size,
        render_overlays)."""
        if "agents" in options:
            raise ValueError("SingleAgentEnv: name the learner with agent=, not agents=")
        from . import World, load_world
        world = world if isinstance(world, World) else load_world(world)
        if agent is None:
            if not world.robot_ids:
                raise ValueError("SingleAgentEnv: the world has no robot; name the agent")
            agent = "robot_%d" % world.robot_ids[0]
        if not isinstance(agent, str) or agent in ("robots", "evader", "all"):
            raise ValueError(f"agent: expected one agent's name (robot_<id> or evader_0), got {agent!r}")
        if reward_fn is not None and not callable(reward_fn):
            raise ValueError("reward_fn must be callable: reward_fn(env, observation, info) -> float")
        self._kwargs = dict(options, world=world, agent=agent, reward_fn=reward_fn, render_mode=render_mode)
        self.render_mode = check_render_mode(render_mode)
        self._env = ParallelEnv(world, agents=[agent], render_mode=render_mode, **options)
        self.agent = agent
        self.reward_fn = reward_fn
        self.world = world
        self.metadata = dict(SingleAgentEnv.metadata, render_fps=self._env.metadata["render_fps"])
        self.observation_space = self._env.observation_space(agent)
        self.action_space = self._env.action_space(agent)
        self._np_random = None
        self._np_random_seed = None

    @property
    def np_random(self):
        """The generator the episodes' seeds come from (ParallelEnv.np_random)."""
        rng = self._env.np_random
        self._np_random, self._np_random_seed = rng, self._env._np_random_seed
        return rng

    @np_random.setter
    def np_random(self, rng):
        self._env._np_random = self._np_random = rng
        self._env._np_random_seed = self._np_random_seed = -1

    @property
    def unwrapped(self):
        return self

    @property
    def parallel_env(self):
        """The hunt.ParallelEnv behind it (positions(), state(), outcome, ...)."""
        return self._env

    def reset(self, *, seed=None, options=None):
        """As ParallelEnv.reset: seed SEED is that episode and seeds the sequence of the next."""
        self._env.reset(seed=seed, options=options)
        self._np_random, self._np_random_seed = self._env._np_random, self._env._np_random_seed
        # The learner's observation and info even when its episode is over at once (a failure
        # scripted for tick 1, a capture at step 0): then step() refuses to go on.
        return self._env._core.observe(0), self._env._core.info(0)

    def step(self, action):
        obs, rewards, terms, truncs, infos = self._env.step({self.agent: action})
        o, info = obs[self.agent], infos[self.agent]
        r = rewards[self.agent]
        if self.reward_fn is not None:
            r = self._reward(o, info)
        return o, r, terms[self.agent], truncs[self.agent], info

    def _reward(self, observation, info):
        return checked_reward(self.reward_fn(self, observation, info), self.agent)

    def render(self):
        return self._env.render()

    def close(self):
        self._env.close()

    def __reduce__(self):
        return _rebuild, (self._kwargs, self._env)


if _gym is not None and ENV_ID not in _gym.registry:
    _gym.register(id=ENV_ID, entry_point="hunt.env_single:SingleAgentEnv")
