#!/usr/bin/env python3
"""Every ```yaml and ```sh block of README.md and docs/*.md runs as written (see doc_blocks.py
for the markers that adjust how).

    docs_examples.py --build BUILD_DIR [--source DIR] [--jobs N] [DOC...]
    docs_examples.py --self-test --build BUILD_DIR

A yaml block is a world (`hunt check` must accept it) or, when it has a top-level `world:`, a
sweep (`hunt batch --dry-run`). An sh block runs with bash -e in a fresh scratch directory that
holds links to the tree's worlds/, sweeps/, scripts/, examples/, tests/ and docs/ and has
build/release pointing at BUILD_DIR, with BUILD_DIR first on PATH; it must exit 0. A block
marked `excerpt-of` (any language) must appear in the file it names. Exit status: 0 when every
block passed, 1 otherwise. The ```python blocks of README.md and docs/python.md are run by the
python_module test (tests/python/test_docs.py), README's ```cmake and ```cpp by
tests/install/install_test.sh.
"""
import argparse
import concurrent.futures
import difflib
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from doc_blocks import DocError, blocks  # noqa: E402

LINKED = ["worlds", "sweeps", "scripts", "examples", "tests", "docs"]
TIMEOUT = 300


class Context:
    def __init__(self, source, build):
        self.source = pathlib.Path(source).resolve()
        self.build = pathlib.Path(build).resolve()
        self.hunt = self.build / "hunt"

    def scratch(self):
        d = pathlib.Path(tempfile.mkdtemp(prefix="docs-test-"))
        for name in LINKED:
            if (self.source / name).exists():
                (d / name).symlink_to(self.source / name)
        (d / "build").mkdir()
        (d / "build" / "release").symlink_to(self.build)
        (d / "work").mkdir()
        return d

    def env(self, extra=()):
        env = dict(os.environ)
        env["PATH"] = f"{self.build}{os.pathsep}{env.get('PATH', '')}"
        env.pop("HUNT_WORLDS", None)
        for kv in extra:
            k, v = kv.split("=", 1)
            env[k] = v
        return env


def apply_replacements(block):
    text = block.text
    for old, new in block.marker("replace"):
        if old not in text:
            raise DocError(f"{block.where()}: docs-test replace: '{old}' is not in the block")
        text = text.replace(old, new)
    return text


TOP_KEY = re.compile(r"^([A-Za-z_][\w.-]*)\s*:", re.M)


def merge_fragment(base, fragment):
    """The base file with each top-level key of the fragment replaced by the fragment's
    (text, so the loader still reports the fragment's own lines' problems)."""
    keys = set(TOP_KEY.findall(fragment))
    kept, dropping = [], False
    for line in base.splitlines():
        m = TOP_KEY.match(line)
        if m:
            dropping = m.group(1) in keys
        elif line and not line[0].isspace() and not line.startswith(("-", "#")):
            dropping = False
        if not dropping:
            kept.append(line)
    return "\n".join(kept) + "\n" + fragment


def run(cmd, cwd, env, stdin=None):
    return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=TIMEOUT, input=stdin)


def check_yaml(ctx, block):
    """None when the block is what it claims, else the reason."""
    text = apply_replacements(block)
    frag = block.marker("fragment-of")
    if frag:
        text = merge_fragment((ctx.source / frag[0][0]).read_text(), text)
    # A sweep names its world; a world never has a top-level `world` key.
    sweep = "world" in TOP_KEY.findall(text)
    d = ctx.scratch()
    try:
        # In work/, so a sweep's `world: ../worlds/...` finds the shipped worlds, beside the
        # files the doc saved before.
        for name, content in block.files:
            (d / "work" / name).write_text(content)
        own = block.marker("file")
        f = d / "work" / (own[0][0] if own else "example.yaml")
        f.write_text(text)
        cmd = [str(ctx.hunt), "batch", str(f), "--dry-run"] if sweep else [str(ctx.hunt), "check", str(f)]
        r = run(cmd, d, ctx.env())
        what = "sweep" if sweep else "world"
        err = block.marker("error")
        if err:
            want = err[0][0]
            if r.returncode != 2:
                return f"a bad {what} example, expected exit 2, got {r.returncode}\n{r.stderr}"
            if want not in r.stderr:
                return f"a bad {what} example: stderr lacks '{want}':\n{r.stderr}"
            return None
        if r.returncode != 0:
            return f"{' '.join(cmd[1:2])} refused this {what} (exit {r.returncode}):\n{r.stderr}"
        return None
    finally:
        shutil.rmtree(d, ignore_errors=True)


def check_synopsis(ctx, block):
    problems = []
    for line in block.text.strip().splitlines():
        words = line.split()
        if len(words) < 2 or words[0] != "hunt":
            problems.append(f"not a `hunt SUB ...` line: {line}")
            continue
        r = run([str(ctx.hunt), words[1], "--help"], None, ctx.env())
        if r.returncode != 0:
            problems.append(f"hunt {words[1]} --help: exit {r.returncode}")
            continue
        for opt in sorted(set(re.findall(r"--[a-z][a-z-]*", line))):
            if not re.search(rf"(^|[\s,]){re.escape(opt)}\b", r.stdout, re.M):
                problems.append(f"hunt {words[1]}: {opt} is not in its --help")
    return "\n".join(problems) or None


def check_sh(ctx, block):
    if block.marker("synopsis"):
        return check_synopsis(ctx, block)
    script = "".join(f"{s[0]}\n" for s in block.marker("setup"))
    script += apply_replacements(block)
    extra = [kv for args in block.marker("env") for kv in args]
    d = ctx.scratch()
    try:
        for name, content in block.files:
            (d / name).write_text(content)
        r = run(["bash", "-e", "-o", "pipefail"], d, ctx.env(extra), stdin=script)
        if r.returncode != 0:
            return f"exit {r.returncode}\n--- stdout\n{r.stdout[-3000:]}--- stderr\n{r.stderr[-3000:]}"
        if block.output is not None:
            got = [l.rstrip() for l in r.stdout.strip("\n").split("\n")]
            want = [l.rstrip() for l in block.output.text.strip("\n").split("\n")]
            if got != want:
                diff = "\n".join(difflib.unified_diff(want, got, "doc", "run", lineterm=""))
                return f"the output differs from {block.output.where()}:\n{diff}"
        return None
    finally:
        shutil.rmtree(d, ignore_errors=True)


def check_excerpt(ctx, block):
    path = block.marker("excerpt-of")[0][0]
    have = [l.rstrip() for l in (ctx.source / path).read_text().split("\n")]
    want = [l.rstrip() for l in block.text.strip("\n").split("\n")]
    for i in range(len(have) - len(want) + 1):
        if have[i:i + len(want)] == want:
            return None
    first = next((l for l in want if l not in have), None)
    return f"not an excerpt of {path}" + (f": no line '{first}'" if first else ": lines out of order")


def check_block(ctx, block):
    t0 = time.monotonic()
    try:
        if block.marker("excerpt-of"):
            problem = check_excerpt(ctx, block)
        elif block.lang == "yaml":
            problem = check_yaml(ctx, block)
        else:
            problem = check_sh(ctx, block)
    except (DocError, subprocess.TimeoutExpired, OSError) as e:
        problem = str(e)
    return problem, time.monotonic() - t0


def check_docs(ctx, docs, jobs=2, log=print):
    """Runs the examples of the docs; returns (failures, skipped, ran), each a list of text."""
    failures, skipped, pending = [], [], []
    for doc in docs:
        try:
            name = os.path.relpath(doc, ctx.source) if str(doc).startswith(str(ctx.source)) else str(doc)
            found = blocks(name, pathlib.Path(doc).read_text())
        except (DocError, OSError) as e:
            failures.append(str(e))
            continue
        for b in found:
            if b.lang not in ("yaml", "sh") and not b.marker("excerpt-of"):
                continue
            if b.marker("skip"):
                skipped.append(f"{b.where()}: {b.marker('skip')[0][0]}")
            else:
                pending.append(b)
    ran = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for b, (problem, secs) in zip(pending, pool.map(lambda b: check_block(ctx, b), pending)):
            how = "synopsis" if b.marker("synopsis") else b.lang
            if b.marker("excerpt-of"):
                how += " excerpt"

            if b.output is not None:
                how += " + output"
            if b.marker("replace") or b.marker("env"):
                how += ", reduced"
            line = f"{b.where()}: {how} ({secs:.1f} s)"
            if problem:
                failures.append(f"{b.where()}: {problem}")
                log(f"FAIL {line}")
            else:
                ran.append(line)
                log(f"ok   {line}")
    return failures, skipped, ran


def self_test(ctx):
    """The checker itself: the good fixture passes, every broken one fails."""
    fixtures = pathlib.Path(__file__).resolve().parent / "fixtures"
    bad = []
    quiet = lambda *_: None  # noqa: E731
    failures, _, ran = check_docs(ctx, [fixtures / "good.md"], log=quiet)
    if failures or not ran:
        bad.append("good.md should pass:\n" + "\n".join(failures))
    broken = sorted(fixtures.glob("broken_*.md"))
    if not broken:
        bad.append("no broken_*.md fixtures")
    for doc in broken:
        failures, _, _ = check_docs(ctx, [doc], log=quiet)
        if not failures:
            bad.append(f"{doc.name} should fail, passed")
        else:
            print(f"ok   {doc.name} fails: {failures[0].splitlines()[0]}")
    for b in bad:
        print(f"FAIL {b}")
    return 1 if bad else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", required=True, help="build directory holding hunt")
    ap.add_argument("--source", default=str(pathlib.Path(__file__).resolve().parents[2]))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("docs", nargs="*")
    a = ap.parse_args()
    ctx = Context(a.source, a.build)
    if not ctx.hunt.is_file():
        print(f"docs_examples: no hunt in {ctx.build}", file=sys.stderr)
        return 2
    if a.self_test:
        return self_test(ctx)
    docs = a.docs or [ctx.source / "README.md"] + sorted((ctx.source / "docs").glob("*.md"))
    t0 = time.monotonic()
    failures, skipped, ran = check_docs(ctx, docs, a.jobs)
    print(f"\n{len(ran)} blocks ran, {len(failures)} failed, {len(skipped)} skipped "
          f"({time.monotonic() - t0:.0f} s)")
    for s in skipped:
        print(f"skipped {s}")
    for f in failures:
        print(f"\nFAILED {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
