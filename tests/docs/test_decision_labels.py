#!/usr/bin/python3
"""Keeps the decision labels of the code true to docs/decisions.md.

The sources (code, tests, worlds, sweeps, scripts) and the docs cite decisions by label:
A.. for the BCSLA paper, B.. for LILCS, C.. for DDR, as in "(A1)", "A5d" or "C1–C8".
This check fails when

  * a label used in a source file or a doc is not defined in docs/decisions.md (a heading
    "### A5: ..." defines A5, a bold "**A5d**" defines A5d; A5 does not define A5d);
  * a source file uses a label but never names docs/decisions.md, so a reader could not
    find what it means;
  * a source file still cites the restated specifications a clone does not have
    ("spec C4", "spec §7", "the spec's reference run", "the spec's choice");
  * a "§" number in a source or a doc is not a section of any of the three papers (the
    restated specifications numbered theirs §1..§13: "§10.5" is one of those).

The docs are checked for the first and the last rule only.

  test_decision_labels.py [--root DIR]   check the tree at DIR (default: this repository)
  test_decision_labels.py --self-test    prove that each rule fails on a tree built to break it
"""
import argparse
import os
import re
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
SELF = os.path.relpath(os.path.abspath(__file__), REPO).replace(os.sep, "/")
DECISIONS = "docs/decisions.md"

# A label: A, B or C, one or two digits, an optional sub-letter a-d; not part of a word, a
# hex colour, a path or a version ("kA1", "0xA1", "#A1", "v1.A2" do not count).
LABEL = re.compile(r"(?<![\w#.\-/])([ABC][0-9]{1,2}[a-d]?)(?![\w])")
DEFINED_HEADING = re.compile(r"^#{2,4}\s+([ABC][0-9]{1,2}[a-d]?)\b", re.M)
DEFINED_BOLD = re.compile(r"\*\*([ABC][0-9]{1,2}[a-d]?)\*\*")
# Citations of the restated specifications, which live outside the repository.
SPEC_REF = re.compile(r"\bspec(?:'s)?\s*(?:C[0-9]|§|reference|choice|wrap)", re.I)

# The papers' own sections: BCSLA §1-§7 (§4.1-§4.6, §4.2.1-§4.2.3), DDR §1-§6 (§3.1, §3.2,
# §4.1, §4.2), LILCS §I-§IV (§II-A-§II-E).
PAPER_SECTIONS = ({str(n) for n in range(1, 8)} | {f"4.{n}" for n in range(1, 7)}
                  | {"4.2.1", "4.2.2", "4.2.3", "3.1", "3.2"}
                  | {"I", "II", "III", "IV"} | {f"II-{c}" for c in "ABCDE"})
SECTION = re.compile(r"§\s*([0-9]+(?:\.[0-9]+)*|[IVX]+(?:-[A-Z])?)")

SOURCE_EXT = (".h", ".hpp", ".cpp", ".cc", ".c", ".py", ".sh", ".yaml", ".yml", ".mjs",
              ".js", ".cmake", ".in", ".sbatch", ".html", ".css")
SKIP_DIRS = {".git", "node_modules", "__pycache__", "out"}


def is_skipped_dir(name):
    return name in SKIP_DIRS or name.startswith("build")


def tree_files(root):
    """(relative path, kind) of every file checked: kind 'doc' or 'source'."""
    for d, dirs, files in os.walk(root):
        dirs[:] = sorted(x for x in dirs if not is_skipped_dir(x))
        for f in sorted(files):
            rel = os.path.relpath(os.path.join(d, f), root).replace(os.sep, "/")
            if rel == SELF:
                continue  # its fixtures break every rule on purpose
            if f.endswith(".md"):
                yield rel, "doc"
            elif f.endswith(SOURCE_EXT) or f == "CMakeLists.txt":
                yield rel, "source"


def defined_labels(text):
    return set(DEFINED_HEADING.findall(text)) | set(DEFINED_BOLD.findall(text))


def check(root):
    """The problems found in the tree at root, as 'path:line: message' strings."""
    path = os.path.join(root, DECISIONS)
    if not os.path.isfile(path):
        return [f"{DECISIONS}: missing"]
    with open(path, encoding="utf-8") as f:
        defined = defined_labels(f.read())
    if not defined:
        return [f"{DECISIONS}: defines no label"]
    problems = []
    for rel, kind in tree_files(root):
        try:
            with open(os.path.join(root, rel), encoding="utf-8") as f:
                text = f.read()
        except UnicodeDecodeError:
            continue  # not text
        names_page = DECISIONS in text or rel == DECISIONS
        for n, line in enumerate(text.split("\n"), 1):
            for label in LABEL.findall(line):
                if label not in defined:
                    problems.append(f"{rel}:{n}: label {label} is not defined in {DECISIONS}")
                elif kind == "source" and not names_page:
                    problems.append(f"{rel}:{n}: label {label} used, but the file never names {DECISIONS}")
                    names_page = True  # once per file is enough
            for section in SECTION.findall(line):
                if section not in PAPER_SECTIONS:
                    problems.append(f"{rel}:{n}: §{section} is not a section of the papers")
            if kind == "source":
                m = SPEC_REF.search(line)
                if m:
                    problems.append(f"{rel}:{n}: cites the restated specification: '{m.group(0)}'")
    return problems


def write(root, rel, text):
    path = os.path.join(root, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


PAGE = "# Decisions\n\n### A1: one\n\n### A5: several\n\n- **A5d** ties\n\n### C4: turn law\n"
CLEAN = ("// Labels such as (A1) are the decisions listed in docs/decisions.md.\n"
         "// (A1), A5d, C4; not labels: kA1, 0xA1, #A1B2C3, A1B, path/A1; bcsla §4.2.3, lilcs §II-E\n")


def self_test():
    """Each case: (what it shows, files over the clean tree, expected problem or None)."""
    cases = [
        ("a clean tree passes", {}, None),
        ("an undefined label fails", {"strategies/x.h": "// decisions A2 of docs/decisions.md\n"},
         "label A2 is not defined"),
        ("a sub-label needs its own definition",
         {"tests/x.cpp": "// docs/decisions.md: (A5c)\n"}, "label A5c is not defined"),
        ("an undefined label in a doc fails", {"docs/other.md": "see B9\n"}, "label B9 is not defined"),
        ("a label in a file that never names the page fails", {"worlds/w.yaml": "dt: 1  # (C4)\n"},
         "never names docs/decisions.md"),
        ("'spec C4' fails", {"strategies/y.cpp": "// Eq. 16 (spec C4); docs/decisions.md\n"},
         "cites the restated specification"),
        ("'Spec §7' fails", {"tests/z.cpp": "// --- Spec §7, row by row\n"}, "cites the restated specification"),
        ("a section no paper has fails", {"strategies/s.cpp": "// turn right (§10.5)\n"},
         "§10.5 is not a section of the papers"),
        ("'the spec's reference run' fails", {"apps/a.cpp": "// the spec's reference run\n"},
         "cites the restated specification"),
        ("a missing page fails", {DECISIONS: None}, f"{DECISIONS}: missing"),
    ]
    failures = 0
    for what, files, expected in cases:
        with tempfile.TemporaryDirectory() as root:
            write(root, DECISIONS, PAGE)
            write(root, "strategies/clean.h", CLEAN)
            write(root, "docs/results.md", "A1 and C4 hold; A5d too.\n")
            for rel, text in files.items():
                if text is None:
                    os.remove(os.path.join(root, rel))
                else:
                    write(root, rel, text)
            problems = check(root)
        ok = not problems if expected is None else any(expected in p for p in problems)
        print(f"{'ok  ' if ok else 'FAIL'} {what}: {problems or 'no problem'}")
        failures += not ok
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default=REPO, help="the tree to check (default: this repository)")
    ap.add_argument("--self-test", action="store_true", help="check the checker on broken trees")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    problems = check(args.root)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} problem(s); the labels are defined in {DECISIONS}")
        return 1
    with open(os.path.join(args.root, DECISIONS), encoding="utf-8") as f:
        n = len(defined_labels(f.read()))
    print(f"ok: {n} labels defined in {DECISIONS}; every citation in the tree is one of them")
    return 0


if __name__ == "__main__":
    sys.exit(main())
