"""Strategies the command-line tests import with `python3 -m hunt --import` (test_cli.py)."""
import time

import numpy as np

import hunt


class SlowChase:
    """Heads for the evader when seen, else straight on; sleeps a little every tick, so that a
    batch can be interrupted while its episodes run."""

    def decide(self, view):
        time.sleep(0.002)
        if view.evader is None:
            return view.positions + np.stack([np.cos(view.headings), np.sin(view.headings)], 1)
        return np.tile(view.evader, (len(view.ids), 1))


class RaisesAtTick5:
    def decide(self, view):
        if view.tick == 5:
            raise KeyError("raised by the strategy at tick 5")
        return np.full((len(view.ids), 2), np.nan)


hunt.register_team_strategy("slow-chase", lambda world: SlowChase())
hunt.register_team_strategy("raises-at-5", lambda world: RaisesAtTick5())
