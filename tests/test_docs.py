"""docs/ says what the code does: its reference pages are the generator's output for this tree,
its links land, every model's page gives the model's formula, and the README sends users there
(not to the design notes, which users do not have)."""
from __future__ import annotations

import importlib.util
import re

import pytest

from pipeline.lighting import MODELS
from tests.conftest import ROOT

_spec = importlib.util.spec_from_file_location("generate", ROOT / "docs" / "generate.py")
generate = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(generate)
PAGES = generate.pages()


@pytest.mark.parametrize("name", sorted(PAGES))
def test_a_reference_page_is_up_to_date(name):
    assert (ROOT / "docs" / name).read_text() == PAGES[name], f"docs/{name} is out of date: run python3 docs/generate.py"


def test_every_link_between_the_pages_lands():
    pages = {p.name: p.read_text() for p in (ROOT / "docs").glob("*.md")}
    anchors = {name: set(re.findall(r'<a id="([^"]+)"></a>', text)) for name, text in pages.items()}
    for name, text in pages.items():
        for page, anchor in re.findall(r"\]\(([\w-]+\.md)(?:#([\w-]+))?\)", text):
            assert page in pages, f"docs/{name} links to {page}, which does not exist"
            assert not anchor or anchor in anchors[page], f"docs/{name} links to {page}#{anchor}, which is not there"


def test_every_model_gives_its_formula():
    text = PAGES["models.md"]
    for name in MODELS:
        section = text.split(f"\n## {name}\n", 1)[1].split("\n## ", 1)[0]
        assert "R = " in section, f"models.md: {name} has no formula"


def test_the_readme_sends_users_to_the_docs_not_to_the_design_notes():
    readme = (ROOT / "README.md").read_text()
    assert "](docs/README.md)" in readme
    assert "SPEC" not in readme
