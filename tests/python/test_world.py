# hunt.load_world: overrides, and bad input as hunt.InputError (a ValueError) with the CLI's message.
import re
import subprocess

import pytest

import hunt


def test_overrides_apply_like_set(in_source):
    w = hunt.load_world("worlds/bcsla_sim1.yaml", overrides={"team.params.r_s": 2.5, "max_steps": 50})
    assert w.team_params["r_s"] == 2.5
    assert w.max_steps == 50
    assert w.name == "bcsla-sim1"
    assert hunt.load_world("worlds/bcsla_sim1.yaml", ["team.params.r_s=2.5"]).team_params["r_s"] == 2.5


def test_input_error_is_value_error_with_file_line_col(tmp_path, hunt_exe):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nrobots:\n  - {id: 1, pose: [0, 0, 0]}\nevader:\n  pose: [1, 1, 0]\n"
                   "  strategy: safty-motion\nteam:\n  strategy: greedy\n")
    with pytest.raises(ValueError) as e:
        hunt.load_world(str(bad))
    assert isinstance(e.value, hunt.InputError)
    msg = str(e.value)
    assert re.match(re.escape(str(bad)) + r":6:13: evader\.strategy: unknown evader strategy", msg), msg
    # The same words as the CLI's error.
    cli = subprocess.run([hunt_exe, "run", str(bad), "--out", str(tmp_path / "o")], capture_output=True, text=True)
    assert cli.returncode == 2
    assert msg in cli.stderr


def test_bad_override_names_the_key(in_source):
    with pytest.raises(hunt.InputError, match=r"team\.params\.r_s"):
        hunt.load_world("worlds/bcsla_sim1.yaml", overrides={"team.params.r_s": -1.0})


def test_unrepresentable_override_value_is_refused(in_source):
    with pytest.raises(TypeError):
        hunt.load_world("worlds/bcsla_sim1.yaml", overrides={"team.params.r_s": object()})


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(hunt.InputError, match="nowhere.yaml"):
        hunt.load_world(str(tmp_path / "nowhere.yaml"))
