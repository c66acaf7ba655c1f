"""CITATION.cff: it parses (a small parser for the plain YAML it is written in; PyYAML is not a
dependency), carries the keys Citation File Format 1.2.0 requires, the version of
project(orthowatch VERSION ...) in CMakeLists.txt, the project's URLs, and a reference to the
seed paper as the paper presents itself, with the note that orthowatch corrects its
minimum-bends claim."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, List, Tuple

from tests.support.version import PROJECT_VERSION

REPO = Path(__file__).resolve().parents[2]
CFF = REPO / "CITATION.cff"
SEED = REPO.parent / "shared" / "seed" / "minimizing-turns-watchman-paper.md"  # not in CI
PAPER_TITLE = "Minimizing Turns in Watchman Robot Navigation: Strategies and Solutions"
PAPER_AUTHORS = [("Hamid", "Hoorfar"), ("Sara", "Moshtaghi Largani"), ("Reza", "Rahimi"),
                 ("Alireza", "Bagheri")]

# Citation File Format 1.2.0: the top-level keys of its schema, and the required ones.
CFF_KEYS = {"abstract", "authors", "cff-version", "commit", "contact", "date-released", "doi",
            "identifiers", "keywords", "license", "license-url", "message",
            "preferred-citation", "references", "repository", "repository-artifact",
            "repository-code", "title", "type", "url", "version"}
REQUIRED = {"cff-version", "message", "title", "authors"}

Line = Tuple[int, str]


def _scalar(text: str) -> str:
    if text.startswith('"'):
        assert text.endswith('"') and len(text) >= 2 and "\\" not in text[1:-1], text
        return text[1:-1]
    assert not re.match(r"[\[\]{}&*!|>'%@`#]", text) and ": " not in text, text
    assert not text.endswith(":") and " #" not in text, text
    return text


def _block(lines: List[Line], i: int, indent: int) -> Tuple[Any, int]:
    """The mapping or sequence whose lines start at lines[i], all at this indent."""
    if lines[i][1].startswith("- "):
        items: List[Any] = []
        while i < len(lines) and lines[i][0] == indent and lines[i][1].startswith("- "):
            item = lines[i][1][2:]
            if re.match(r"[\w-]+:( |$)", item):  # a mapping that starts on the dash's line
                lines[i] = (indent + 2, item)
                value, i = _block(lines, i, indent + 2)
            else:
                value, i = _scalar(item), i + 1
            items.append(value)
        return items, i
    mapping: dict = {}
    while i < len(lines) and lines[i][0] == indent:
        match = re.fullmatch(r"([\w-]+):(?: (.*))?", lines[i][1])
        assert match, f"not a key: {lines[i][1]!r}"
        key, rest = match.group(1), (match.group(2) or "").strip()
        assert key not in mapping, f"duplicate key {key}"
        i += 1
        if rest == ">-":  # a folded block scalar: its lines, joined by spaces
            folded = []
            while i < len(lines) and lines[i][0] > indent:
                folded.append(lines[i][1])
                i += 1
            assert folded, key
            mapping[key] = " ".join(folded)
        elif rest:
            mapping[key] = _scalar(rest)
        else:
            assert i < len(lines) and lines[i][0] > indent, f"{key} has no value"
            mapping[key], i = _block(lines, i, lines[i][0])
    return mapping, i


def parse(text: str) -> dict:
    lines: List[Line] = []
    for raw in text.splitlines():
        assert "\t" not in raw and raw == raw.rstrip(), repr(raw)
        if raw.strip() and not raw.lstrip().startswith("#"):
            lines.append((len(raw) - len(raw.lstrip(" ")), raw.strip()))
    assert lines and lines[0][0] == 0
    document, end = _block(lines, 0, 0)
    assert end == len(lines), f"unparsed from line {lines[end]}"
    return document


def test_the_parser_reads_what_it_should():
    text = ('a: 1\nb: "x: y"\nc:\n  - p\n  - q\nd:\n  - e: 1\n    f:\n      - g\n'
            "h: >-\n  one\n  two\n")
    assert parse(text) == {"a": "1", "b": "x: y", "c": ["p", "q"],
                           "d": [{"e": "1", "f": ["g"]}], "h": "one two"}


def test_the_citation_file_parses_with_the_keys_cff_requires():
    cff = parse(CFF.read_text(encoding="utf-8"))
    assert REQUIRED <= set(cff) <= CFF_KEYS, set(cff) ^ CFF_KEYS
    assert cff["cff-version"] == "1.2.0"
    assert cff["type"] == "software" and cff["title"] == "orthowatch"
    assert cff["authors"] == [{"name": "the orthowatch authors"}]


def test_the_version_is_the_cmake_project_version():
    assert parse(CFF.read_text(encoding="utf-8"))["version"] == PROJECT_VERSION


def test_the_urls_are_those_of_pyproject():
    cff = parse(CFF.read_text(encoding="utf-8"))
    pyproject = (REPO / "pyproject.toml").read_text(encoding="utf-8")
    source = re.search(r'^Source = "([^"]+)"', pyproject, re.M).group(1)
    assert cff["repository-code"] == cff["url"] == source
    assert cff["license-url"] == f"{source}/blob/main/LICENSE"


def test_it_names_the_seed_paper_and_the_correction():
    cff = parse(CFF.read_text(encoding="utf-8"))
    [paper] = cff["references"]
    assert paper["title"] == PAPER_TITLE
    assert [(a["given-names"], a["family-names"]) for a in paper["authors"]] == PAPER_AUTHORS
    abstract = cff["abstract"]
    assert "the paper claims that its routes have the minimum number of bends, which is false" \
        in abstract
    assert "docs/theory/paper-errata.md" in abstract and "docs/theory/paper-errata.md" in \
        paper["notes"]
    errata = (REPO / "docs" / "theory" / "paper-errata.md").read_text(encoding="utf-8")
    assert "## 7. Minimality claims are false" in errata  # the section the abstract cites
    if SEED.is_file():  # the seed paper itself, next to the repository (not in CI)
        seed = SEED.read_text(encoding="utf-8")
        assert seed.startswith(f"# {PAPER_TITLE}\n")
        for given, family in PAPER_AUTHORS:
            assert f"\n{given} {family}\n" in seed, family
            author = next(a for a in paper["authors"] if a["family-names"] == family)
            assert author["affiliation"].split(", ")[0] in seed, family
