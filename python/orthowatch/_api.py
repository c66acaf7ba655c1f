"""The Python face of orthowatch: plain functions, numpy in and out."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._errors import InvalidArgumentError, InvalidPolygonError, InvalidStartError

VISIBILITY_MODELS = ("rect", "axis")
ALGORITHMS = ("paper",)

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
    algorithm: str

    @property
    def __geo_interface__(self) -> dict:
        coords = [tuple(map(float, p)) for p in self.points]
        if len(coords) == 1:
            return {"type": "Point", "coordinates": coords[0]}
        return {"type": "LineString", "coordinates": coords}

    def __repr__(self) -> str:
        return (
            f"Route(bends={self.bends}, length={self.length!r}, points={len(self.points)}, "
            f"visibility={self.visibility!r}, algorithm={self.algorithm!r})"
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
        if not rings:
            raise InvalidArgumentError("GeoJSON Polygon has no coordinates")
        if len(rings) > 1:
            raise InvalidPolygonError(
                f"polygon has {len(rings) - 1} hole(s); orthowatch needs a simple polygon"
            )
        return rings[0]
    raise InvalidArgumentError(
        f"expected a GeoJSON Polygon or Feature, or a mapping with 'vertices'; got type {kind!r}"
    )


def _exact_float64(arr: np.ndarray) -> np.ndarray:
    """Converts coordinates to float64, refusing any value the conversion would change."""
    if arr.dtype.kind == "f":
        return arr.astype(np.float64, copy=False)
    if arr.dtype.kind in "iu":
        if arr.size and int(np.abs(arr).max()) > _EXACT_INT_LIMIT:
            raise InvalidArgumentError(
                "an integer coordinate exceeds 2**53 and is not exactly representable as a double"
            )
        return arr.astype(np.float64)
    if arr.dtype.kind == "O":
        out = np.empty(arr.shape, dtype=np.float64)
        flat_in, flat_out = arr.reshape(-1), out.reshape(-1)
        for i, value in enumerate(flat_in):
            try:
                as_float = float(value)
            except (TypeError, ValueError):
                raise InvalidArgumentError(f"coordinate {value!r} is not a number") from None
            if as_float == as_float and as_float != value:  # NaN is left to the core to name
                raise InvalidArgumentError(
                    f"coordinate {value!r} is not exactly representable as a double"
                )
            flat_out[i] = as_float
        return out
    raise InvalidArgumentError(f"coordinates must be numbers, got dtype {arr.dtype}")


def as_vertex_array(polygon: PolygonLike) -> np.ndarray:
    """The polygon's vertices as a C-contiguous (n, 2) float64 array.

    Accepts an (n, 2) array-like, a shapely Polygon, any object with ``__geo_interface__``, or a
    GeoJSON-like mapping (Polygon, Feature, or ``{"vertices": ...}``). A C-contiguous float64
    array is returned as is, without a copy.
    """
    if hasattr(polygon, "__geo_interface__") and not isinstance(polygon, np.ndarray):
        polygon = polygon.__geo_interface__
    if isinstance(polygon, Mapping):
        polygon = _ring_from_mapping(polygon)
    try:
        arr = np.asarray(polygon)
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


def solve(
    polygon: PolygonLike,
    *,
    visibility: str = "rect",
    algorithm: str = "paper",
    start: Optional[Sequence[float]] = None,
) -> Route:
    """A route that covers the x-monotone orthogonal polygon under the chosen visibility model.

    ``visibility`` is ``"rect"`` (r-visibility) or ``"axis"``; ``algorithm`` is ``"paper"``;
    ``start`` (fixed variant) is a point on the boundary of P where the route must begin.
    Raises InvalidPolygonError / NotMonotoneError (naming the defect and the vertex index),
    InvalidStartError, or InvalidArgumentError.
    """
    _check_option("visibility", visibility, VISIBILITY_MODELS)
    _check_option("algorithm", algorithm, ALGORITHMS)
    vertices = as_vertex_array(polygon)
    points, bends, length = _core.solve(vertices, visibility, algorithm, _start_tuple(start))
    points.setflags(write=False)
    return Route(points, int(bends), float(length), visibility, algorithm)
