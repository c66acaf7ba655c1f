"""The shipped type stub of the compiled module names exactly what the module defines, and the
package ships its py.typed marker."""

from __future__ import annotations

import ast
from pathlib import Path

import orthowatch
from orthowatch import _core

PACKAGE = Path(orthowatch.__file__).parent


def test_core_stub_matches_module():
    tree = ast.parse((PACKAGE / "_core.pyi").read_text())
    stubbed = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    stubbed |= {t.target.id for t in tree.body if isinstance(t, ast.AnnAssign)}
    public = {name for name in dir(_core) if not name.startswith("_")}
    assert stubbed == public


def test_py_typed_is_shipped():
    assert (PACKAGE / "py.typed").is_file()


def test_package_type_checks_with_its_stubs(tmp_path):
    import subprocess
    import sys

    result = subprocess.run(  # the installed package, by name, with its .pyi stubs
        [sys.executable, "-m", "mypy", "--strict", "--ignore-missing-imports",
         "--cache-dir", str(tmp_path), "-p", "orthowatch"],
        capture_output=True, text=True, cwd=tmp_path,
    )
    assert result.returncode == 0, result.stdout + result.stderr
