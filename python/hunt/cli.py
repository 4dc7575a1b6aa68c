"""python3 -m hunt [--import MODULE]... COMMAND ...: the command line, in this process.

Each MODULE (a module name found on sys.path, or the path of a .py file) is imported first, so
the strategies it registers (hunt.register_team_strategy, hunt.register_evader_strategy) are
known to COMMAND, which runs exactly as the `hunt` binary runs it: the same options, outputs
and exit statuses (0 done, 2 bad input or options, 1 anything else, 130 an interrupted batch).
A module that cannot be imported is exit status 2, with the reason.
"""

import importlib
import importlib.util
import os
import pathlib
import signal
import sys
import traceback

from . import _hunt

PREAMBLE = ("python3 -m hunt [--import MODULE]... COMMAND ...: imports each MODULE (a module "
            "name, or a .py file's path), which registers its strategies, then runs COMMAND as "
            "the hunt binary does.\n")


def _import(name):
    """Imports `name`; returns None, or why it could not be imported."""
    try:
        if name.endswith(".py") or os.sep in name:
            path = pathlib.Path(name)
            if not path.is_file():
                return f"no such file: {name}"
            spec = importlib.util.spec_from_file_location(path.stem, path)
            module = importlib.util.module_from_spec(spec)
            sys.modules[path.stem] = module
            spec.loader.exec_module(module)
        else:
            importlib.import_module(name)
    except SyntaxError as e:
        return f"{e.filename}:{e.lineno}:{e.offset or 0}: SyntaxError: {e.msg}"
    except ModuleNotFoundError as e:
        if e.name == name.split(".")[0] or e.name == name:
            return (f"no module named '{name}' (sys.path: the current directory, PYTHONPATH, "
                    "then the interpreter's own)")
        return _failure(e)
    except BaseException as e:  # noqa: B902 — whatever the module raises is its failure
        return _failure(e)
    return None


def _failure(e):
    frames = traceback.extract_tb(e.__traceback__)
    where = f"{frames[-1].filename}:{frames[-1].lineno}: " if frames else ""
    return f"{where}{type(e).__name__}: {e}"


def main(argv=None):
    """Returns the exit status of `hunt ARGS...` (argv defaults to sys.argv[1:])."""
    args = list(sys.argv[1:] if argv is None else argv)
    modules = []
    while args and (args[0] == "--import" or args[0].startswith("--import=")):
        if args[0] == "--import":
            if len(args) < 2 or not args[1]:
                print("hunt: error: --import needs a MODULE", file=sys.stderr)
                return 2
            modules.append(args[1])
            args = args[2:]
        else:
            modules.append(args[0][len("--import="):])
            args = args[1:]
    for name in modules:
        if not name:
            print("hunt: error: --import needs a MODULE", file=sys.stderr)
            return 2
        why = _import(name)
        if why is not None:
            print(f"hunt: error: --import {name}: {why}", file=sys.stderr)
            return 2
    if args[:1] in (["-h"], ["--help"]):
        print(PREAMBLE)
    sys.stdout.flush()
    sys.stderr.flush()
    # Ctrl-C as the binary takes it: the commands install their own handlers over the default.
    previous = signal.signal(signal.SIGINT, signal.SIG_DFL)
    try:
        return _hunt._cli(args)
    finally:
        signal.signal(signal.SIGINT, previous)
