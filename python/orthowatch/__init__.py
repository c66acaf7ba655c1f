"""orthowatch: watchman routes with few bends in orthogonal polygons.

>>> import orthowatch
>>> r = orthowatch.solve([(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)])
>>> r.points.tolist(), r.bends, r.algorithm
([[1.0, 0.0], [2.0, 0.0]], 0, 'optimal')

Terms (polygon, visibility models "rect" and "axis", route, bends, covers) are defined in
docs/definitions.md.
"""

from __future__ import annotations

from . import reference
from ._api import (
    ALGORITHMS,
    ORIENTATIONS,
    VISIBILITY_MODELS,
    Route,
    as_vertex_array,
    bends_lower_bound,
    eroded,
    solve,
    solver_table,
)
from ._core import version as _core_version
from ._errors import (
    ClearanceError,
    InvalidArgumentError,
    InvalidPolygonError,
    InvalidRouteError,
    InvalidStartError,
    MissingDependencyError,
    NotMonotoneError,
    NotPathPolygonError,
    OrthowatchError,
    StepLimitError,
)
from ._decompose import Decomposition, decompose
from ._generate import generate
from ._grid import GridPolygon, from_occupancy_grid
from ._map_files import read_map
from ._rings import as_rings
from ._verify_api import Coverage, as_route_array, verify
from ._covers import covers
from ._formats import (
    polygon_from_wkt,
    polygon_to_wkt,
    route_from_wkt,
    route_to_wkt,
    to_csv,
    to_geojson,
    to_pose_list,
    to_ros_path,
)
from ._plot import plot
from ._svg import to_svg

# The version's one source is project(orthowatch VERSION ...) in CMakeLists.txt: the compiled
# core carries it (orthowatch/version.hpp), and the wheel's metadata reads the same line.
__version__: str = _core_version

__all__ = [
    "ALGORITHMS",
    "ORIENTATIONS",
    "VISIBILITY_MODELS",
    "ClearanceError",
    "Coverage",
    "Decomposition",
    "GridPolygon",
    "InvalidArgumentError",
    "InvalidPolygonError",
    "InvalidRouteError",
    "InvalidStartError",
    "MissingDependencyError",
    "NotMonotoneError",
    "NotPathPolygonError",
    "OrthowatchError",
    "Route",
    "StepLimitError",
    "as_rings",
    "as_route_array",
    "as_vertex_array",
    "bends_lower_bound",
    "covers",
    "decompose",
    "eroded",
    "from_occupancy_grid",
    "generate",
    "plot",
    "polygon_from_wkt",
    "polygon_to_wkt",
    "read_map",
    "reference",
    "route_from_wkt",
    "route_to_wkt",
    "solve",
    "solver_table",
    "to_csv",
    "to_geojson",
    "to_pose_list",
    "to_ros_path",
    "to_svg",
    "verify",
]
