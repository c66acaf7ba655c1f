"""The project version as its one source states it: project(orthowatch VERSION ...) in
CMakeLists.txt. Tests compare every other place the version reaches with this."""

from __future__ import annotations

import re
from pathlib import Path

CMAKELISTS = Path(__file__).resolve().parents[2] / "CMakeLists.txt"
PROJECT_VERSION = re.search(r"project\(orthowatch VERSION ([0-9]+\.[0-9]+\.[0-9]+)",
                            CMAKELISTS.read_text()).group(1)
MAJOR_MINOR = ".".join(PROJECT_VERSION.split(".")[:2])
