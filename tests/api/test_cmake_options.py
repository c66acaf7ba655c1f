"""The CGAL build switch: by default a missing CGAL is a configure error; with
ORTHOWATCH_WITH_CGAL=OFF everything else builds and the verifier module raises a clear error."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import numpy as np
import pybind11
import pytest

import orthowatch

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


def test_without_cgal_the_verifier_raises_a_clear_error(tmp_path):
    build = tmp_path / "b"
    result = _configure(
        build, "-DCMAKE_DISABLE_FIND_PACKAGE_CGAL=TRUE", "-DORTHOWATCH_WITH_CGAL=OFF",
        "-DSKBUILD=ON", f"-Dpybind11_DIR={pybind11.get_cmake_dir()}",
        f"-DPython_EXECUTABLE={sys.executable}", "-DCMAKE_BUILD_TYPE=Release",
    )
    assert result.returncode == 0, result.stdout + result.stderr
    subprocess.run(["cmake", "--build", str(build), "--target", "_verify"], check=True,
                   capture_output=True)
    [library] = build.glob("_verify*.so")
    spec = importlib.util.spec_from_file_location("_verify", library)
    stub = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(stub)
    assert stub.available is False
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64)
    with pytest.raises(orthowatch.OrthowatchError, match="without CGAL"):
        stub.verify(square, square[:1], "rect")


def test_the_installed_package_has_the_verifier():
    from orthowatch import _verify

    assert _verify.available is True
