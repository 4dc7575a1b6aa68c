"""ring: a team strategy written in Python (docs/adding-a-strategy.md, "In Python").

While no robot sees the evader, every robot searches: it goes on along its heading, turning
by a random angle of at most `tau_deg` each tick. Once some robot sees it, the robots close a
ring of radius `gap` around it, each heading for its own slot on the ring (the slots spread
evenly, in the order of the robots' bearings from the evader, so no two cross).

    python3 -m hunt --import examples/python_strategy/ring.py run worlds/lilcs_sim1.yaml --strategy ring
"""

import numpy as np

import hunt


class Ring:
    def __init__(self, gap, tau_deg):
        self.gap = gap
        self.tau = np.radians(tau_deg)
        self.first_seen_at = None  # what the summary block reports

    def extra_columns(self):
        return ["slot_distance"]  # trace.csv: how far each robot is from its slot

    def summary_block(self):
        return ("ring", {"first_seen_at": self.first_seen_at})

    def decide(self, view):
        n = len(view.ids)
        if view.evader is None:
            # Each robot's turn comes from its own random stream: the run is a function of
            # the world and the seed, as a built-in strategy's is.
            turns = np.array([self.tau * (2 * view.random(i) - 1) for i in view.ids])
            h = view.headings + turns
            return hunt.TeamDecision(np.stack([np.cos(h), np.sin(h)], 1), kind="direction",
                                     states=["search"] * n)
        if self.first_seen_at is None:
            self.first_seen_at = view.tick
        e = np.asarray(view.evader)
        away = view.positions - e
        bearing = np.arctan2(away[:, 1], away[:, 0])
        order = np.argsort(bearing)
        slot = np.empty(n)
        slot[order] = bearing[order[0]] + 2 * np.pi * np.arange(n) / n
        targets = e + self.gap * np.stack([np.cos(slot), np.sin(slot)], 1)
        return hunt.TeamDecision(
            targets, states=["ring"] * n,
            extra=np.linalg.norm(view.positions - targets, axis=1)[:, None],
            circles=[(e[0], e[1], self.gap, "gap")],
            lines=[(p[0], p[1], t[0], t[1]) for p, t in zip(view.positions, targets)])


hunt.register_team_strategy(
    "ring", lambda world: Ring(world.team_params["gap"], world.team_params["tau_deg"]),
    summary="robots close a ring of radius gap around the evader",
    params={"gap": hunt.Param(0.5, lo=0.0, lo_open=True, hi=5.0, help="the ring's radius"),
            "tau_deg": hunt.Param(10.0, lo=0.0, hi=180.0, help="largest search turn, degrees")})
