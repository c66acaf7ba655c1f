"""orthowatch.plot: the picture of :func:`to_svg` drawn with matplotlib, an optional extra."""

from __future__ import annotations

from typing import Any, List, Optional, Sequence

from ._api import PolygonLike
from ._errors import MissingDependencyError
from ._formats import Ring
from ._verify_api import Coverage, RouteLike
from ._svg import COLOURS, UNCOVERED_OPACITY, Drawing, drawing

INSTALL_HINT = "pip install orthowatch[plot]"


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as exc:
        raise MissingDependencyError(
            f"orthowatch.plot needs matplotlib, which is not installed ({exc}): "
            f"{INSTALL_HINT}") from None
    return plt


def _compound_path(rings: Sequence[Ring]) -> Any:
    """One matplotlib Path of closed rings; holes run against the outer ring, so either fill
    rule leaves them out."""
    from matplotlib.path import Path

    vertices: List[Any] = []
    codes: List[Any] = []
    for ring in rings:
        vertices += [list(p) for p in ring]
        codes += [Path.MOVETO] + [Path.LINETO] * (len(ring) - 2) + [Path.CLOSEPOLY]
    return Path(vertices, codes)


def _draw_route(ax: Any, d: Drawing) -> None:
    xs, ys = [p[0] for p in d.route], [p[1] for p in d.route]
    ax.plot(xs, ys, color=COLOURS["route"], linewidth=2, label="route", gid="route", zorder=3)
    if d.bends:
        ax.plot([xs[i] for i in d.bends], [ys[i] for i in d.bends], linestyle="none",
                marker="o", markerfacecolor=COLOURS["bend"], markeredgecolor=COLOURS["route"],
                label="bends", gid="bends", zorder=4)
    ax.plot([xs[-1]], [ys[-1]], linestyle="none", marker="s", markersize=9,
            color=COLOURS["end"], label="end", gid="end", zorder=5)
    ax.plot([xs[0]], [ys[0]], linestyle="none", marker="o", markersize=8,
            color=COLOURS["start"], label="start", gid="start", zorder=6)


def plot(polygon: PolygonLike, route: Optional[RouteLike] = None,
         coverage: Optional[Coverage] = None, ax: Optional[Any] = None) -> Any:
    """Draws the polygon, a route and the unseen region with matplotlib; returns the Axes.

    The same picture as :func:`to_svg`, in the same colours: the polygon with its holes left
    out, the route with its start (a circle), end (a square) and bends (white dots), and the
    unseen region of a :class:`Coverage` in a warning orange. Each artist has a ``gid`` and a
    ``label``: ``"polygon"`` and ``"uncovered"`` (patches), ``"route"``, ``"bends"``,
    ``"start"`` and ``"end"`` (lines), so ``ax.legend()`` names them (the unseen pieces after
    the first are labelled ``"_uncovered"``, which the legend leaves out). The axes get an equal
    aspect ratio and are rescaled to the drawing. matplotlib is an optional extra
    (``pip install orthowatch[plot]``), imported only here.

    Parameters
    ----------
    polygon : array_like or geometry
        Any polygon in the forms :func:`solve` takes, checked as solve checks it.
    route : Route, array_like or geometry, optional
        A :class:`Route` or any route form :func:`verify` takes.
    coverage : Coverage, optional
        What :func:`verify` found; its ``uncovered`` region is drawn.
    ax : matplotlib.axes.Axes, optional
        Where to draw; by default a new figure's axes (``matplotlib.pyplot.subplots()``).

    Returns
    -------
    matplotlib.axes.Axes

    Raises
    ------
    MissingDependencyError
        matplotlib is not installed (an ImportError too).
    InvalidPolygonError
        The polygon is not a simple orthogonal polygon.
    InvalidRouteError
        The route has no points, a non-finite point or a diagonal segment.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import orthowatch
    >>> u = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    >>> ax = orthowatch.plot(u, orthowatch.solve(u, start=(0, 0)))
    >>> [line.get_gid() for line in ax.lines]
    ['route', 'end', 'start']
    >>> ax.lines[0].get_xydata().tolist()
    [[0.0, 0.0], [2.0, 0.0]]
    """
    plt = _pyplot()
    from matplotlib.patches import PathPatch

    d = drawing(polygon, route, coverage)
    if ax is None:
        _, ax = plt.subplots()
    ax.add_patch(PathPatch(_compound_path(d.rings), facecolor=COLOURS["polygon_fill"],
                           edgecolor=COLOURS["polygon_edge"], linewidth=1.5, label="polygon",
                           gid="polygon", zorder=1))
    for k, piece in enumerate(d.uncovered):
        ax.add_patch(PathPatch(_compound_path(piece), facecolor=COLOURS["uncovered_fill"],
                               edgecolor=COLOURS["uncovered_edge"], alpha=UNCOVERED_OPACITY,
                               label="uncovered" if k == 0 else "_uncovered", gid="uncovered",
                               zorder=2))
    if d.route:
        _draw_route(ax, d)
    ax.set_aspect("equal")
    ax.autoscale_view()
    return ax
