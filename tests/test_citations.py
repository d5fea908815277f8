"""What the text of the repository cites is there for its reader: every repository path a
comment, docstring, README.md or docs/ page names exists (with the line, test or anchor it
names), and nothing cites a document users do not have (design notes, measurement notes, a
style guide, course material or an issue number). Comments cite docs/ pages or papers."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from tests.conftest import ROOT

#: The text files a reader of the repository reads: code, tests, benchmarks, docs, examples.
SUFFIXES = {".py", ".md", ".yaml", ".yml", ".toml", ".txt"}
SKIPPED = {".git", "__pycache__", ".pytest_cache", ".benchmarks", "image_cache"}
TOP = r"(?:pipeline|filters|tests|benchmarks|docs|configs|\.ci)"
#: ``pipeline/x/y.py``, ``tests/test_x.py:12``, ``tests/test_x.py::test_y``, ``docs/x.md#anchor``.
REPO_PATH = re.compile(TOP + r"/[\w./-]*[\w/]")
#: A path inside the package, as the architecture notes write them: ``scene/mesh.py``.
PACKAGE_PATH = re.compile(r"(?:[a-z_]+/)+[a-z_]+\.py")
TAIL = re.compile(r":(\d+)(?:-(\d+))?\b|::(\w+)|#([\w-]+)")
#: Citations of what users do not have.
FORBIDDEN = {
    "the design notes (SPEC)": re.compile(r"\bSPEC\b"),
    "a section number of the design notes": re.compile(r"(?<!\d{4}, )§"),
    "the measurement notes (FACTS.md)": re.compile(r"\bFACTS\.md\b"),
    "the style guide (STYLE.md)": re.compile(r"\bSTYLE\.md\b"),
    "the course material (the seeds)": re.compile(r"\bseeds\b|\bseed's\b|\blecture notes\b"),
    "an issue": re.compile(r"\b[Ii]ssues? #?\d+|\bissue\d+|(?<![\w&#])#\d{1,4}\b(?![\w])|\b[Tt]he issue's\b"),
}
#: Lines that name a forbidden word to say it is not cited.
ALLOWED = {("tests/test_docs.py", 'assert "SPEC" not in readme')}


def text_files() -> list[Path]:
    files = [ROOT / "README.md"]
    for top in ("pipeline", "filters", "tests", "benchmarks", "docs", "configs", ".ci"):
        files += [p for p in sorted((ROOT / top).rglob("*")) if p.is_file() and not SKIPPED & set(p.parts)
                  and (p.suffix in SUFFIXES or p.parent.name == ".ci")]
    return [p for p in files if p.resolve() != Path(__file__).resolve()]


def lines_of(path: Path):
    for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
        yield f"{path.relative_to(ROOT)}:{number}", line


def slug(heading: str) -> str:
    """GitHub's anchor of a Markdown heading."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def anchors(page: Path) -> set[str]:
    text = page.read_text()
    return set(re.findall(r'<a id="([^"]+)"></a>', text)) | {slug(h) for h in re.findall(r"^#+ (.+)$", text, re.M)}


def problem(target: Path, tail: re.Match | None) -> str | None:
    """What is wrong with a reference to ``target`` (and its ``:line``, ``::test`` or ``#anchor``)."""
    if not target.exists():
        return "does not exist"
    if tail is None:
        return None
    line, last, name, anchor = tail.groups()
    if line:
        count = len(target.read_text().splitlines())
        return f"has {count} lines" if int(last or line) > count else None
    if name:
        return None if re.search(rf"^\s*(?:async )?(?:def|class) {name}\b", target.read_text(), re.M) else f"has no {name}"
    if target.suffix == ".md":
        return None if anchor in anchors(target) else f"has no anchor #{anchor}"
    return None


def references(line: str):
    """The repository paths a line names: (the path as written, its file, its line/test/anchor)."""
    for pattern, bases in ((REPO_PATH, ("",)), (PACKAGE_PATH, ("", "pipeline/"))):
        for m in pattern.finditer(line):
            before, after = line[max(m.start() - 1, 0): m.start()], line[m.end(): m.end() + 1]
            if m.start() and (before.isalnum() or before in "./-_") or after in ("*", "{", "<"):
                continue  # inside a longer word or path, or a pattern (tests/test_*.py)
            if pattern is PACKAGE_PATH and re.match(TOP + "/", m.group()):
                continue
            if "package:" in line or "__file__" in line:
                continue  # a file inside another installed package
            path = m.group().rstrip("./")
            tail = TAIL.match(line, m.start() + len(path)) if not path.endswith("/") else None
            targets = [ROOT / base / path for base in bases]
            yield path, next((t for t in targets if t.exists()), targets[0]), tail


def test_every_path_the_repository_names_exists():
    wrong = []
    for file in text_files():
        for where, line in lines_of(file):
            for path, target, tail in references(line):
                if (why := problem(target, tail)) is not None:
                    wrong.append(f"{where}: {path}{tail.group() if tail else ''} {why}")
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("kind", FORBIDDEN)
def test_nothing_cites_what_users_do_not_have(kind):
    found = [f"{where}: {line.strip()}" for file in text_files() for where, line in lines_of(file)
             if FORBIDDEN[kind].search(line) and (where.rsplit(":", 1)[0], line.strip()) not in ALLOWED]
    assert not found, f"cite a docs/ page or a paper instead of {kind}:\n" + "\n".join(found)
