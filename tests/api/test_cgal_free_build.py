"""The CGAL-free build of the Python package (docs/reference/install.md), and the wheel's
metadata and licence texts.

The wheel is built once, as the documented `pip install . -Ccmake.define.ORTHOWATCH_WITH_CGAL=OFF`
builds it, with CGAL made unfindable too (CMAKE_DISABLE_FIND_PACKAGE_CGAL), into a temporary
folder (wheel, build folder and all: nothing is written into the repository or the venv). Without
build isolation when scikit-build-core is installed (the test extra has it), so without the
network; with it otherwise (pip then fetches the build requirements). The wheel is unpacked and
imported in a subprocess with PYTHONPATH at it. The build's time is logged
(`-o log_cli=true` shows it).
"""

from __future__ import annotations

import email
import importlib.util
import json
import logging
import os
import re
import resource
import shutil
import struct
import subprocess
import sys
import textwrap
import time
import zipfile
from pathlib import Path
from types import SimpleNamespace

import pytest

from tests.support.version import PROJECT_VERSION

REPO = Path(__file__).resolve().parents[2]
DIST_INFO = f"orthowatch-{PROJECT_VERSION}.dist-info"
LICENCE_TEXTS = ["LICENSE", "LICENSES/GPL-3.0-or-later.txt", "LICENSES/MIT.txt"]
URL = "https://github.com/orthowatch/orthowatch"  # the placeholder base of project.urls
NO_CGAL = "orthowatch was built without CGAL (ORTHOWATCH_WITH_CGAL=OFF)"

log = logging.getLogger(__name__)


def _env(**extra: str) -> dict:
    env = dict(os.environ)
    # cmake and ninja of the venv (scripts/setup.sh installs them there).
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    env.update(extra)
    return env


@pytest.fixture(scope="module")
def cgal_free(tmp_path_factory) -> SimpleNamespace:
    tmp = tmp_path_factory.mktemp("cgal_free")
    wheels, build, site = tmp / "wheels", tmp / "build", tmp / "site"
    isolated = importlib.util.find_spec("scikit_build_core") is None
    command = [
        sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "--wheel-dir", str(wheels),
        *([] if isolated else ["--no-build-isolation"]),
        f"-Cbuild-dir={build}",
        # Debug (-O0) compiles in about half the time of the default Release; nothing checked
        # here (links, sources read, licences, the typed error) depends on the build type.
        "-Ccmake.build-type=Debug",
        "-Ccmake.define.ORTHOWATCH_WITH_CGAL=OFF",
        "-Ccmake.define.CMAKE_DISABLE_FIND_PACKAGE_CGAL=ON",
        str(REPO),
    ]
    start, children = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.run(command, capture_output=True, text=True, cwd=tmp, timeout=1800,
                          env=_env(CMAKE_GENERATOR="Ninja", PIP_DISABLE_PIP_VERSION_CHECK="1"))
    seconds = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime + after.ru_stime - children.ru_utime - children.ru_stime
    assert proc.returncode == 0, f"{' '.join(command)}\n{proc.stdout}\n{proc.stderr}"
    log.info("CGAL-free wheel built in %.1f s (%.1f s of CPU), %s build isolation", seconds, cpu,
             "with" if isolated else "without")
    [wheel] = wheels.glob("orthowatch-*.whl")
    with zipfile.ZipFile(wheel) as archive:
        names = archive.namelist()
        archive.extractall(site)
    return SimpleNamespace(wheel=wheel, names=names, build=build, site=site, tmp=tmp)


def _metadata(cgal_free) -> email.message.Message:
    return email.message_from_string((cgal_free.site / DIST_INFO / "METADATA").read_text())


def test_the_wheel_has_the_project_version(cgal_free):
    assert cgal_free.wheel.name.startswith(f"orthowatch-{PROJECT_VERSION}-")
    assert _metadata(cgal_free)["Version"] == PROJECT_VERSION


def test_the_wheel_carries_the_licence_texts(cgal_free):
    """LICENSE and LICENSES/* in .dist-info/licenses/ (PEP 639), byte for byte, and named in
    METADATA; LICENSE says that this build is MIT."""
    for name in LICENCE_TEXTS:
        assert f"{DIST_INFO}/licenses/{name}" in cgal_free.names, name
        shipped = cgal_free.site / DIST_INFO / "licenses" / name
        assert shipped.read_bytes() == (REPO / name).read_bytes(), name
    metadata = _metadata(cgal_free)
    assert sorted(metadata.get_all("License-File")) == LICENCE_TEXTS
    # The field is static (pyproject.toml): the default build's licence, in both builds.
    assert metadata["License-Expression"] == "GPL-3.0-or-later AND MIT"
    assert not [c for c in metadata.get_all("Classifier") if c.startswith("License ::")]
    licence = " ".join((cgal_free.site / DIST_INFO / "licenses" / "LICENSE").read_text().split())
    assert "-Ccmake.define.ORTHOWATCH_WITH_CGAL=OFF" in licence
    assert "The package it installs is under the MIT licence as a whole" in licence
    assert "for that build this file is what applies" in licence


def test_the_metadata_has_the_urls_and_the_extras(cgal_free):
    metadata = _metadata(cgal_free)
    urls = dict(u.split(", ", 1) for u in metadata.get_all("Project-URL"))
    assert urls == {"Homepage": URL, "Documentation": f"{URL}/tree/main/docs", "Source": URL,
                    "Issues": f"{URL}/issues"}
    assert {"plot", "maps", "test"} <= set(metadata.get_all("Provides-Extra"))
    requires = set(metadata.get_all("Requires-Dist"))
    for requirement in ['matplotlib>=3.5; extra == "plot"', 'pillow>=9; extra == "maps"',
                        'matplotlib>=3.5; extra == "test"', 'pillow>=9; extra == "test"']:
        assert requirement in {r.replace("Pillow", "pillow") for r in requires}, requirement


def _needed(library: Path) -> list:
    """The DT_NEEDED entries of a 64-bit little-endian ELF shared object."""
    data = library.read_bytes()
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, library
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", data, 0x3A)
    sections = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize)
                for i in range(shnum)]
    needed = []
    for _, kind, _, _, offset, size, link, _, _, _ in sections:
        if kind != 6:  # SHT_DYNAMIC
            continue
        strings = sections[link][4]
        for at in range(offset, offset + size, 16):
            tag, value = struct.unpack_from("<qQ", data, at)
            if tag == 1:  # DT_NEEDED
                end = data.index(b"\0", strings + value)
                needed.append(data[strings + value:end].decode())
    return needed


CGAL_LIBRARIES = re.compile(r"gmp|mpfr|cgal|boost", re.I)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads ELF")
def test_the_extensions_link_no_cgal_gmp_or_mpfr(cgal_free):
    extensions = sorted((cgal_free.site / "orthowatch").glob("_*.so"))
    assert {"_core", "_verify"} <= {e.name.split(".")[0] for e in extensions}, extensions
    for extension in extensions:
        needed = _needed(extension)
        assert any(n.startswith("libc.so") for n in needed), needed  # the parser works
        assert [n for n in needed if CGAL_LIBRARIES.search(n)] == [], (extension.name, needed)
        # No CGAL code compiled in either: no symbol in namespace CGAL (mangled "4CGAL").
        assert b"4CGAL" not in extension.read_bytes(), extension.name
    # The control: the default build's verifier, in the venv, does link GMP and MPFR.
    import orthowatch._verify

    default_needed = _needed(Path(orthowatch._verify.__file__))
    assert [n for n in default_needed if CGAL_LIBRARIES.search(n)], default_needed


CHECKS = textwrap.dedent("""
    import json, sys
    import orthowatch
    from orthowatch import _verify

    floor = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    route = orthowatch.solve(floor)
    plan = orthowatch.generate(40, seed=1)
    try:
        orthowatch.verify(floor, route.points)
        error = None
    except orthowatch.OrthowatchError as e:
        error = [type(e).__name__, str(e)]
    print(json.dumps({"file": orthowatch.__file__, "points": route.points.tolist(),
                      "bends": route.bends, "proven": route.proven_optimal,
                      "generated": len(orthowatch.solve(plan).points) > 0,
                      "available": _verify.available, "error": error}))
""")


def test_everything_but_the_verifier_works(cgal_free):
    proc = subprocess.run([sys.executable, "-c", CHECKS], capture_output=True, text=True,
                          cwd=cgal_free.tmp, env=_env(PYTHONPATH=str(cgal_free.site)),
                          timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    result = json.loads(proc.stdout)
    assert Path(result["file"]).is_relative_to(cgal_free.site)  # this build, not the venv's
    assert result["points"] == [[1.0, 0.0], [2.0, 0.0]] and result["bends"] == 0
    assert result["proven"] is True and result["generated"] is True
    assert result["available"] is False
    name, message = result["error"]
    assert name == "OrthowatchError" and message.startswith(NO_CGAL), result["error"]


def test_the_command_line_says_so_in_one_line(cgal_free):
    floor = cgal_free.tmp / "floor.json"
    floor.write_text(json.dumps({"vertices": [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1],
                                              [1, 3], [0, 3]]}))
    route = cgal_free.tmp / "route.json"
    route.write_text(json.dumps({"route": [[1, 0], [2, 0]]}))

    def cli(*args):
        return subprocess.run([sys.executable, "-m", "orthowatch", *map(str, args)],
                              capture_output=True, text=True, cwd=cgal_free.tmp,
                              env=_env(PYTHONPATH=str(cgal_free.site)), timeout=300)

    solved = cli("solve", floor)
    assert solved.returncode == 0, solved.stdout + solved.stderr
    checked = cli("verify", floor, route)
    assert checked.returncode == 2, checked.stdout + checked.stderr
    assert checked.stderr.count("\n") == 1 and NO_CGAL in checked.stderr, checked.stderr


def _compiled_sources(build: Path) -> list:
    """Every file the compiler read for the extensions (Ninja's dependency log)."""
    ninja = shutil.which("ninja", path=_env()["PATH"])
    assert ninja, "ninja not found"
    proc = subprocess.run([ninja, "-C", str(build), "-t", "deps"], capture_output=True,
                          text=True, check=True)
    return sorted({Path(build, line.strip()).resolve() for line in proc.stdout.splitlines()
                   if line.startswith(" ") and line.strip()})


def _repository_sources(cgal_free) -> list:
    """The compiled files that are orthowatch's own: the repository's (not a virtual
    environment's or a build folder's inside it) and the generated ones of the build."""
    foreign = [REPO / ".venv", REPO / "build"]
    return [s for s in _compiled_sources(cgal_free.build)
            if (s.is_relative_to(REPO) and not any(s.is_relative_to(f) for f in foreign))
            or s.is_relative_to(cgal_free.build.resolve())]


def test_the_cgal_free_build_reads_no_cgal_header(cgal_free):
    sources = _compiled_sources(cgal_free.build)
    names = {s.name for s in _repository_sources(cgal_free)}
    assert {"module.cpp", "verify_module.cpp", "version.hpp", "orthowatch.hpp"} <= names, names
    assert [s for s in sources if "CGAL" in s.parts or s.name in ("gmp.h", "mpfr.h")] == []
    assert not [s for s in sources if s.is_relative_to(REPO / "cpp" / "verify")]


# LICENSE puts bindings/ under MIT (the decision: the CGAL-free package is MIT).
def test_the_cgal_free_build_is_compiled_from_mit_files_only(cgal_free):
    """LICENSE's claim that this build is MIT: every file of the repository (and the generated
    version.hpp) that the compiler read for its extensions says MIT in its SPDX line."""
    not_mit = [str(s.relative_to(REPO)) if s.is_relative_to(REPO) else str(s)
               for s in _repository_sources(cgal_free)
               if not s.read_text().startswith("// SPDX-License-Identifier: MIT")]
    assert not_mit == []
