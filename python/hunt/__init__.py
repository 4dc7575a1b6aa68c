"""hunt: cooperative multi-robot hunting from Python (docs/python.md).

    import hunt
    world = hunt.load_world("worlds/bcsla_sim1.yaml", overrides={"team.params.r_s": 2.5})
    summary = hunt.run(world, seed=7)            # summary.json's content, as `hunt run` writes it
    episode = hunt.Episode(world, seed=7)
    while not episode.done:
        episode.step()
    episode.positions(), episode.headings(), episode.states(), episode.render(size=(400, 400))

    python3 -m hunt --import my_strategies batch sweep.yaml     # any command, in-process
"""

from . import _hunt
from ._hunt import (Episode, EvaderView, InputError, LocalView, OutputBudgetError, Snapshot,
                    TeamView, UsageError, World)
from .decisions import EvaderDecision, RobotDecision, TeamDecision
from .runs import batch, run
from .strategies import Param, register_evader_strategy, register_team_strategy
from .world import load_world

# The class's first name, kept for code written before it was called Episode.
Simulation = Episode

__all__ = [
    # errors
    "InputError", "UsageError", "OutputBudgetError",
    # worlds and episodes
    "World", "load_world", "Episode", "Simulation", "Snapshot", "run", "batch",
    # strategies
    "TeamView", "LocalView", "EvaderView", "TeamDecision", "RobotDecision", "EvaderDecision",
    "Param", "register_team_strategy", "register_evader_strategy",
    # environments
    "ParallelEnv", "VectorEnv", "SingleAgentEnv",
]


# The environments on first use: they import numpy (more than the rest of `import hunt`
# together) and Gymnasium and PettingZoo when those are installed.
_ENVS = {"ParallelEnv": "env", "VectorEnv": "env_vector", "SingleAgentEnv": "env_single"}


def __getattr__(name):
    if name in _ENVS:
        import importlib
        return getattr(importlib.import_module("." + _ENVS[name], __name__), name)
    raise AttributeError(f"module 'hunt' has no attribute {name!r}")
