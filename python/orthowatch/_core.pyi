"""Type stubs for the compiled module orthowatch._core."""

from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

version: str

def solve(
    vertices: npt.NDArray[np.float64],
    visibility: str,
    algorithm: str,
    start: Optional[Tuple[float, float]] = None,
    orientation: str = "auto",
    max_steps: Optional[int] = None,
) -> Tuple[npt.NDArray[np.float64], int, float, str, str, float, str, bool]: ...
def bends_lower_bound(
    vertices: npt.NDArray[np.float64], start: Optional[Tuple[float, float]] = None
) -> int: ...
def covers(
    vertices: npt.NDArray[np.float64], route: npt.NDArray[np.float64], visibility: str
) -> bool: ...
def validate(vertices: npt.NDArray[np.float64], x_monotone: bool) -> None: ...
def vertical_decomposition(
    vertices: npt.NDArray[np.float64],
) -> Tuple[
    npt.NDArray[np.float64], List[List[int]], Optional[List[int]], Optional[Tuple[str, int]]
]: ...
def solver_table() -> List[Dict[str, Any]]: ...
