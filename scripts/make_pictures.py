"""Draws the SVG pictures of docs/tutorial.md and the README's office plan with orthowatch.to_svg.

    python scripts/make_pictures.py [OUT_DIR]      # default: docs/images

- tutorial-map.svg, tutorial-route.svg, tutorial-wide.svg, tutorial-axis.svg: the plan and the
  routes of docs/tutorial.md, taken from running the tutorial's own Python blocks (in order, in
  one namespace, as tests/api/test_tutorial.py runs them), so the pictures are of its code.
- office-clearance.svg: a generated office plan with holes (a courtyard, an island, two
  pillars) and the route of a robot 0.8 m wide under "rect", checked with orthowatch.verify.

Needs the default build (verify links CGAL), numpy and matplotlib (the tutorial calls
orthowatch.plot). tests/api/test_tutorial.py checks that the committed files are what this
script writes, byte for byte.
"""

from __future__ import annotations

import doctest
import os
import pathlib
import re
import sys
import tempfile
from typing import Any, Dict

os.environ.setdefault("MPLBACKEND", "Agg")

import orthowatch  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
TUTORIAL = ROOT / "docs" / "tutorial.md"

# The README's office plan: generate(200, kind="office", seed=3, holes=4), a dock in the main
# corridor, a robot of half-width 0.4 (0.8 m wide: it passes the doors, 1 or 2 wide).
OFFICE = dict(n_vertices=200, kind="office", seed=3, holes=4)
OFFICE_DOCK = (1.5, 1.5)
OFFICE_CLEARANCE = 0.4


def python_blocks(markdown: str) -> list:
    """The ```python blocks of a Markdown text, in order."""
    return re.findall(r"^```python\n(.*?)^```", markdown, flags=re.S | re.M)


def run_tutorial(path: pathlib.Path = TUTORIAL) -> Dict[str, Any]:
    """Runs every Python block of the tutorial in order in one namespace: a block that starts
    with ``>>>`` as a doctest (any failure is an error), any other as a script. Returns the
    namespace."""
    namespace: Dict[str, Any] = {"__name__": "tutorial"}
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    for i, block in enumerate(python_blocks(path.read_text(encoding="utf-8"))):
        name = f"{path.name}, block {i + 1}"
        if block.lstrip().startswith(">>>"):
            test = parser.get_doctest(block, namespace, name, str(path), 0)
            runner.run(test, clear_globs=False)
            namespace = test.globs  # a DocTest copies the namespace it is given
        else:
            exec(compile(block, name, "exec"), namespace)
    failed, attempted = runner.summarize(verbose=False)
    if failed or not attempted:
        raise SystemExit(f"{path}: {failed} of {attempted} examples failed")
    return namespace


def pictures() -> Dict[str, str]:
    """Every picture's file name and SVG text."""
    with tempfile.TemporaryDirectory() as scratch:  # the tutorial's map folder goes in here
        saved = tempfile.tempdir
        tempfile.tempdir = scratch
        try:
            t = run_tutorial()
        finally:
            tempfile.tempdir = saved
    plan = t["plan"]
    out = {
        "tutorial-map.svg": orthowatch.to_svg(plan),
        "tutorial-route.svg": orthowatch.to_svg(plan, t["route"], t["check"]),
        "tutorial-wide.svg": orthowatch.to_svg(plan, t["wide"], t["wide_check"]),
        "tutorial-axis.svg": orthowatch.to_svg(plan, t["scan"], t["scan_check"]),
    }
    office = orthowatch.generate(**OFFICE)
    route = orthowatch.solve(office, start=OFFICE_DOCK, clearance=OFFICE_CLEARANCE)
    check = orthowatch.verify(office, route, clearance=OFFICE_CLEARANCE)
    if not (check.covers and check.keeps_clearance):
        raise SystemExit(f"the office route does not cover or keep its clearance: {check}")
    out["office-clearance.svg"] = orthowatch.to_svg(office, route, check)
    return out


def main(argv: list) -> int:
    if len(argv) > 1:
        raise SystemExit("usage: python scripts/make_pictures.py [OUT_DIR]")
    folder = pathlib.Path(argv[0]) if argv else ROOT / "docs" / "images"
    folder.mkdir(parents=True, exist_ok=True)
    for name, svg in pictures().items():
        (folder / name).write_bytes(svg.encode("utf-8"))
        print(folder / name)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
