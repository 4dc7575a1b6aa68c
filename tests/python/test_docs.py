# The Python examples of docs/python.md and README.md run as written.
import re


def python_blocks(path):
    return re.findall(r"```python\n(.*?)```", path.read_text(), re.S)


def test_docs_python_examples_run(in_source):
    blocks = python_blocks(in_source / "docs/python.md")
    assert len(blocks) >= 2
    scope = {}
    for code in blocks:
        exec(compile(code, "docs/python.md", "exec"), scope)
    assert scope["image"].shape == (300, 400, 3)
    assert scope["summary"]["collisions"] == 0


def test_readme_python_example_runs(in_source, capsys):
    blocks = python_blocks(in_source / "README.md")
    assert len(blocks) == 1
    assert len(blocks[0].strip().splitlines()) <= 10
    scope = {}
    exec(compile(blocks[0], "README.md", "exec"), scope)
    assert scope["obs"]["robot_1"].shape == (51,)
    outcome, steps = capsys.readouterr().out.split()
    assert outcome == "captured" and int(steps) > 0
