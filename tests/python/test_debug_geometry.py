# The debug geometry of strategies written in Python reaches the run directory (shapes.csv for
# a team's circles and lines, fan.csv for an evader's directions), and `hunt render` of the
# saved run draws the very frames `hunt run --frames` drew live, every overlay on but the
# sensor wedges (tests/render/test_debug_geometry.cpp compares the draw lists of a bcsla run).
import csv
import json

from conftest import RING, python_hunt

FANNING = '''
import math
import hunt

class Fanning:
    """Stays still, its fan a turning half circle of 12 directions and one stray angle."""
    def decide(self, view):
        a = 0.05 * view.tick
        return hunt.EvaderDecision(None, state="fan", directions=[a + math.pi * k / 12 for k in range(12)] + [7.0])

hunt.register_evader_strategy("fanning", lambda world: Fanning())
'''

OVERLAYS = "ideal,circles,leader,fan,trails"


def frames_of(directory):
    return {p.name: p.read_bytes() for p in sorted((directory / "frames").glob("frame_*.png"))}


def test_python_geometry_is_drawn_alike_live_and_from_the_run_directory(in_source, tmp_path):
    fanning = tmp_path / "fanning.py"
    fanning.write_text(FANNING)
    live = tmp_path / "live"
    run = python_hunt("--import", RING, "--import", fanning, "run", "worlds/lilcs_sim1.yaml",
                      "--strategy", "ring", "--set", "evader.strategy=fanning", "--set", "max_steps=120",
                      "--frames", "--every", "4", "--size", "240x240", "--overlay", OVERLAYS,
                      "--quiet", "--out", live)
    assert run.returncode == 0, run.stderr
    shapes = list(csv.DictReader(open(live / "shapes.csv", newline="")))
    assert {r["shape"] for r in shapes} == {"circle", "line"}  # ring's ring and its slot lines
    fan = list(csv.DictReader(open(live / "fan.csv", newline="")))
    steps = json.loads((live / "summary.json").read_text())["steps"]
    assert [int(r["step"]) for r in fan] == list(range(1, steps + 1))  # every decision
    # 12 directions 15 degrees apart from 0.05 rad a tick, then 7 rad wrapped to 401.07 - 360.
    assert fan[0]["directions"] == "286:1500:12 4107"
    assert fan[5]["directions"] == "1719:1500:11 -17781 4107"  # the run split where it wraps
    before = frames_of(live)
    assert len(before) >= 5
    again = python_hunt("render", live, "--every", "4", "--size", "240x240", "--overlay", OVERLAYS,
                        "--quiet", "--out", tmp_path / "replayed" / "frames")
    assert again.returncode == 0, again.stderr
    assert frames_of(tmp_path / "replayed") == before
