"""The Python face of orthowatch: plain functions, numpy in and out."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._errors import InvalidArgumentError, InvalidPolygonError, InvalidStartError

VISIBILITY_MODELS = ("rect", "axis")
ALGORITHMS = ("auto", "paper", "heuristic", "optimal")
ORIENTATIONS = ("auto", "x", "y")

# Largest magnitude below which every integer is a double; beyond it a coordinate would change.
_EXACT_INT_LIMIT = 2**53

PolygonLike = Union[np.ndarray, Sequence[Sequence[float]], Mapping[str, Any], Any]


@dataclass(frozen=True)
class Route:
    """A route: an orthogonal polyline inside P (docs/definitions.md).

    ``points`` is a read-only (k, 2) float64 array with no repeated consecutive points and no
    straight-through middle points, so ``bends == max(k - 2, 0)``.
    """

    points: np.ndarray
    bends: int
    length: float
    visibility: str
    algorithm: str  # the algorithm that found it: "paper", "heuristic" or "optimal" (never "auto")
    orientation: str = "x"  # the frame the route was found in: "x" or "y" (never "auto")

    @property
    def __geo_interface__(self) -> Dict[str, Any]:
        coords = [tuple(map(float, p)) for p in self.points]
        if len(coords) == 1:
            return {"type": "Point", "coordinates": coords[0]}
        return {"type": "LineString", "coordinates": coords}

    def __repr__(self) -> str:
        return (
            f"Route(bends={self.bends}, length={self.length!r}, points={len(self.points)}, "
            f"visibility={self.visibility!r}, algorithm={self.algorithm!r}, "
            f"orientation={self.orientation!r})"
        )


def _ring_from_mapping(obj: Mapping[str, Any]) -> Any:
    """The exterior ring of a GeoJSON-like Polygon/Feature, or the ``vertices`` of our format."""
    if "vertices" in obj:
        return obj["vertices"]
    kind = obj.get("type")
    if kind == "Feature":
        geometry = obj.get("geometry")
        if not isinstance(geometry, Mapping):
            raise InvalidArgumentError("GeoJSON Feature has no geometry")
        return _ring_from_mapping(geometry)
    if kind == "Polygon":
        rings = obj.get("coordinates")
        if not isinstance(rings, (list, tuple)) or not rings:
            raise InvalidArgumentError("GeoJSON Polygon 'coordinates' must be a non-empty list of rings")
        if not all(isinstance(ring, (list, tuple)) for ring in rings):
            raise InvalidArgumentError("GeoJSON Polygon 'coordinates' must be a list of rings")
        if len(rings) > 1:
            raise InvalidPolygonError(
                f"polygon has {len(rings) - 1} hole(s); orthowatch needs a simple polygon",
                defect="holes",
            )
        return rings[0]
    raise InvalidArgumentError(
        f"expected a GeoJSON Polygon or Feature, or a mapping with 'vertices'; got type {kind!r}"
    )


def _not_representable(value: Any) -> InvalidArgumentError:
    return InvalidArgumentError(f"coordinate {value!r} is not exactly representable as a double")


def _exact_from_objects(arr: np.ndarray) -> np.ndarray:
    """Python numbers (ints of any size, floats, Fractions, Decimals...) to float64, exactly."""
    out = np.empty(arr.shape, dtype=np.float64)
    flat_out = out.reshape(-1)
    for i, value in enumerate(arr.reshape(-1)):
        if isinstance(value, (bool, np.bool_)):
            raise InvalidArgumentError(f"coordinate {value!r} is a boolean, not a number")
        try:
            as_float = float(value)
        except (TypeError, ValueError, OverflowError):
            if isinstance(value, (int, np.integer)):
                raise _not_representable(value) from None
            raise InvalidArgumentError(f"coordinate {value!r} is not a number") from None
        # Python compares int/Fraction/Decimal with float exactly; NaN is left to the core.
        if as_float == as_float and as_float != value:
            raise _not_representable(value)
        flat_out[i] = as_float
    return out


def _exact_float64(arr: np.ndarray) -> np.ndarray:
    """Converts coordinates to float64, refusing any value the conversion would change."""
    kind = arr.dtype.kind
    if kind == "f":
        if arr.dtype.itemsize <= 8:  # float16/32/64 widen exactly
            return arr.astype(np.float64, copy=False)
        out = arr.astype(np.float64)  # long double: check that nothing was rounded
        changed = (out.astype(arr.dtype) != arr) & ~np.isnan(arr)
        if changed.any():
            raise _not_representable(arr[changed][0])
        return out
    if kind in "iu":
        out = arr.astype(np.float64)
        big = (arr > _EXACT_INT_LIMIT) | (arr < -_EXACT_INT_LIMIT)
        for value in arr[big]:  # rare: only integers beyond 2**53 need an exact look
            if int(float(int(value))) != int(value):
                raise _not_representable(int(value))
        return out
    if kind == "O":
        return _exact_from_objects(arr)
    raise InvalidArgumentError(f"coordinates must be numbers, got dtype {arr.dtype}")


def as_vertex_array(polygon: PolygonLike) -> np.ndarray:
    """The polygon's vertices as a C-contiguous (n, 2) float64 array.

    Accepts an (n, 2) array-like, a shapely Polygon, any object with ``__geo_interface__``, or a
    GeoJSON-like mapping (Polygon, Feature, or ``{"vertices": ...}``). A C-contiguous float64
    array is returned as is, without a copy. Values that a double cannot hold exactly are
    refused (InvalidArgumentError), never rounded.
    """
    if hasattr(polygon, "__geo_interface__") and not isinstance(polygon, np.ndarray):
        polygon = polygon.__geo_interface__
    if isinstance(polygon, Mapping):
        polygon = _ring_from_mapping(polygon)
    try:
        # Sequences go through Python objects so that numpy cannot round a big int mixed
        # with floats before we look at it.
        arr = polygon if isinstance(polygon, np.ndarray) else np.asarray(polygon, dtype=object)
    except (TypeError, ValueError) as exc:
        raise InvalidArgumentError(f"cannot read vertices: {exc}") from None
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise InvalidArgumentError(f"vertices must have shape (n, 2), got {arr.shape}")
    return np.ascontiguousarray(_exact_float64(arr))


def _check_option(name: str, value: str, allowed: Tuple[str, ...]) -> None:
    if value not in allowed:
        raise InvalidArgumentError(f"unknown {name} {value!r} (expected one of {allowed})")


def _start_tuple(start: Optional[Sequence[float]]) -> Optional[Tuple[float, float]]:
    if start is None:
        return None
    coords = _exact_float64(np.asarray(start, dtype=object).reshape(-1))
    if coords.shape != (2,):
        raise InvalidStartError(f"start must be a point (x, y), got {start!r}")
    return float(coords[0]), float(coords[1])


# The largest step limit the core takes (its std::size_t on 64-bit platforms).
_MAX_STEP_LIMIT = 2**63 - 1


def _step_limit(max_steps: Optional[int], algorithm: str) -> Optional[int]:
    if max_steps is None:
        return None
    if algorithm not in ("optimal", "auto"):
        raise InvalidArgumentError(
            f"max_steps limits algorithm 'optimal' (or 'auto') only, not {algorithm!r}")
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)):
        raise InvalidArgumentError(f"max_steps must be an integer, got {max_steps!r}")
    if not 1 <= int(max_steps) <= _MAX_STEP_LIMIT:
        raise InvalidArgumentError(
            f"max_steps must be between 1 and 2**63 - 1, got {int(max_steps)}")
    return int(max_steps)


def solve(
    polygon: PolygonLike,
    *,
    visibility: str = "rect",
    algorithm: str = "auto",
    start: Optional[Sequence[float]] = None,
    orientation: str = "auto",
    max_steps: Optional[int] = None,
) -> Route:
    """A route that covers the polygon under the chosen visibility model.

    The polygon must be x-monotone or a path polygon (the dual graph of its vertical
    decomposition is a path); docs/paper-algorithm.md gives the method for both.

    ``visibility`` is ``"rect"`` (r-visibility) or ``"axis"``; ``algorithm`` is ``"auto"``
    (default: ``"optimal"`` when the polygon is x- or y-monotone in a frame ``orientation``
    allows, else ``"paper"``, so path polygons keep the paper's route; ``Route.algorithm`` says
    which ran, and a step-limit error of ``"optimal"`` is raised, not replaced by the paper's
    route), ``"paper"``, ``"heuristic"`` (the paper's route simplified while an exact coverage
    test allows; best effort, not optimal, at most 2000 vertices: docs/heuristic.md) or
    ``"optimal"`` (fewest bends, then least length, over all routes; proved and implemented so
    far for x- or y-monotone polygons, and NotMonotoneError for others: in O(n) under
    ``visibility="rect"`` without ``start`` or from a ``start`` that
    sees all of P on one side of it (x <= A with y in the leftmost column's interval, or x >= B
    with y in the rightmost column's: docs/optimal.md, Theorem 3), and under ``"axis"`` from a
    ``start`` on the leftmost or the rightmost wall (Theorem 4); under ``"axis"`` without
    ``start`` and from any other ``start`` by exact polynomial programmes (Theorems 7 and 8),
    which stop after 2^25 and 2^22 steps, and under ``"rect"`` from any other ``start`` by an
    exact search over every route (Theorem 9), which stops after 2^22 steps; a programme that
    reaches its limit raises InvalidArgumentError);
    ``max_steps`` (``algorithm="optimal"`` or ``"auto"`` only) replaces the exact programmes'
    step limits (2^25 for Theorem 7, 2^22 for Theorems 8 and 9): a larger one lets them run
    longer on larger polygons (time and memory grow about in proportion), a smaller one stops
    them sooner. The O(n) cases take no steps.
    ``start`` (fixed variant) is a point on the boundary of P where the route must begin.
    ``orientation``: ``"x"`` solves the polygon as given (x-monotone, else a path polygon of its
    vertical decomposition); ``"y"`` with x and y swapped (y-monotone, else a path polygon of its
    horizontal decomposition), the route swapped back; ``"auto"`` (default) every frame that
    applies, keeping the better route (fewer bends, then shorter; x on a tie).
    ``Route.orientation`` says which frame won.
    Raises InvalidPolygonError / NotPathPolygonError (naming the defect and the vertex index),
    InvalidStartError, or InvalidArgumentError.
    """
    _check_option("visibility", visibility, VISIBILITY_MODELS)
    _check_option("algorithm", algorithm, ALGORITHMS)
    _check_option("orientation", orientation, ORIENTATIONS)
    step_limit = _step_limit(max_steps, algorithm)
    vertices = as_vertex_array(polygon)
    points, bends, length, frame, used = _core.solve(
        vertices, visibility, algorithm, _start_tuple(start), orientation, step_limit
    )
    points.setflags(write=False)
    return Route(points, int(bends), float(length), visibility, used, frame)
