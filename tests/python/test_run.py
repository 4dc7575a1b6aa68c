# hunt.run and hunt.Simulation against the CLI, and the step loop's accessors.
import json
import subprocess

import numpy as np
import pytest

import hunt

WORLD = "worlds/bcsla_sim1.yaml"


def cli_summary(hunt_exe, tmp_path, world, seed):
    out = tmp_path / "cli"
    subprocess.run([hunt_exe, "run", world, "--seed", str(seed), "--out", str(out), "--reproducible", "-q"],
                   check=True)
    return (out / "summary.json").read_text()


def test_run_equals_cli_summary(in_source, hunt_exe, tmp_path):
    text = cli_summary(hunt_exe, tmp_path, WORLD, 7)
    assert hunt.run(hunt.load_world(WORLD), seed=7) == json.loads(text)
    # Stepped from Python, byte for byte.
    sim = hunt.Simulation(hunt.load_world(WORLD), seed=7)
    while not sim.done:
        sim.step(10)
    assert sim.summary_json() == text


def test_seed_defaults_to_the_worlds(in_source):
    w = hunt.load_world(WORLD, {"max_steps": 200})
    assert hunt.run(w) == hunt.run(w, seed=w.seed)
    assert hunt.run(w)["seed"] == w.seed


def test_accessors_shapes_and_types(in_source):
    w = hunt.load_world("worlds/greedy_arena.yaml")
    sim = hunt.Simulation(w, seed=7)
    n = len(w.robot_ids)
    assert sim.states() == ["start"] * (n + 1)
    sim.step()
    p, h = sim.positions(), sim.headings()
    assert p.shape == (n + 1, 2) and p.dtype == np.float64
    assert h.shape == (n + 1,) and h.dtype == np.float64
    assert sim.ids == w.robot_ids + [0]
    states = sim.states()
    assert len(states) == n + 1 and all(isinstance(s, str) and s for s in states)
    scan = sim.scan(0)
    assert len(scan) == 9 and set(scan[0]) == {"hit", "distance", "what", "id"}
    assert all(0 < r["distance"] <= 3.0 for r in scan)
    with pytest.raises(IndexError):
        sim.scan(n + 1)
    with pytest.raises(ValueError):
        sim.step(-1)
    assert sim.tick == 1 and not sim.done and sim.outcome == "running"
    sim.run()
    assert sim.done and sim.outcome == "captured"
    assert sim.summary()["steps"] == sim.tick
    from_path = hunt.Simulation("worlds/greedy_arena.yaml", seed=7)
    from_path.run()
    assert from_path.summary_json() == sim.summary_json()


def test_snapshot_restore_continues_identically(in_source):
    w = hunt.load_world("worlds/greedy_arena.yaml")
    sim = hunt.Simulation(w, seed=7)
    sim.step(100)
    snap = sim.snapshot()
    assert snap.tick == 100
    sim.run()
    first = (sim.summary_json(), sim.positions().copy(), sim.states())
    sim.restore(snap)
    assert sim.tick == 100
    sim.run()
    assert (sim.summary_json(), sim.states()) == (first[0], first[2])
    assert np.array_equal(sim.positions(), first[1])
    # Into another simulation of the same world.
    other = hunt.Simulation(w, seed=7)
    other.restore(snap)
    other.run()
    assert other.summary_json() == first[0]


def test_render_shape(in_source):
    sim = hunt.Simulation(hunt.load_world("worlds/greedy_arena.yaml"), seed=7)
    sim.step(20)
    img = sim.render(size=(320, 240), overlays=["sensors", "trails"])
    assert img.shape == (240, 320, 3) and img.dtype == np.uint8
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 10  # a drawn scene, not a blank
    with pytest.raises(ValueError, match="overlay"):
        sim.render(overlays=["nonsense"])
    with pytest.raises(ValueError):
        sim.render(size=(8, 8))
