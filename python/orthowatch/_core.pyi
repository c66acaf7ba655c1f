"""Type stubs for the compiled module orthowatch._core."""

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

version: str

Holes = Sequence[npt.NDArray[np.float64]]

def solve(
    vertices: npt.NDArray[np.float64],
    visibility: str,
    algorithm: str,
    start: Optional[Tuple[float, float]] = None,
    orientation: str = "auto",
    max_steps: Optional[int] = None,
    holes: Holes = ...,
    time_limit: Optional[float] = None,
) -> Tuple[npt.NDArray[np.float64], int, float, str, str, float, str, bool]: ...
def solve_with_clearance(
    vertices: npt.NDArray[np.float64],
    holes: Holes,
    clearance: float,
    report_unseen: bool,
    visibility: str,
    algorithm: str,
    start: Optional[Tuple[float, float]] = None,
    orientation: str = "auto",
    max_steps: Optional[int] = None,
    time_limit: Optional[float] = None,
) -> Tuple[
    npt.NDArray[np.float64], int, float, str, str, float, str,
    List[npt.NDArray[np.float64]], int, int, npt.NDArray[np.float64],
]: ...
def eroded(
    vertices: npt.NDArray[np.float64], holes: Holes, clearance: float
) -> List[List[npt.NDArray[np.float64]]]: ...
def bends_lower_bound(
    vertices: npt.NDArray[np.float64],
    start: Optional[Tuple[float, float]] = None,
    holes: Holes = ...,
) -> int: ...
def covers(
    vertices: npt.NDArray[np.float64],
    route: npt.NDArray[np.float64],
    visibility: str,
    holes: Holes = ...,
) -> bool: ...
def validate(vertices: npt.NDArray[np.float64], x_monotone: bool, holes: Holes = ...) -> None: ...
def vertical_decomposition(
    vertices: npt.NDArray[np.float64],
    holes: Holes = ...,
) -> Tuple[
    npt.NDArray[np.float64],
    List[List[int]],
    Optional[List[int]],
    Optional[Tuple[str, Optional[int]]],
]: ...
def solver_table() -> List[Dict[str, Any]]: ...

# A free piece of an occupancy grid: outer ring, holes, its cells, the cells each hole encloses.
GridPiece = Tuple[npt.NDArray[np.float64], List[npt.NDArray[np.float64]], int, List[int]]

def occupancy_grid_pieces(
    mask: npt.NDArray[np.uint8],
    resolution: float,
    origin_x: float,
    origin_y: float,
    start: Optional[Tuple[float, float]] = None,
) -> Tuple[Optional[GridPiece], npt.NDArray[np.uint64], int]: ...
