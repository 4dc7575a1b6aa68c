# python3 -m hunt [--import MODULE]... COMMAND: the command line in-process, with the strategies
# an imported module registers known to every command.
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

import pytest

from conftest import RING, SANITIZER_PRELOAD, SOURCE_DIR, python_hunt

CLI_STRATEGIES = pathlib.Path(__file__).with_name("cli_strategies.py")


def binary(hunt_exe, *args, cwd=SOURCE_DIR):
    return subprocess.run([hunt_exe, *map(str, args)], cwd=cwd, capture_output=True, text=True)


def test_a_command_runs_as_the_binary_runs_it(hunt_exe, tmp_path):
    for args in (["run", "worlds/greedy_arena.yaml", "--seed", "3", "--reproducible"],
                 ["check", "worlds/bcsla_sim1.yaml", "--seed", "5"],
                 ["--version"],
                 ["run", "worlds/greedy_arena.yaml", "--no-such-option"],
                 ["run", "worlds/no_such_world.yaml"],
                 ["run", "worlds/greedy_arena.yaml", "--set", "max_steps=-4"],
                 []):
        py = python_hunt(*args, "--out", tmp_path / "py") if args[:1] == ["run"] else python_hunt(*args)
        cli = binary(hunt_exe, *args, "--out", tmp_path / "cli") if args[:1] == ["run"] else binary(hunt_exe, *args)
        assert (py.returncode, py.stdout.replace(str(tmp_path / "py"), "OUT")) == \
               (cli.returncode, cli.stdout.replace(str(tmp_path / "cli"), "OUT")), args
        assert py.stderr.replace(str(tmp_path / "py"), "OUT") == \
               cli.stderr.replace(str(tmp_path / "cli"), "OUT"), args
    for f in ("summary.json", "trace.csv", "world.yaml"):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f


def test_imported_strategies_are_known_to_every_command(hunt_exe, tmp_path):
    out = tmp_path / "ring"
    r = python_hunt("--import", RING, "run", "worlds/lilcs_sim1.yaml", "--strategy", "ring",
                    "--out", out, "-q")
    assert r.returncode == 0, r.stderr
    assert (out / "trace.csv").is_file() and (out / "world.yaml").is_file()
    r = python_hunt("--import", RING, "check", out / "world.yaml")
    assert r.returncode == 0 and "ring" in r.stdout, r.stderr
    r = python_hunt("--import", RING, "view", out, "-q")
    assert r.returncode == 0 and (out / "view.html").stat().st_size > 10000, r.stderr
    r = python_hunt("--import", RING, "probe", "worlds/lilcs_sim1.yaml", "--strategy", "ring",
                    "--step", "5")
    assert r.returncode == 0 and r.stdout.startswith("agent,s0"), r.stderr
    # The binary does not know it: exit 2, naming it.
    r = binary(hunt_exe, "run", "worlds/lilcs_sim1.yaml", "--strategy", "ring", "--out", tmp_path / "b")
    assert r.returncode == 2 and "'ring'" in r.stderr and not (tmp_path / "b").exists()


def write_sweep(tmp_path, strategy, count=6):
    sweep = tmp_path / f"{strategy}.yaml"
    sweep.write_text(f"name: {strategy}-vs-lilcs\nworld: {SOURCE_DIR / 'worlds/lilcs_sim1.yaml'}\n"
                     f"grid:\n  team.strategy: [{strategy}, lilcs]\n"
                     "randomize:\n  evader.pose[2]: {uniform: [0, 360]}\n"
                     f"seeds: {{from: 1, count: {count}}}\n")
    return sweep


def rows(path):
    return [l for l in path.read_text().splitlines()[1:] if l]


def test_a_sweep_of_a_python_strategy_resumes_and_shards(hunt_exe, tmp_path):
    sweep = write_sweep(tmp_path, "slow-chase")
    imp = ["--import", CLI_STRATEGIES]
    # The binary refuses the sweep before anything is written.
    r = binary(hunt_exe, "batch", sweep, "--out", tmp_path / "refused")
    assert r.returncode == 2 and "slow-chase" in r.stderr and not (tmp_path / "refused").exists()
    whole = python_hunt(*imp, "batch", sweep, "--out", tmp_path / "whole", "--reproducible", "-q")
    assert whole.returncode == 0, whole.stderr
    assert len(rows(tmp_path / "whole/results.csv")) == 12

    # Shard 0 of 2 interrupted by Ctrl-C after its first row, then resumed.
    env = dict(os.environ, **({"LD_PRELOAD": SANITIZER_PRELOAD} if SANITIZER_PRELOAD else {}))
    s0 = tmp_path / "s0"
    p = subprocess.Popen([sys.executable, "-m", "hunt", *map(str, imp), "batch", str(sweep),
                          "--out", str(s0), "--shard", "0/2", "--jobs", "1", "--reproducible", "-q"],
                         cwd=SOURCE_DIR, env=env, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not (s0 / "results.csv").exists() or \
            len(rows(s0 / "results.csv")) < 1:
        assert p.poll() is None, p.stderr.read()
        time.sleep(0.01)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert "interrupted" in err and "--resume" in err
    done = len(rows(s0 / "results.csv"))
    assert 1 <= done < 6
    r = python_hunt(*imp, "batch", sweep, "--out", s0, "--shard", "0/2", "--resume", "--reproducible", "-q")
    assert r.returncode == 0, r.stderr
    r = python_hunt(*imp, "batch", sweep, "--out", tmp_path / "s1", "--shard", "1/2", "--reproducible", "-q")
    assert r.returncode == 0, r.stderr
    # The merge needs no strategy: it reads results.
    r = python_hunt("batch", "--merge", s0, tmp_path / "s1", "--out", tmp_path / "merged", "-q")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "merged/results.csv").read_text() == (tmp_path / "whole/results.csv").read_text()
    r = python_hunt("stats", tmp_path / "merged", "--table", "md", "-q")
    assert r.returncode == 0 and "| slow-chase | 6 |" in r.stdout, r.stdout + r.stderr


def test_the_slurm_recipe_runs_a_python_strategy(tmp_path):
    # examples/slurm/hunt-array.sbatch as two array tasks would run it (no scheduler needed:
    # the script reads only the array's variables), with HUNT the module's command line.
    sweep = write_sweep(tmp_path, "ring", count=4)
    out = tmp_path / "array"
    hunt_cmd = f"{sys.executable} -m hunt --import {RING}"
    env = dict(os.environ, HUNT=hunt_cmd, SLURM_ARRAY_TASK_COUNT="2",
               **({"LD_PRELOAD": SANITIZER_PRELOAD} if SANITIZER_PRELOAD else {}))
    for i in (0, 1):
        r = subprocess.run(["bash", str(SOURCE_DIR / "examples/slurm/hunt-array.sbatch"), str(sweep),
                            str(out), "--reproducible"], cwd=SOURCE_DIR, capture_output=True, text=True,
                           env=dict(env, SLURM_ARRAY_TASK_ID=str(i)))
        assert r.returncode == 0, r.stderr
    r = python_hunt("batch", "--merge", out / "shard-0", out / "shard-1", "--out", tmp_path / "merged", "-q")
    assert r.returncode == 0, r.stderr
    local = python_hunt("--import", RING, "batch", sweep, "--out", tmp_path / "local", "--reproducible", "-q")
    assert local.returncode == 0, local.stderr
    assert (tmp_path / "merged/results.csv").read_text() == (tmp_path / "local/results.csv").read_text()


def test_bad_imports_are_exit_2_and_nothing_runs(tmp_path):
    (tmp_path / "syntax.py").write_text("def oops(:\n")
    (tmp_path / "raises.py").write_text("import hunt\nraise RuntimeError('no robots today')\n")
    (tmp_path / "taken.py").write_text("import hunt\nhunt.register_team_strategy('lilcs', lambda w: None)\n")
    out = tmp_path / "out"
    for imp, said in ((["--import", "no_such_module_here"], "no module named 'no_such_module_here'"),
                      (["--import", tmp_path / "missing.py"], "no such file"),
                      (["--import", tmp_path / "syntax.py"], "syntax.py:1:"),
                      (["--import", tmp_path / "raises.py"], "raises.py:2: RuntimeError: no robots today"),
                      (["--import", tmp_path / "taken.py"], "'lilcs'"),
                      (["--import=", ], "--import needs a MODULE"),
                      (["--import"], "--import needs a MODULE")):
        args = [*imp] if imp[-1] == "--import" else [*imp, "run", "worlds/greedy_arena.yaml", "--out", out]
        r = python_hunt(*args)
        assert r.returncode == 2, (imp, r.stderr)
        assert said in r.stderr and r.stderr.startswith("hunt: error: --import"), (imp, r.stderr)
        assert not out.exists()


def test_a_failing_strategy_is_exit_1_naming_its_error(tmp_path):
    r = python_hunt("--import", CLI_STRATEGIES, "run", "worlds/lilcs_sim1.yaml", "--strategy",
                    "raises-at-5", "--out", tmp_path / "out")
    assert r.returncode == 1
    assert "raised by the strategy at tick 5" in r.stderr
    assert not (tmp_path / "out" / "summary.json").exists()


def test_help_names_the_import_option():
    r = python_hunt("--help")
    assert r.returncode == 0 and r.stdout.startswith("python3 -m hunt [--import MODULE]...")
    assert "Subcommands:" in r.stdout or "SUBCOMMAND" in r.stdout


def test_ctrl_c_ends_a_run_as_it_ends_the_binarys(tmp_path):
    # Killed by SIGINT half way, the process ends by that signal, its temporaries removed, and
    # the directory holds nothing it had not before (the lock file aside).
    out = tmp_path / "run"
    env = dict(os.environ, **({"LD_PRELOAD": SANITIZER_PRELOAD} if SANITIZER_PRELOAD else {}))
    p = subprocess.Popen([sys.executable, "-m", "hunt", "--import", str(CLI_STRATEGIES), "run",
                          "worlds/lilcs_sim1.yaml", "--strategy", "slow-chase", "--set",
                          "evader.pose=[-7,-7,0]", "--out", str(out), "-q"], cwd=SOURCE_DIR, env=env)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not any(f.name.startswith(".trace.csv") for f in
                                                  (out.iterdir() if out.exists() else [])):
        assert p.poll() is None
        time.sleep(0.01)
    time.sleep(0.2)
    p.send_signal(signal.SIGINT)
    assert p.wait(timeout=60) == -signal.SIGINT
    left = sorted(f.name for f in out.iterdir()) if out.exists() else []
    assert [n for n in left if n.startswith(".") and not n.endswith("lock")] == [], left
    assert "summary.json" not in left
