"""The paper's parts (workflow/reference/parts.yaml): the report's sections in the paper's order,
each with the claims it judges and the tables, figures and paper's numbers it shows."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import yaml

import swm.schema
from swm.errors import ArtifactError, PipelineError

FILE = "workflow/reference/parts.yaml"
# where whatever no part shows is set: the report's closing section
BEYOND = {
    "part": "beyond",
    "title": "Beyond the paper's parts",
    "paper": f"none of its parts ({FILE} names none of these)",
}
KINDS = ("table", "figure", "compared")  # what a part shows: ours, or a table of the paper's numbers
NAME = {"type": "string", "minLength": 1}
SCHEMA = {
    "type": "array",
    "minItems": 1,
    "message": "the parts are a list of parts",
    "items": {
        **swm.schema.exactly(
            ("part", "title", "paper", "claims", "show"), (), "a part needs part, title, paper, claims, show"
        ),
        "properties": {
            "part": {"type": "string", "pattern": "^[a-z_]+$", "message": "a part's name is lower case: {value}"},
            "title": NAME,
            "paper": NAME,
            "claims": {"type": "array", "items": {"type": "string", "pattern": "^C[0-9]+$"}},
            "show": {
                "type": "array",
                "items": {
                    "oneOf": [
                        swm.schema.exactly(("table", "title"), ("number",), "a shown table needs table, title"),
                        swm.schema.exactly(("figure", "title"), ("number",), "a shown figure needs figure, title"),
                        swm.schema.exactly(("compared",), (), "a shown comparison names a table of paper.yaml"),
                    ],
                    "message": "each shown item is {table, title}, {figure, title} (each with the paper's number if "
                    "it has one) or {compared}: {value}",
                },
            },
        },
    },
}


@cache
def _checker():
    return swm.schema.validator(SCHEMA)


def read(path: str | Path = FILE) -> list[dict]:
    """The parts, checked: each claim and each shown item in one part at most."""
    try:
        parts = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as err:
        raise ArtifactError(f"{path}: not a readable parts file ({err})") from None
    try:
        swm.schema.check(parts, _checker(), str(path))
    except PipelineError as err:
        raise ArtifactError(str(err)) from None
    seen: dict[tuple[str, str], str] = {}
    for part in parts:
        for what, name in [*(("claim", c) for c in part["claims"]), *map(shown, part["show"])]:
            if (what, name) in seen:
                raise ArtifactError(f"{path}: {what} {name} is in part {seen[what, name]} and in part {part['part']}")
            seen[what, name] = part["part"]
    return parts


def shown(item: dict) -> tuple[str, str]:
    """('table', 'headline') of a shown item."""
    kind = next(k for k in KINDS if k in item)
    return kind, item[kind]


def part_of(parts: list[dict]) -> dict[tuple[str, str], dict]:
    """{('claim', 'C01') or ('table', 'headline') ...: its part}."""
    return {key: part for part in parts for key in [*(("claim", c) for c in part["claims"]), *map(shown, part["show"])]}


def title(item: dict) -> str:
    """A shown table's or figure's title in the contents: 'Table I: prediction accuracy and efficiency'."""
    return f"{item['number']}: {item['title']}" if "number" in item else item["title"]


def titles(parts: list[dict]) -> dict[tuple[str, str], str]:
    """{('table', 'headline'): 'Table I: ...'} of every shown table and figure."""
    return {shown(item): title(item) for part in parts for item in part["show"] if "title" in item}


def category(parts: list[dict], part: dict) -> str:
    """A part's title numbered in the paper's order, ``BEYOND`` after them all (the Snakemake report
    sorts its categories by name)."""
    return f"{[*parts, BEYOND].index(part) + 1}. {part['title']}"


def grouped(parts: list[dict], claims: list[dict]) -> list[tuple[dict, list[dict]]]:
    """(part, its claims in their order) for each part with a claim, in the paper's order, and then
    the claims no part judges under ``BEYOND``."""
    placed = part_of(parts)
    found = [(part, [c for c in claims if placed.get(("claim", c["id"])) is part]) for part in parts]
    found.append((BEYOND, [c for c in claims if ("claim", c["id"]) not in placed]))
    return [(part, these) for part, these in found if these]
