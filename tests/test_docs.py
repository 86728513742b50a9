"""Numbers in the docs: a measured number is dated with the commit and environment that gave it.

A number typed into prose goes stale at the next change. The docs (README.md, benchmarks/README.md, docs/*.md) may
hold definitions (the study's values, config.yaml's) and measurements; a measurement (a
decimal of two or more places, a count out of a total, a ± spread, a percentage, a duration,
a ratio ×) stands in a section that says where it came from, in a line such as

    Measured at 3f1e977 with MuJoCo 4.0.1, torch 2.13.0+cpu (2026-12-15).

in the section itself or in one that encloses it (the text before a document's first
heading encloses the whole document). Code (fenced blocks and `spans`) is not prose: it shows
commands and outputs. Numbers that a build makes belong in its macros, not here.

And every pointer into the definitions (`docs/definitions.md#SECTION`, in any tracked file)
names one of its sections.
"""

from __future__ import annotations

import re
import subprocess

import pytest

from conftest import ROOT

DOCS = sorted([ROOT / "README.md", ROOT / "benchmarks/README.md", *(ROOT / "docs").glob("*.md")])
MEASURED = re.compile(
    r"(?<![\w.])\d+\.\d{2,}(?![\w.])"  # 0.27, 1.241
    r"|(?<![/\w])\d+/\d+(?![/\w])"  # 16/60 (not 80/10/10, not a path)
    r"|\d\s*±\s*\d"  # 0.27 ± 0.08
    r"|\d\s*%"  # 78 %
    r"|(?<![\w.])\d+(?:\.\d+)?(?:[–-]\d+(?:\.\d+)?)?\s*(?:s|ms|min|minutes|seconds)\b"  # 93 s, 10-12 minutes
    r"|\d\s*×"  # 5×
)
STAMP = re.compile(r"Measured at ([0-9a-f]{7,40}) with ([^()]*?MuJoCo \d[^()]*?)\s+\((\d{4}-\d{2}-\d{2})\)")
HEADING = re.compile(r"^(#+) ")


def prose(text: str) -> str:
    """The text without fenced code blocks and inline code spans."""
    text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
    return re.sub(r"`[^`\n]*`", "", text)


def sections(text: str) -> list[tuple[list[str], str]]:
    """(the headings enclosing it, outermost first; its own text) for each section; the
    text before the first heading has no headings."""
    out, path, body = [], [], []
    for line in text.splitlines():
        found = HEADING.match(line)
        if found:
            out.append((list(path), "\n".join(body)))
            level = len(found[1])
            path = [h for h in path if len(HEADING.match(h)[1]) < level] + [line]
            body = []
        else:
            body.append(line)
    out.append((list(path), "\n".join(body)))
    return out


def undated(text: str) -> list[str]:
    """'heading: the first undated measurement' for each section that has one."""
    stamped: set[tuple[str, ...]] = set()
    found = []
    for headings, body in sections(prose(text)):
        here = tuple(headings)
        if STAMP.search(body):
            stamped.add(here)
        dated = any(here[:i] in stamped for i in range(len(here) + 1))
        number = MEASURED.search(body)
        if number and not dated:
            found.append(f"{headings[-1] if headings else '(preamble)'}: '{number[0]}'")
    return found


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_every_measured_number_in_the_docs_is_dated(doc):
    assert undated(doc.read_text()) == [], f"{doc.name}: date these sections (a 'Measured at' line) or use macros"


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_every_stamp_names_a_commit_of_this_history(doc):
    for commit, _, _ in STAMP.findall(doc.read_text()):
        done = subprocess.run(["git", "-C", str(ROOT), "cat-file", "-e", f"{commit}^{{commit}}"], capture_output=True)
        assert done.returncode == 0, f"{doc.name}: 'Measured at {commit}' names no commit of this repository"


def test_the_check_finds_an_undated_number_and_accepts_a_dated_one():
    doc = "# A\nThe sparse planner solved 16/60.\n## B\nMeasured at abc1234 with MuJoCo 4.0.1 (2026-12-18).\n0.27 ± 0.08\n"
    assert undated(doc) == ["# A: '16/60'"]
    assert undated("Splits are 80/10/10 (`--config '{\"eps\":0.001}'`), N = 3, 5, 8.\n") == []
    assert undated("Measured at abc1234 with MuJoCo 4.0.1 (2026-12-18).\n# A\ntook 93 s\n") == []


def anchors(markdown: str) -> set[str]:
    """The anchors of a document's headings, as GitHub spells them."""
    headings = re.findall(r"^#+ (.+)$", markdown, flags=re.M)
    return {re.sub(r"[^\w\- ]", "", h).strip().lower().replace(" ", "-") for h in headings}


def dangling(texts: dict[str, str], sections: set[str]) -> list[str]:
    """'file: #anchor' for each docs/definitions.md#anchor in ``texts`` that names no section."""
    return [
        f"{name}: #{anchor}"
        for name, text in texts.items()
        for anchor in re.findall(r"definitions\.md#([\w-]+)", text)
        if anchor not in sections
    ]


def test_every_pointer_into_the_definitions_names_a_section():
    listed = subprocess.run(["git", "-C", str(ROOT), "ls-files"], capture_output=True, text=True, check=True)
    texts = {
        name: (ROOT / name).read_text(errors="replace")
        for name in listed.stdout.split()
        if name.endswith((".py", ".md", ".yaml", ".smk", ".rst"))
        and name != "tests/test_docs.py"  # its own examples
        and (ROOT / name).is_file()
    }
    found = [text for name, text in texts.items() if "definitions.md#" in text]
    assert len(found) > 5 and dangling(texts, anchors((ROOT / "docs/definitions.md").read_text())) == []


def test_the_pointer_check_finds_a_section_that_is_not_there():
    sections = anchors("# Definitions\n## Metrics\n## Planning: CEM\n")
    assert sections == {"definitions", "metrics", "planning-cem"}
    assert dangling({"a.py": "see docs/definitions.md#metrics and docs/definitions.md#rollouts"}, sections) == [
        "a.py: #rollouts"
    ]
