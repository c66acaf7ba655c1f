"""The reference pages are the code's own words: docs/reference/ is what orthowatch._docs
generates from the solver table, the numpy-style docstrings and the CLI parser; the README quotes
the solver table; and every example in the public docstrings runs (doctest)."""

from __future__ import annotations

import doctest
import importlib
from pathlib import Path

import pytest

from orthowatch import _docs

ROOT = Path(__file__).resolve().parents[2]
PUBLIC_MODULES = ["orthowatch", "orthowatch._api", "orthowatch._verify_api",
                  "orthowatch._decompose", "orthowatch._generate", "orthowatch._grid",
                  "orthowatch._map_files", "orthowatch._formats", "orthowatch._svg",
                  "orthowatch._plot", "orthowatch._covers"]


@pytest.mark.parametrize("page", sorted(_docs.PAGES))
def test_reference_page_is_generated_from_the_code(page):
    written = (ROOT / "docs" / "reference" / page).read_text(encoding="utf-8")
    assert written == _docs.PAGES[page]() + "\n", (
        f"docs/reference/{page} is stale: run python -m orthowatch._docs docs/reference")


def test_readme_quotes_the_solver_table():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert _docs.solver_table_markdown(link_prefix="docs/") in readme


def test_api_page_has_every_public_name_and_its_sections():
    page = _docs.api_markdown()
    for obj in _docs._api_objects():
        assert f"## `orthowatch.{obj.__name__}`" in page
    for section in ("Parameters\n----------", "Returns\n-------", "Raises\n------",
                    "Examples\n--------"):
        assert section in page


@pytest.mark.parametrize("module", PUBLIC_MODULES)
def test_docstring_examples_run(module):
    result = doctest.testmod(importlib.import_module(module), optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0, result


def test_readme_quickstart_runs():
    """The README's Python quickstart is a doctest: its printed values are the real ones."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    block = readme.split("```python\n", 1)[1].split("```", 1)[0]
    test = doctest.DocTestParser().get_doctest(block, {}, "README quickstart", "README.md", 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test)
    assert runner.summarize(verbose=False) == (0, len(test.examples)) and test.examples
