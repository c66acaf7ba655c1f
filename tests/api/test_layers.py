"""The C++ house: folders are layers, and includes only go down them.

core < region < maps < options < decompose < coverage < bounds < paper < heuristic < optimal <
solvers < clearance < orthowatch.hpp, with each folder's detail/ on its folder's layer; verify.hpp (GPL, its own
include root) sits on top and is not in the MIT root. Every MIT header says so in its first
line.
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MIT_ROOT = ROOT / "cpp" / "include"
GPL_ROOT = ROOT / "cpp" / "verify" / "include"
LAYERS = ["core", "region", "maps", "options.hpp", "decompose", "coverage", "bounds", "paper",
          "heuristic", "optimal", "solvers", "clearance", "orthowatch.hpp", "verify.hpp"]
GENERATED = {"orthowatch/version.hpp": "core"}  # made by CMake from cmake/version.hpp.in
INCLUDE = re.compile(r'^#include ([<"])([^>"]+)[>"]', re.M)


def _layer(relative: str) -> int:
    """The layer of a header path relative to an include root, e.g. orthowatch/core/route.hpp."""
    relative = GENERATED.get(relative, relative)
    parts = relative.split("/")
    return LAYERS.index(parts[1] if parts[0] == "orthowatch" else parts[0])


def _headers():
    for root in (MIT_ROOT, GPL_ROOT):
        for path in sorted(root.rglob("*.hpp")):
            yield root, path


def _included(root: Path, path: Path):
    for quote, name in INCLUDE.findall(path.read_text()):
        if quote == '"':
            yield str((path.parent / name).resolve().relative_to(root))
        elif name.startswith("orthowatch/"):
            yield name


def test_includes_only_go_down_the_layers():
    upward = []
    for root, path in _headers():
        own = _layer(str(path.relative_to(root)))
        for name in _included(root, path):
            if _layer(name) > own:
                upward.append(f"{path.relative_to(ROOT)} includes {name}")
    assert upward == []
    assert sum(1 for _ in _headers()) > 30


def test_every_header_exists_where_its_includes_say():
    missing = []
    for root, path in _headers():
        for name in _included(root, path):
            if name not in GENERATED and not any((r / name).exists() for r in (MIT_ROOT, GPL_ROOT)):
                missing.append(f"{path.relative_to(ROOT)} includes {name}")
    assert missing == []


def test_the_gpl_verifier_has_its_own_root():
    assert not list(MIT_ROOT.rglob("verify.hpp"))
    assert (GPL_ROOT / "orthowatch" / "verify.hpp").read_text().startswith(
        "// SPDX-License-Identifier: GPL-3.0-or-later")
    for path in MIT_ROOT.rglob("*.hpp"):
        assert path.read_text().startswith("// SPDX-License-Identifier: MIT"), path


def test_public_signatures_carry_no_detail_types():
    """Outside namespace detail, no free function of the headers (a declaration at column 0)
    names a detail:: type in its return type or its parameters; bodies may use detail:: freely.
    exact_sum, which route::exact_length() returns, is public (core/exact_sum.hpp)."""
    declaration = re.compile(r"^(?:template <[^\n]*>\n)?(?:inline |constexpr )*[A-Za-z_][^\n=;]*?"
                             r"\b\w+\((?:[^()]|\([^()]*\))*\)", re.M)
    offenders = []
    for root, path in _headers():
        text = path.read_text()
        public = re.sub(r"namespace detail \{.*?\}  // namespace detail", "", text, flags=re.S)
        for m in declaration.finditer(public):
            if "detail::" in m.group(0):
                offenders.append(f"{path.relative_to(ROOT)}: {m.group(0)[:80]}")
    assert offenders == []
    route_hpp = (MIT_ROOT / "orthowatch" / "core" / "route.hpp").read_text()
    assert "exact_sum exact_length() const" in route_hpp
    assert "class exact_sum" in (MIT_ROOT / "orthowatch" / "core" / "exact_sum.hpp").read_text()
