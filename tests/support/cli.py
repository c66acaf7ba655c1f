"""Running the ``orthowatch`` command line in a subprocess, and checking what it prints: shared
by the CLI tests of tests/api/."""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path


def run(*args, stdin: str | None = None, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "orthowatch", *map(str, args)],
        input=stdin,
        capture_output=True,
        text=True,
        cwd=cwd or tempfile.gettempdir(),  # never the repo root
        timeout=120,
    )


def write(tmp_path: Path, name: str, data) -> Path:
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else json.dumps(data), encoding="utf-8")
    return path


def closed(verts):
    return [list(p) for p in verts] + [list(verts[0])]


def parse_json_output(proc: subprocess.CompletedProcess) -> dict:
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""
    lines = proc.stdout.splitlines()
    assert len(lines) == 1, proc.stdout  # one JSON object, one line
    obj = json.loads(lines[0])
    assert isinstance(obj, dict)
    assert set(obj) == {"route", "bends", "length", "visibility", "algorithm", "orientation",
                        "solver", "proven_optimal", "bends_lower_bound"}
    assert 0 <= obj["bends_lower_bound"] <= obj["bends"]
    return obj


def assert_bad_input(proc: subprocess.CompletedProcess, *words: str) -> str:
    assert "Traceback" not in proc.stdout + proc.stderr, proc.stderr
    assert proc.returncode == 2, (proc.returncode, proc.stderr)
    assert proc.stdout == ""
    lines = proc.stderr.splitlines()
    assert len(lines) == 1, proc.stderr
    assert proc.stderr.endswith("\n")
    line = lines[0]
    assert line.startswith("orthowatch: ")
    for w in words:
        assert w in line, line
    return line
