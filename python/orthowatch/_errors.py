"""Exception classes of orthowatch, all rooted at :class:`OrthowatchError`."""

from __future__ import annotations

from typing import Optional, Tuple


class OrthowatchError(Exception):
    """Root of every error orthowatch raises."""


class InvalidPolygonError(OrthowatchError, ValueError):
    """The input is not a valid orthogonal polygon (or not one the algorithm accepts).

    ``defect`` names what is wrong (``"self_intersection"``, ``"not_axis_parallel"``,
    ``"rings_touch"``, ``"hole_outside"``, ``"multiple_pieces"``, ...), ``ring`` the ring it is
    in (0 the outer ring, k the k-th hole, as in a GeoJSON Polygon's coordinates) and
    ``vertex`` the index of the offending vertex in that ring of the caller's input (None when
    no single vertex is to blame).
    """

    defect: Optional[str] = None
    vertex: Optional[int] = None
    ring: int = 0

    def __init__(self, message: str, *, defect: Optional[str] = None,
                 vertex: Optional[int] = None, ring: int = 0) -> None:
        super().__init__(message)
        if defect is not None:
            self.defect = defect
        self.vertex = vertex
        self.ring = ring


class NotMonotoneError(InvalidPolygonError):
    """A simple orthogonal polygon that is not x-monotone."""

    defect = "not_monotone"


class NotPathPolygonError(NotMonotoneError):
    """A simple orthogonal polygon that is neither x-monotone nor a path polygon: a rectangle of
    its vertical decomposition has three or more neighbours (the message says which and where).
    It is a NotMonotoneError too, so code written for x-monotone-only solving still catches it."""

    defect = "not_path_polygon"


class InvalidStartError(OrthowatchError, ValueError):
    """The fixed variant's start point is not a finite point on the boundary of P."""


class InvalidRouteError(OrthowatchError, ValueError):
    """A route that is not a route in P: no points, a non-finite coordinate, a diagonal segment,
    or a point or segment outside P. ``index`` is the offending route point (None if none)."""

    index: Optional[int] = None


class InvalidArgumentError(OrthowatchError, ValueError):
    """An option or argument that orthowatch cannot use (unknown model, wrong array shape...)."""


class StepLimitError(InvalidArgumentError):
    """``algorithm="optimal"`` stopped at its step limit (``max_steps``) before it finished.

    ``algorithm="auto"`` never raises it: it returns its best covering route instead."""


class MissingDependencyError(OrthowatchError, ImportError):
    """An optional dependency is not installed (matplotlib for ``plot``, Pillow for PNG maps);
    the message says what to install. It is an ImportError too, so ``except ImportError``
    catches it."""


class ClearanceError(OrthowatchError):
    """A robot of the requested clearance cannot do the job.

    ``reason`` is ``"does_not_fit"`` (its square footprint fits nowhere in P),
    ``"unseeable"`` (under "axis": part of P is seen from no point where the robot can go,
    proven; typically the r x r squares in convex corners) or ``"part_unseen"`` (part of P stays
    unseen from the route planned: a gap narrower than the robot, a part of the building it
    cannot reach; not proven unseeable).
    ``witness`` is an unseen point (x, y), None for ``"does_not_fit"``; ``pieces`` is the number
    of pieces the robot's free space falls into. ``solve(..., unseen="report")`` returns the
    route with the unseen region instead (``Route.unseen``).
    """

    reason: str = "does_not_fit"
    witness: Optional[Tuple[float, float]] = None
    pieces: int = 0


__all__ = [
    "ClearanceError",
    "MissingDependencyError",
    "OrthowatchError",
    "InvalidPolygonError",
    "NotMonotoneError",
    "NotPathPolygonError",
    "InvalidStartError",
    "InvalidRouteError",
    "InvalidArgumentError",
    "StepLimitError",
]


def shown(value: object) -> str:
    """repr for an error message, shortened for the integers of hundreds of digits that hostile
    input brings."""
    text = repr(value)
    return text if len(text) <= 40 else f"{text[:12]}...({len(text)} characters)"
