"""Reading a polygon, holes included, from every form orthowatch takes, exactly.

A polygon is its rings: ring 0 the outer ring, ring k the k-th hole, as in a GeoJSON Polygon.
Each ring becomes a C-contiguous (n, 2) float64 array; one that already is one is used as it is
(no copy). Values a double cannot hold exactly are refused, never rounded. Keys that orthowatch
would not read are an error, never ignored.
"""

from __future__ import annotations

from typing import Any, List, Mapping, Sequence, Set

import numpy as np

from ._errors import InvalidArgumentError, InvalidPolygonError

# Largest magnitude below which every integer is a double; beyond it a coordinate would change.
_EXACT_INT_LIMIT = 2**53

# The members each mapping may have. GeoJSON's own optional members are read and ignored (they
# describe, they do not shape); anything else is refused.
_OWN_KEYS = {"vertices", "holes"}
_POLYGON_KEYS = {"type", "coordinates", "bbox", "crs"}
_FEATURE_KEYS = {"type", "geometry", "properties", "id", "bbox", "crs"}
_COLLECTION_KEYS = {"type", "features", "bbox", "crs"}
_MULTI_KEYS = {"type", "coordinates", "bbox", "crs"}


def _not_representable(value: Any) -> InvalidArgumentError:
    return InvalidArgumentError(f"coordinate {value!r} is not exactly representable as a double")


def _exact_from_objects(arr: np.ndarray) -> np.ndarray:
    """Python numbers (ints of any size, floats, Fractions, Decimals...) to float64, exactly."""
    out = np.empty(arr.shape, dtype=np.float64)
    flat_out = out.reshape(-1)
    for i, value in enumerate(arr.reshape(-1)):
        if isinstance(value, (bool, np.bool_)):
            raise InvalidArgumentError(f"coordinate {value!r} is a boolean, not a number")
        if isinstance(value, np.integer):  # numpy would compare it with the float in float64
            value = int(value)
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


def exact_float64(arr: np.ndarray) -> np.ndarray:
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


def _ring_name(k: int) -> str:
    return "vertices" if k == 0 else f"hole {k} (ring {k})"


def ring_array(ring: Any, k: int = 0) -> np.ndarray:
    """Ring k as a C-contiguous (n, 2) float64 array (the same array when it already is one)."""
    try:
        # Sequences go through Python objects so that numpy cannot round a big int mixed
        # with floats before we look at it.
        arr = ring if isinstance(ring, np.ndarray) else np.asarray(ring, dtype=object)
    except (TypeError, ValueError) as exc:
        raise InvalidArgumentError(f"cannot read {_ring_name(k)}: {exc}") from None
    if arr.ndim != 2 or arr.shape[1] != 2:
        what = "vertices" if k == 0 else f"the vertices of {_ring_name(k)}"
        raise InvalidArgumentError(f"{what} must have shape (n, 2), got {arr.shape}")
    return np.ascontiguousarray(exact_float64(arr))


def _check_keys(obj: Mapping[str, Any], allowed: Set[str], what: str) -> None:
    unknown = sorted(str(key) for key in obj if key not in allowed)
    if unknown:
        raise InvalidArgumentError(
            f"{what} has unknown key(s) {', '.join(map(repr, unknown))} (it takes "
            f"{', '.join(map(repr, sorted(allowed)))}); nothing is ignored")


def _ring_list(value: Any, what: str) -> List[Any]:
    if not isinstance(value, (list, tuple)) or (
            value and not all(isinstance(r, (list, tuple, np.ndarray)) for r in value)):
        raise InvalidArgumentError(f"{what} must be a list of rings")
    return list(value)


def _pieces_error(count: int, kind: str, names: Sequence[str]) -> InvalidPolygonError:
    return InvalidPolygonError(
        f"{kind} has {count} pieces ({', '.join(names)}); one route cannot drive between "
        "separate pieces: solve each piece on its own", defect="multiple_pieces")


def _feature_name(feature: Any, i: int) -> str:
    if isinstance(feature, Mapping):
        if feature.get("id") is not None:
            return f"feature {i} (id {feature['id']!r})"
        props = feature.get("properties")
        if isinstance(props, Mapping) and props.get("name") is not None:
            return f"feature {i} ({props['name']!r})"
    return f"feature {i}"


def _rings_from_mapping(obj: Mapping[str, Any], depth: int = 0) -> List[Any]:
    """The rings of a GeoJSON-like Polygon, Feature, one-piece MultiPolygon or FeatureCollection,
    or of our own ``{"vertices": ..., "holes": [...]}``."""
    if depth > 8:
        raise InvalidArgumentError("GeoJSON is nested too deeply (more than 8 levels)")
    if "vertices" in obj or "holes" in obj:
        _check_keys(obj, _OWN_KEYS, "polygon mapping")
        if "vertices" not in obj:
            raise InvalidArgumentError("polygon mapping has 'holes' but no 'vertices'")
        return [obj["vertices"], *_ring_list(obj.get("holes", []), "'holes'")]
    kind = obj.get("type")
    if kind == "Feature":
        _check_keys(obj, _FEATURE_KEYS, "GeoJSON Feature")
        geometry = obj.get("geometry")
        if not isinstance(geometry, Mapping):
            raise InvalidArgumentError("GeoJSON Feature has no geometry")
        return _rings_from_mapping(geometry, depth + 1)
    if kind == "Polygon":
        _check_keys(obj, _POLYGON_KEYS, "GeoJSON Polygon")
        rings = _ring_list(obj.get("coordinates"), "GeoJSON Polygon 'coordinates'")
        if not rings:
            raise InvalidArgumentError(
                "GeoJSON Polygon 'coordinates' must be a non-empty list of rings")
        return rings
    if kind == "MultiPolygon":
        _check_keys(obj, _MULTI_KEYS, "GeoJSON MultiPolygon")
        polygons = obj.get("coordinates")
        if not isinstance(polygons, (list, tuple)) or not polygons:
            raise InvalidArgumentError("GeoJSON MultiPolygon 'coordinates' must be a non-empty "
                                       "list of polygons")
        if len(polygons) > 1:
            raise _pieces_error(len(polygons), "MultiPolygon",
                                [f"polygon {i}" for i in range(len(polygons))])
        return _rings_from_mapping({"type": "Polygon", "coordinates": polygons[0]}, depth + 1)
    if kind == "FeatureCollection":
        _check_keys(obj, _COLLECTION_KEYS, "GeoJSON FeatureCollection")
        features = obj.get("features")
        if not isinstance(features, (list, tuple)) or not features:
            raise InvalidArgumentError("GeoJSON FeatureCollection has no features")
        if len(features) > 1:
            raise _pieces_error(len(features), "FeatureCollection",
                                [_feature_name(f, i) for i, f in enumerate(features)])
        if not isinstance(features[0], Mapping):
            raise InvalidArgumentError("GeoJSON FeatureCollection's feature is not an object")
        return _rings_from_mapping(features[0], depth + 1)
    raise InvalidArgumentError(
        "expected a GeoJSON Polygon, MultiPolygon, Feature or FeatureCollection, or a mapping "
        f"with 'vertices' (and 'holes'); got type {kind!r}")


def as_rings(polygon: Any) -> List[np.ndarray]:
    """The polygon's rings as C-contiguous (n, 2) float64 arrays: the outer ring, then the holes.

    Accepts an (n, 2) array-like (no holes), a shapely Polygon (its interiors are the holes),
    anything with ``__geo_interface__``, a GeoJSON-like mapping (Polygon with interior rings,
    a MultiPolygon or FeatureCollection of one piece, a Feature), or ``{"vertices": outer,
    "holes": [ring, ...]}``. A ring that is a C-contiguous float64 array is returned as is,
    without a copy. Values that a double cannot hold exactly are refused
    (InvalidArgumentError), never rounded; so are keys that would be ignored.

    Raises
    ------
    InvalidPolygonError
        A MultiPolygon or FeatureCollection of several pieces (``defect="multiple_pieces"``).
    InvalidArgumentError
        A form or a value orthowatch cannot read.

    Examples
    --------
    >>> import orthowatch
    >>> square = [[0, 0], [3, 0], [3, 3], [0, 3]]
    >>> rings = orthowatch.as_rings({"vertices": square, "holes": [[[1, 1], [2, 1], [2, 2], [1, 2]]]})
    >>> len(rings), rings[1].tolist()
    (2, [[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]])
    >>> orthowatch.as_rings({"vertices": square, "pillars": []})
    Traceback (most recent call last):
    ...
    orthowatch._errors.InvalidArgumentError: polygon mapping has unknown key(s) 'pillars' (it takes 'holes', 'vertices'); nothing is ignored
    """
    if hasattr(polygon, "__geo_interface__") and not isinstance(polygon, np.ndarray):
        polygon = polygon.__geo_interface__
    rings = _rings_from_mapping(polygon) if isinstance(polygon, Mapping) else [polygon]
    return [ring_array(ring, k) for k, ring in enumerate(rings)]
