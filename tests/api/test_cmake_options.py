"""The CGAL build switch: by default a missing CGAL is a configure error, and the installed
package has the verifier. With ORTHOWATCH_WITH_CGAL=OFF everything else builds and the verifier
raises a clear error: tests/api/test_cgal_free_build.py builds and checks that package."""

from __future__ import annotations

import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def _configure(build: Path, *options: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        ["cmake", "-S", str(REPO), "-B", str(build), "-DORTHOWATCH_BUILD_TESTS=OFF", *options],
        capture_output=True, text=True,
    )


def test_missing_cgal_is_a_configure_error_by_default(tmp_path):
    result = _configure(tmp_path / "b", "-DCMAKE_DISABLE_FIND_PACKAGE_CGAL=TRUE")
    assert result.returncode != 0
    assert "CGAL" in result.stdout + result.stderr


def test_the_installed_package_has_the_verifier():
    from orthowatch import _verify

    assert _verify.available is True
