"""docs/tutorial.md runs as written: every Python block in order, in one namespace, in a temporary
working directory (the doctest blocks with no failure, the others as scripts); its command lines
exit as it says and agree with its Python; and scripts/make_pictures.py writes the committed
pictures (docs/images/tutorial-*.svg, office-clearance.svg) byte for byte."""

from __future__ import annotations

import doctest
import json
import re
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

import orthowatch  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
TUTORIAL = ROOT / "docs" / "tutorial.md"
IMAGES = ROOT / "docs" / "images"
SCRIPT = ROOT / "scripts" / "make_pictures.py"
PICTURES = ["tutorial-map.svg", "tutorial-route.svg", "tutorial-wide.svg", "tutorial-axis.svg",
            "office-clearance.svg"]

# The command lines the tutorial gives, in its order, with the exit status it says they have;
# run in the tutorial's map folder, where its Python wrote map.yaml and plan.geojson.
COMMANDS = [
    ("orthowatch solve map.yaml --start 1 1 --clearance 0.25 --simplify 0.15", 2),
    ("orthowatch solve plan.geojson --start 1 1 --clearance 0.25 --json > route.json", 0),
    ("orthowatch verify plan.geojson route.json --clearance 0.25 --check", 0),
    ("orthowatch solve plan.geojson --start 1 1 --clearance 0.25 --format ros-path --svg "
     "route.svg > path.json", 0),
    ("orthowatch solve plan.geojson --start 1 1 --clearance 0.25 --visibility axis --unseen "
     "report", 0),
]


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def _blocks(markdown):
    return re.findall(r"^```python\n(.*?)^```", markdown, flags=re.S | re.M)


def _run_tutorial():
    """Runs the blocks as a reader would, in order; returns the namespace and the doctest
    counts (failed, attempted)."""
    namespace = {"__name__": "tutorial"}
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    scripts = 0
    for i, block in enumerate(_blocks(TUTORIAL.read_text(encoding="utf-8"))):
        name = f"docs/tutorial.md, block {i + 1}"
        if block.lstrip().startswith(">>>"):
            test = parser.get_doctest(block, namespace, name, str(TUTORIAL), 0)
            runner.run(test, clear_globs=False)
            namespace = test.globs  # a DocTest works on a copy of the namespace it is given
        else:
            exec(compile(block, name, "exec"), namespace)
            scripts += 1
    assert scripts >= 1  # the map is made by a plain script block
    return namespace, runner.summarize(verbose=False)


def _shell(command, cwd):
    """A tutorial command line, its `orthowatch` this interpreter's, run by sh in cwd."""
    assert command.startswith("orthowatch ")
    line = f"{shlex.quote(sys.executable)} -m orthowatch {command[len('orthowatch '):]}"
    return subprocess.run(line, shell=True, cwd=cwd, capture_output=True, text=True, timeout=120)


def test_tutorial_runs_and_its_command_lines_do_what_it_says(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))  # the tutorial's mkdtemp goes here
    t, (failed, attempted) = _run_tutorial()
    assert failed == 0 and attempted >= 40, (failed, attempted)

    folder = t["folder"]
    assert folder.parent == tmp_path
    # the picture the tutorial draws is the committed one
    assert (folder / "route.svg").read_bytes() == (IMAGES / "tutorial-route.svg").read_bytes()

    text = " ".join(TUTORIAL.read_text(encoding="utf-8").split())
    for command, status in COMMANDS:
        assert f"`{command}`" in text, command
        proc = _shell(command, folder)
        assert proc.returncode == status, (command, proc.returncode, proc.stderr)
        assert "Traceback" not in proc.stderr, proc.stderr
    # the command line's route, nav_msgs/Path and picture are the Python ones
    route, path = t["route"], t["path"]
    cli_route = json.loads((folder / "route.json").read_text())
    assert cli_route["route"] == route.points.tolist() and cli_route["unseen"] == []
    cli_path = json.loads((folder / "path.json").read_text())
    assert cli_path["header"] == path["header"]
    assert [{k: {f: float(v) for f, v in part.items()} for k, part in p["pose"].items()}
            for p in cli_path["poses"]] == [p["pose"] for p in path["poses"]]
    assert (folder / "route.svg").read_text() == orthowatch.to_svg(t["plan"], route)


def test_make_pictures_writes_the_committed_pictures(tmp_path):
    out = tmp_path / "images"
    proc = subprocess.run([sys.executable, str(SCRIPT), str(out)], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in out.iterdir()) == sorted(PICTURES)
    committed = sorted(p.name for p in IMAGES.glob("tutorial-*.svg"))
    assert committed == sorted(n for n in PICTURES if n.startswith("tutorial-"))
    for name in PICTURES:
        assert (out / name).read_bytes() == (IMAGES / name).read_bytes(), (
            f"docs/images/{name} is stale: run python scripts/make_pictures.py")
