"""The installed CMake package: find_package(orthowatch 0.1) works from a fresh prefix, the
exported target orthowatch::orthowatch carries the headers, the version file rejects
incompatible requests, CGAL is looked up only for the verify component, and the licence texts
are installed (share/doc/orthowatch, CMAKE_INSTALL_DOCDIR).

The top-level project is configured and installed into a temporary prefix (with the C++ unit
tests off), once with CGAL and once without (ORTHOWATCH_WITH_CGAL=OFF), then
tests/api/cmake_consumer and cmake_consumer_verify are configured against a prefix only, built,
and run; small projects probe find_package's components.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from tests.support.version import MAJOR_MINOR, PROJECT_VERSION

REPO = Path(__file__).resolve().parents[2]
CONSUMER = Path(__file__).resolve().parent / "cmake_consumer"
FIND_LINE = "find_package(orthowatch 0.1 REQUIRED)"


def _env():
    env = dict(os.environ)
    # Only the temporary prefix may satisfy find_package: no user package registry, no
    # inherited prefix paths.
    for var in ("CMAKE_PREFIX_PATH", "orthowatch_DIR", "orthowatch_ROOT"):
        env.pop(var, None)
    return env


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    proc = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, env=_env(),
                          timeout=600, **kw)
    return proc


def _check(cmd, **kw) -> subprocess.CompletedProcess:
    proc = _run(cmd, **kw)
    assert proc.returncode == 0, f"{' '.join(map(str, cmd))}\n{proc.stdout}\n{proc.stderr}"
    return proc


def _configure_consumer(source: Path, build: Path, prefix: Path) -> subprocess.CompletedProcess:
    return _run([
        "cmake", "-S", source, "-B", build,
        f"-DCMAKE_PREFIX_PATH={prefix}",
        "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF",
        "-DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF",
        "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON",
        "-DCMAKE_BUILD_TYPE=Release",
    ])


@pytest.fixture(scope="module")
def prefix(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("cmake_install")
    build, prefix = tmp / "build", tmp / "prefix"
    _check(["cmake", "-S", REPO, "-B", build, "-DORTHOWATCH_BUILD_TESTS=OFF",
            f"-DCMAKE_INSTALL_PREFIX={prefix}"])
    _check(["cmake", "--build", build])
    _check(["cmake", "--install", build])
    return prefix


@pytest.fixture(scope="module")
def mit_prefix(tmp_path_factory) -> Path:
    """An install configured with ORTHOWATCH_WITH_CGAL=OFF, on a machine where CGAL cannot be
    found: it needs none."""
    tmp = tmp_path_factory.mktemp("cmake_install_mit")
    build, prefix = tmp / "build", tmp / "prefix"
    _check(["cmake", "-S", REPO, "-B", build, "-DORTHOWATCH_BUILD_TESTS=OFF",
            "-DORTHOWATCH_WITH_CGAL=OFF", "-DCMAKE_DISABLE_FIND_PACKAGE_CGAL=ON",
            f"-DCMAKE_INSTALL_PREFIX={prefix}"])
    _check(["cmake", "--install", build])
    return prefix


LICENCE_DIR = Path("share") / "doc" / "orthowatch"  # CMAKE_INSTALL_DOCDIR's default


def _installed_licences(prefix: Path) -> list:
    folder = prefix / LICENCE_DIR
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file())


def test_install_layout(prefix):
    include = prefix / "include" / "orthowatch"
    assert (include / "orthowatch.hpp").is_file()
    assert (include / "version.hpp").is_file()  # generated from the CMake project version
    for folder in ("core", "decompose", "coverage", "paper", "heuristic", "optimal", "solvers"):
        assert (include / folder).is_dir(), folder
    assert (include / "optimal" / "detail").is_dir()
    configs = sorted(prefix.glob("*/cmake/orthowatch/orthowatchConfig.cmake"))
    assert len(configs) == 1, configs
    cmake_dir = configs[0].parent
    for name in ("orthowatchConfigVersion.cmake", "orthowatchTargets.cmake"):
        assert (cmake_dir / name).is_file()
    version_file = (cmake_dir / "orthowatchConfigVersion.cmake").read_text()
    assert f'PACKAGE_VERSION "{PROJECT_VERSION}"' in version_file


def test_the_licence_texts_are_installed(prefix):
    """LICENSE and both texts of LICENSES/, byte for byte, under share/doc/orthowatch."""
    assert _installed_licences(prefix) == [
        "LICENSE", "LICENSES/GPL-3.0-or-later.txt", "LICENSES/MIT.txt"]
    for name in _installed_licences(prefix):
        assert (prefix / LICENCE_DIR / name).read_bytes() == (REPO / name).read_bytes(), name


def test_the_gpl_verifier_installs_only_with_cgal(prefix, mit_prefix):
    """The default install carries verify.hpp (GPL); an MIT-only install carries no GPL file,
    neither a header nor the GPL text, nor the verify targets."""
    assert (prefix / "include" / "orthowatch" / "verify.hpp").is_file()
    headers = sorted((mit_prefix / "include").rglob("*.hpp"))
    assert len(headers) > 30 and not [h for h in headers if h.name == "verify.hpp"]
    assert all(h.read_text().startswith("// SPDX-License-Identifier: MIT") for h in headers)
    assert _installed_licences(mit_prefix) == ["LICENSE", "LICENSES/MIT.txt"]
    assert not list(mit_prefix.rglob("orthowatchVerifyTargets*.cmake"))


def test_consumer_builds_and_runs(prefix, tmp_path):
    assert FIND_LINE in (CONSUMER / "CMakeLists.txt").read_text()
    assert "orthowatch::orthowatch" in (CONSUMER / "CMakeLists.txt").read_text()
    build = tmp_path / "consumer-build"
    configure = _configure_consumer(CONSUMER, build, prefix)
    assert configure.returncode == 0, configure.stdout + configure.stderr
    _check(["cmake", "--build", build])

    # The headers came from the installed prefix, not from the source tree.
    commands = json.loads((build / "compile_commands.json").read_text())
    (main_cmd,) = [c for c in commands if c["file"].endswith("main.cpp")]
    text = main_cmd.get("command") or " ".join(main_cmd["arguments"])
    assert str(prefix / "include") in text
    assert str(REPO / "cpp" / "include") not in text

    # find_package(orthowatch) without components never looked for CGAL (a lookup, found or
    # not, leaves CGAL_DIR in the cache; see test_find_package_components for the converse).
    assert "CGAL_DIR" not in (build / "CMakeCache.txt").read_text()

    exe = build / "consumer"
    assert exe.is_file()
    proc = _run([exe])
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "2 points, 0 bends, length 1: (1, 1) (2, 1)" in proc.stdout


@pytest.mark.parametrize("version", ["9.0", "0.2", "1"])
def test_incompatible_version_is_rejected(prefix, tmp_path, version):
    source = tmp_path / "consumer"
    shutil.copytree(CONSUMER, source)
    cmakelists = source / "CMakeLists.txt"
    text = cmakelists.read_text()
    assert FIND_LINE in text
    cmakelists.write_text(text.replace(FIND_LINE, f"find_package(orthowatch {version} REQUIRED)"))
    proc = _configure_consumer(source, tmp_path / "build", prefix)
    assert proc.returncode != 0
    out = proc.stdout + proc.stderr
    # It failed because of the version (the package itself was found), not for another reason.
    assert f'requested version "{version}"' in out, out
    assert PROJECT_VERSION in out, out


def test_compatible_version_requests_are_accepted(prefix, tmp_path):
    for i, version in enumerate([PROJECT_VERSION, MAJOR_MINOR, f"{PROJECT_VERSION} EXACT"]):
        source = tmp_path / f"consumer{i}"
        shutil.copytree(CONSUMER, source)
        cmakelists = source / "CMakeLists.txt"
        cmakelists.write_text(cmakelists.read_text().replace(
            FIND_LINE, f"find_package(orthowatch {version} REQUIRED)"))
        proc = _configure_consumer(source, tmp_path / f"build{i}", prefix)
        assert proc.returncode == 0, (version, proc.stdout + proc.stderr)


CONSUMER_VERIFY = Path(__file__).resolve().parent / "cmake_consumer_verify"


def test_verify_consumer_builds_and_runs(prefix, tmp_path):
    """orthowatch::verify is exported with CGAL as a dependency and works downstream."""
    cmake_dir = next(prefix.glob("*/cmake/orthowatch"))
    assert (cmake_dir / "orthowatchVerifyTargets.cmake").is_file()
    build = tmp_path / "verify_build"
    configured = _configure_consumer(CONSUMER_VERIFY, build, prefix)
    assert configured.returncode == 0, configured.stdout + configured.stderr
    _check(["cmake", "--build", build])
    exe = next(p for p in build.rglob("verify_consumer") if p.is_file())
    run = _check([exe])
    assert "route covers: 1, point covers: 0" in run.stdout


PROBE = """cmake_minimum_required(VERSION 3.15)
project(orthowatch_probe LANGUAGES {languages})
find_package(orthowatch 0.1 {arguments})
message(STATUS "probe: found=[${{orthowatch_FOUND}}] verify=[${{orthowatch_verify_FOUND}}]")
foreach(target orthowatch::orthowatch orthowatch::verify)
  if(TARGET ${{target}})
    message(STATUS "probe: target ${{target}}")
  endif()
endforeach()
"""

CORE, VERIFY = "probe: target orthowatch::orthowatch", "probe: target orthowatch::verify"

# case: (which install, find_package's arguments, CGAL findable, configures, what the output
# says, what it must not say)
COMPONENT_CASES = {
    "plain": ("full", "REQUIRED", True, True, [CORE, "verify=[]"], [VERIFY]),
    "verify": ("full", "REQUIRED COMPONENTS verify", True, True,
               ["found=[1]", "verify=[TRUE]", CORE, VERIFY], []),
    "verify_without_cgal": ("full", "REQUIRED COMPONENTS verify", False, False,
                            ["component 'verify' needs CGAL, which was not found",
                             "libcgal-dev", "CGAL_DIR"], []),
    "verify_not_installed": ("mit", "REQUIRED COMPONENTS verify", True, False,
                             ["component 'verify' is not installed",
                              "installed without CGAL (ORTHOWATCH_WITH_CGAL=OFF)"], []),
    "optional_verify_not_installed": (
        "mit", "REQUIRED OPTIONAL_COMPONENTS verify", True, True,
        ["found=[1]", "verify=[FALSE]", CORE,
         "orthowatch: optional component 'verify' is not installed"], [VERIFY]),
    "mit_install_without_cgal": ("mit", "REQUIRED", False, True, [CORE], [VERIFY]),
    "unknown_component": ("full", "REQUIRED COMPONENTS bogus", True, False,
                          ["unknown component 'bogus' (orthowatch has one component: verify)"],
                          []),
}


@pytest.mark.parametrize("case", sorted(COMPONENT_CASES))
def test_find_package_components(prefix, mit_prefix, tmp_path, case):
    """CGAL is looked up only for COMPONENTS verify; a requested component that cannot be given
    makes a REQUIRED find_package fail with a message that says why."""
    which, arguments, cgal, configures, says, never = COMPONENT_CASES[case]
    source = tmp_path / "probe"
    source.mkdir()
    # CGAL's own package wants a C++ compiler; the other cases skip its detection (faster).
    languages = "CXX" if which == "full" and "COMPONENTS verify" in arguments else "NONE"
    (source / "CMakeLists.txt").write_text(PROBE.format(arguments=arguments, languages=languages))
    build = tmp_path / "build"
    proc = _run(["cmake", "-S", source, "-B", build,
                 f"-DCMAKE_PREFIX_PATH={prefix if which == 'full' else mit_prefix}",
                 "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF",
                 "-DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF",
                 *([] if cgal else ["-DCMAKE_DISABLE_FIND_PACKAGE_CGAL=ON"])])
    out = proc.stdout + proc.stderr
    assert (proc.returncode == 0) == configures, out
    flat = " ".join(out.split())  # CMake wraps long messages
    assert [text for text in says if text not in flat] == [], out
    assert [text for text in never if text in flat] == [], out
    if configures:
        # A CGAL lookup, found or not, leaves CGAL_DIR in the cache: only COMPONENTS verify
        # looks (the plain cases' missing CGAL_DIR is the point; "verify" is the control).
        looked = "CGAL_DIR" in (build / "CMakeCache.txt").read_text()
        assert looked == (case == "verify"), case
