"""orthowatch.plot (python/orthowatch/_plot.py) on matplotlib's Agg backend: the artists it adds
hold the exact data, in the SVG's colours, and a missing matplotlib is a typed error."""

from __future__ import annotations

import random
import sys

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.colors import to_hex  # noqa: E402
from matplotlib.path import Path  # noqa: E402

import orthowatch  # noqa: E402
from orthowatch import _plot  # noqa: E402
from orthowatch._svg import COLOURS  # noqa: E402
from tests.support.holed_shapes import holed_polygon, stretched  # noqa: E402

PILLARED = {"vertices": [(0, 0), (9, 0), (9, 9), (0, 9)],
            "holes": [[(3, 3), (6, 3), (6, 6), (3, 6)]]}


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def _by_gid(artists, gid):
    return [a for a in artists if a.get_gid() == gid]


def _rings(patch):
    """The closed rings of a PathPatch's path, each without its CLOSEPOLY vertex."""
    rings, current = [], []
    for vertex, code in zip(patch.get_path().vertices.tolist(), patch.get_path().codes):
        if code == Path.MOVETO:
            current = [tuple(vertex)]
        elif code == Path.LINETO:
            current.append(tuple(vertex))
        elif code == Path.CLOSEPOLY:
            rings.append(current[:-1] if current[-1] == current[0] else current)
    return rings



def test_route_artists_hold_the_exact_points():
    rng = random.Random(3)
    bends_seen = 0
    for i in range(6):
        polygon = stretched(holed_polygon(rng), rng) if i % 2 else holed_polygon(rng)
        route = orthowatch.solve(polygon)
        ax = orthowatch.plot(polygon, route)
        exact = route.points.tolist()
        (line,) = _by_gid(ax.lines, "route")
        assert line.get_xydata().tolist() == exact
        (start,) = _by_gid(ax.lines, "start")
        (end,) = _by_gid(ax.lines, "end")
        assert start.get_xydata().tolist() == [exact[0]]
        assert end.get_xydata().tolist() == [exact[-1]]
        assert start.get_marker() != end.get_marker()
        bends = _by_gid(ax.lines, "bends")
        if route.bends:
            assert bends[0].get_xydata().tolist() == exact[1:-1]
            bends_seen += route.bends
        else:
            assert bends == []
        assert to_hex(line.get_color()) == COLOURS["route"]
        assert to_hex(start.get_color()) == COLOURS["start"]
        assert to_hex(end.get_color()) == COLOURS["end"]
        assert {a.get_label() for a in ax.lines} >= {"route", "start", "end"}
    assert bends_seen >= 6


def test_polygon_patch_has_its_holes():
    ax = orthowatch.plot(PILLARED)
    (patch,) = _by_gid(ax.patches, "polygon")
    rings = _rings(patch)
    assert len(rings) == 2
    assert sorted(rings[0]) == sorted((float(x), float(y)) for x, y in PILLARED["vertices"])
    assert sorted(rings[1]) == sorted((float(x), float(y)) for x, y in PILLARED["holes"][0])
    assert to_hex(patch.get_facecolor()) == COLOURS["polygon_fill"]
    assert len(ax.lines) == 0  # no route
    # The hole is not filled: the pixel at its centre is the background, one in the floor is not.
    ax.set_xlim(0, 9)
    ax.set_ylim(0, 9)
    fig = ax.figure
    fig.canvas.draw()
    image = np.asarray(fig.canvas.buffer_rgba())
    to_pixel = ax.transData.transform
    height = image.shape[0]

    def colour(x, y):
        px, py = to_pixel((x, y))
        return tuple(image[int(height - py), int(px), :3])

    assert colour(4.5, 4.5) == (255, 255, 255)
    assert colour(1.5, 1.5) != (255, 255, 255)


def test_unseen_region_patches():
    coverage = orthowatch.verify(PILLARED, [(0, 0)])
    ax = orthowatch.plot(PILLARED, [(0, 0)], coverage)
    pieces = _by_gid(ax.patches, "uncovered")
    assert len(pieces) == len(coverage.uncovered) >= 1
    drawn = {p for patch in pieces for r in _rings(patch) for p in r}
    expected = {tuple(p) for piece in coverage.uncovered for r in piece["coordinates"]
                for p in r}
    assert drawn == expected
    assert all(to_hex(p.get_facecolor()) == COLOURS["uncovered_fill"] for p in pieces)
    assert [p.get_label() for p in pieces][0] == "uncovered"
    assert all(label.startswith("_") for label in [p.get_label() for p in pieces][1:])


def test_draws_into_the_given_axes_and_fits_them():
    fig, ax = plt.subplots()
    polygon = [(x * 10 + 100, y * 10) for x, y in PILLARED["vertices"]]
    assert orthowatch.plot(polygon, ax=ax) is ax
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    assert x0 <= 100 and x1 >= 190 and y0 <= 0 and y1 >= 90
    assert ax.get_aspect() == 1.0


def test_missing_matplotlib_is_a_typed_error(monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib.pyplot", None)  # "import" then fails
    with pytest.raises(orthowatch.MissingDependencyError, match=r"pip install orthowatch\[plot\]"):
        orthowatch.plot(PILLARED)
    with pytest.raises(ImportError):
        orthowatch.plot(PILLARED)
    assert issubclass(orthowatch.MissingDependencyError, orthowatch.OrthowatchError)


def test_errors_are_typed():
    with pytest.raises(orthowatch.InvalidPolygonError):
        orthowatch.plot([(0, 0), (1, 0), (1, 1)])
    with pytest.raises(orthowatch.InvalidRouteError):
        orthowatch.plot(PILLARED, [(0, 0), (1, 1)])
