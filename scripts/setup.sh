#!/usr/bin/env bash
# Installs everything orthowatch needs on a fresh Debian/Ubuntu machine: the C++ toolchain,
# doctest and CGAL (libcgal-dev, with GMP and MPFR) from apt (only what is missing), and the package with its test dependencies into
# ./.venv with pip. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
command -v g++ >/dev/null 2>&1 || missing+=(g++)
[ -f /usr/include/doctest/doctest.h ] || missing+=(doctest-dev)
[ -f /usr/include/CGAL/Polygon_set_2.h ] || missing+=(libcgal-dev)
python3 -m venv --help >/dev/null 2>&1 || missing+=(python3-venv)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: apt-get install ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

[ -x .venv/bin/python ] || python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
# cmake and ninja from PyPI, so that the C++ tests need no system cmake.
.venv/bin/python -m pip install -q cmake ninja
.venv/bin/python -m pip install -q ".[test]"
echo "setup: done ($(.venv/bin/orthowatch --version))"
