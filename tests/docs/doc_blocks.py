"""The fenced examples of a Markdown file and the docs-test markers that say how to run them.

A marker is an HTML comment on the line(s) right above a fence (invisible when the page is
rendered):

    <!-- docs-test: skip "why" -->             not run; listed with its reason
    <!-- docs-test: error "text" -->           a yaml block: must fail, exit 2, stderr has text
    <!-- docs-test: env NAME=VALUE ... -->     sh: extra environment
    <!-- docs-test: replace "old" "new" -->    sh/yaml: run the block with old replaced by new
                                               (a reduced-size variant); repeatable
    <!-- docs-test: setup "commands" -->       sh: run first, in the same scratch directory
    <!-- docs-test: fragment-of PATH -->       yaml: a part of a file: merged into PATH (a
                                               shipped world or sweep) and checked as that
    <!-- docs-test: synopsis -->               sh: usage lines `hunt SUB [--opt]...`: every
                                               option must be in `hunt SUB --help`
    <!-- docs-test: output -->                 above a ```text block: the stdout of the sh
                                               block before it, compared line by line
    <!-- docs-test: file NAME -->              yaml: also saved as NAME for the doc's later
                                               blocks (a tutorial's "save this as NAME")
    <!-- docs-test: excerpt-of PATH -->        any block: its lines appear, in a row, in the
                                               tree's file PATH (code quoted from an example)
"""
import re
import shlex
from dataclasses import dataclass, field

FENCE = re.compile(r"^(\s*)```(\w*)\s*$")
MARKER = re.compile(r"^\s*<!--\s*docs-test:\s*(\w[\w-]*)\s*(.*?)\s*-->\s*$")
KINDS = {"skip", "error", "env", "replace", "setup", "fragment-of", "synopsis", "output", "file",
         "excerpt-of"}


class DocError(Exception):
    """A malformed marker or fence, named by file and line."""


@dataclass
class Block:
    path: str            # the doc, as given
    line: int            # 1-based line of the opening fence
    lang: str            # yaml, sh, text, ...
    text: str            # the content, the fence's indentation removed
    markers: list = field(default_factory=list)   # (kind, [args]) in file order
    output: "Block | None" = None                  # the ```text block a marker ties to it
    files: list = field(default_factory=list)     # (name, text) saved by earlier blocks

    def where(self):
        return f"{self.path}:{self.line}"

    def marker(self, kind):
        return [args for k, args in self.markers if k == kind]


def _parse_marker(path, lineno, kind, rest):
    if kind not in KINDS:
        raise DocError(f"{path}:{lineno}: unknown docs-test marker '{kind}'")
    try:
        args = shlex.split(rest)
    except ValueError as e:
        raise DocError(f"{path}:{lineno}: docs-test {kind}: {e}") from None
    want = {"skip": 1, "error": 1, "replace": 2, "setup": 1, "fragment-of": 1,
            "synopsis": 0, "output": 0, "file": 1, "excerpt-of": 1}.get(kind)
    if kind == "file" and args and ("/" in args[0] or args[0].startswith(".")):
        raise DocError(f"{path}:{lineno}: docs-test file: a plain file name, got '{args[0]}'")
    if want is not None and len(args) != want:
        raise DocError(f"{path}:{lineno}: docs-test {kind} takes {want} argument(s), got {len(args)}")
    if kind == "env" and (not args or any("=" not in a for a in args)):
        raise DocError(f"{path}:{lineno}: docs-test env takes NAME=VALUE arguments")
    return kind, args


def blocks(path, text):
    """Every fenced block of the Markdown text, with the markers right above it."""
    lines = text.split("\n")
    out, pending, i = [], [], 0
    while i < len(lines):
        m = MARKER.match(lines[i])
        if m:
            pending.append(_parse_marker(path, i + 1, m.group(1), m.group(2)))
            i += 1
            continue
        f = FENCE.match(lines[i])
        if not f:
            if lines[i].strip() and pending:
                raise DocError(f"{path}:{i + 1}: a docs-test marker must be right above a fence")
            i += 1
            continue
        indent, lang, start = f.group(1), f.group(2), i
        body, i = [], i + 1
        while i < len(lines) and not re.match(r"^\s*```\s*$", lines[i]):
            line = lines[i]
            body.append(line[len(indent):] if line.startswith(indent) else line.lstrip())
            i += 1
        if i == len(lines):
            raise DocError(f"{path}:{start + 1}: fence never closed")
        out.append(Block(path, start + 1, lang, "\n".join(body) + "\n", pending))
        pending, i = [], i + 1
    if pending:
        raise DocError(f"{path}: a docs-test marker at the end of the file has no fence")
    # An `output` marker ties its block to the sh block before it; `file` blocks are given
    # to every later block.
    tied, files = [], []
    for b in out:
        b.files = list(files)
        for (name,) in b.marker("file"):
            if b.lang != "yaml":
                raise DocError(f"{b.where()}: docs-test file is for yaml blocks")
            files.append((name, b.text))
        if b.marker("output"):
            if not tied or tied[-1].lang != "sh":
                raise DocError(f"{b.where()}: an output block must follow an sh block")
            if tied[-1].output is not None:
                raise DocError(f"{b.where()}: the sh block before already has an output block")
            tied[-1].output = b
            continue
        tied.append(b)
    return tied
