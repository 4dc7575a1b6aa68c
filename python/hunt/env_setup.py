"""What an environment chose, as hunt.ParallelEnv, hunt.VectorEnv and hunt.SingleAgentEnv take it
(docs/python.md "Environments"): who learns, what each learner observes, how its actions read,
and the built-in rewards. `EnvChoices` checks the arguments, builds the compiled setup
(`_hunt.EnvSetup`) and the spaces, and remembers the arguments so that an environment can be
pickled as the recipe to build it again.
"""

import numpy as _np

from . import _hunt
from .env_spaces import Box

ROBOT_FEATURES = ("sectors", "sector_hits", "evader", "velocity", "tick")
EVADER_FEATURES = ("sectors", "sector_hits", "robots", "velocity", "tick")
ACTION_MODES = ("turn_step", "velocity", "ideal_point")
RENDER_MODES = ("human", "ansi", "rgb_array")


def _names(value, what):
    if isinstance(value, str) or not all(isinstance(v, str) for v in value):
        raise ValueError(f"{what}: expected a list of names, got {value!r}")
    return list(value)


class EnvChoices:
    """The checked arguments of an environment, with its compiled setup and spaces."""

    def __init__(self, world, agents="robots", features=None, k_robots=2, normalize=False,
                 action_mode="turn_step", normalize_actions=False, step_reward=-1.0, capture_reward=100.0):
        from . import World, load_world
        self.world = world if isinstance(world, World) else load_world(world)
        every = ["robot_%d" % i for i in self.world.robot_ids] + ["evader_0"]
        if isinstance(agents, str):
            groups = {"robots": every[:-1], "evader": every[-1:], "all": every}
            if agents in groups:
                learners = groups[agents]
            elif agents in every:
                learners = [agents]
            else:
                raise ValueError(f"agents: {agents!r} is neither 'robots', 'evader', 'all' nor an agent of this "
                                 f"world ({', '.join(every)})")
        else:
            learners = _names(agents, "agents")
        if features is None:
            robot, evader = ROBOT_FEATURES, EVADER_FEATURES
        elif isinstance(features, dict):
            unknown = set(features) - {"robot", "evader"}
            if unknown:
                raise ValueError(f"features: the keys are 'robot' and 'evader', not {sorted(unknown)}")
            robot = _names(features.get("robot", ROBOT_FEATURES), "features['robot']")
            evader = _names(features.get("evader", EVADER_FEATURES), "features['evader']")
        else:
            robot = evader = _names(features, "features")
        if isinstance(k_robots, bool) or not isinstance(k_robots, (int, _np.integer)):
            raise ValueError(f"k_robots: expected an integer, got {k_robots!r}")
        if action_mode not in ACTION_MODES:
            raise ValueError(f"action_mode: {action_mode!r} is not one of {', '.join(ACTION_MODES)}")
        self.kwargs = dict(agents=list(learners), features={"robot": list(robot), "evader": list(evader)},
                           k_robots=int(k_robots), normalize=bool(normalize), action_mode=action_mode,
                           normalize_actions=bool(normalize_actions), step_reward=float(step_reward),
                           capture_reward=float(capture_reward))
        self.setup = _hunt.EnvSetup(self.world, list(learners), list(robot), list(evader), int(k_robots),
                                    bool(normalize), action_mode, bool(normalize_actions), float(step_reward),
                                    float(capture_reward))
        self.agents = list(self.setup.learners)  # in agent order: robots by file order, then the evader
        s = self.setup
        self.observation_spaces = {a: Box(s.obs_low(i), s.obs_high(i)) for i, a in enumerate(self.agents)}
        self.action_spaces = {a: Box(s.action_low(i), s.action_high(i)) for i, a in enumerate(self.agents)}
        self.state_space = Box(s.state_low, s.state_high)
        self.observation_labels = {a: s.obs_labels(i) for i, a in enumerate(self.agents)}

    def max_cycles(self, max_cycles):
        """The episode length a max_cycles argument asks for (None: the world's max_steps)."""
        if max_cycles is None:
            return 0
        if isinstance(max_cycles, bool) or not isinstance(max_cycles, (int, _np.integer)) or max_cycles < 1:
            raise ValueError(f"max_cycles: expected a positive integer or None, got {max_cycles!r}")
        return int(max_cycles)


def check_render_mode(render_mode):
    if render_mode is not None and render_mode not in RENDER_MODES:
        raise ValueError(f"render_mode: {render_mode!r} is not one of None, {', '.join(RENDER_MODES)}")
    return render_mode


def render_fps(world):
    """Frames per second of a recording at the world's own pace: one frame a tick."""
    return 1.0 / world.dt


def seed_of(seed):
    """A reset's seed as the engine takes it (a non-negative integer below 2**64)."""
    if isinstance(seed, _np.integer):
        seed = int(seed)
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**64:
        raise ValueError(f"seed: expected an integer in [0, 2**64), got {seed!r}")
    return seed


def next_seed(rng):
    """The seed of the next episode of an environment whose generator is rng."""
    return int(rng.integers(0, 2**63))


def checked_reward(r, agent):
    """What a reward_fn returned, as a finite float (else ValueError naming the agent)."""
    try:
        value = float(r)
    except (TypeError, ValueError):
        raise ValueError(f"reward_fn returned {r!r} for {agent}: expected a number") from None
    if not _np.isfinite(value):
        raise ValueError(f"reward_fn returned {value} for {agent}: rewards must be finite")
    return value
