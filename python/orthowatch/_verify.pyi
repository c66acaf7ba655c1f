"""Type stubs for the compiled module orthowatch._verify (CGAL; GPL-3.0-or-later)."""

from typing import List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

available: bool

def verify(
    polygon: npt.NDArray[np.float64],
    route: npt.NDArray[np.float64],
    visibility: str,
    cells_per_strip: int = 64,
    holes: Sequence[npt.NDArray[np.float64]] = ...,
) -> Tuple[bool, List[List[npt.NDArray[np.float64]]], str, Optional[Tuple[str, str]]]: ...
def clearance_violation(
    polygon: npt.NDArray[np.float64],
    route: npt.NDArray[np.float64],
    clearance: float,
    holes: Sequence[npt.NDArray[np.float64]] = ...,
) -> Optional[int]: ...
def cgal_is_simple(vertices: npt.NDArray[np.float64]) -> bool: ...
def cgal_orientation(vertices: npt.NDArray[np.float64]) -> int: ...
