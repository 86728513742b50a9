"""What the project's own text says about the project holds: every config key a string of
swm names is a key of the schema, every package swm imports is declared, and nothing a user
reads points outside the repository."""

import ast
import re
import subprocess
import sys
import tomllib
from importlib.metadata import packages_distributions

from conftest import ROOT
from swm.config import SCHEMA_FILE, schema

SCHEMA_TREE = schema()  # as validated: with what the model families, metric kinds and condition types declare


def strings(package: str):
    """(file, line, text) of every string constant in the modules under ``package``, f-strings' literal parts too."""
    for path in sorted((ROOT / package).rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                yield path.relative_to(ROOT), node.lineno, node.value


def resolve(node: dict) -> list[dict]:
    """A schema node with its local ``$ref`` followed and its ``allOf``/``anyOf``/``oneOf`` parts beside it."""
    found = [node]
    if "$ref" in node:
        target = SCHEMA_TREE
        for part in node["$ref"].removeprefix("#/").split("/"):
            target = target[part]
        found += resolve(target)
    for combinator in ("allOf", "anyOf", "oneOf"):
        for part in node.get(combinator, []):
            found += resolve(part)
    return found


def children(node: dict, name: str) -> list[dict]:
    """The schema nodes the key ``name`` of an object (or of an array's items) of ``node`` can be."""
    found = []
    for part in resolve(node):
        if name in part.get("properties", {}):
            found.append(part["properties"][name])
        if isinstance(part.get("additionalProperties"), dict):  # a map of names the user chooses
            found.append(part["additionalProperties"])
        if isinstance(part.get("items"), dict):
            found += children(part["items"], name)
    return found


def schema_has(key: str) -> bool:
    nodes = [SCHEMA_TREE]
    for name in key.split("."):
        nodes = [child for node in nodes for child in children(node, name)]
    return bool(nodes)


# A dotted name that starts with a top-level key of the config: `env.layout.by_count`, not
# `swm.data.split` (a module) nor `seed0.json` (a file).
KEY = re.compile(rf"(?<![\w./-])(?:{'|'.join(SCHEMA_TREE['properties'])})(?:\.[A-Za-z_]\w*)+")


def test_every_config_key_a_message_names_is_in_the_schema():
    named = [(f"{path}:{line}", key) for path, line, text in strings("swm") for key in KEY.findall(text)]
    assert len(named) > 10  # the messages of swm/config.py alone name more
    wrong = [f"{where}: {key}" for where, key in named if not schema_has(key)]
    assert not wrong, f"keys not in {SCHEMA_FILE.name}: {wrong}"


def test_the_key_check_tells_a_wrong_key_from_a_right_one():
    assert schema_has("env.layout.by_count") and schema_has("models.sparse.lambda_s")
    assert not schema_has("env.layouts") and not schema_has("models.sparse.banana")


def top_level_imports(folder: str) -> set[str]:
    names = set()
    for path in (ROOT / folder).rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names |= {alias.name.split(".")[0] for alias in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                names.add(node.module.split(".")[0])
    local = {
        "swm",
        "conftest",
        *(p.stem for p in (ROOT / folder).glob("*.py")),
        *(p.name for p in (ROOT / folder).iterdir() if p.is_dir()),
    }
    return {name for name in names if name not in sys.stdlib_module_names and name not in local}


def declared(requirements: list[str]) -> set[str]:
    return {re.split(r"[\s<>=!~;\[]", r, maxsplit=1)[0].lower().replace("_", "-") for r in requirements}


def undeclared(folder: str, requirements: list[str]) -> list[str]:
    """Imports of ``folder`` whose distributions are not among ``requirements``."""
    dists = packages_distributions()
    have = declared(requirements)
    return sorted(
        name
        for name in top_level_imports(folder)
        if not {d.lower().replace("_", "-") for d in dists.get(name, [name])} & have
    )


def test_every_package_swm_imports_is_declared():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert undeclared("swm", project["dependencies"]) == []
    assert undeclared("tests", project["dependencies"] + project["optional-dependencies"]["test"]) == []


def test_the_import_check_finds_a_missing_declaration():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    without = [r for r in project["dependencies"] if not r.startswith(("jsonschema", "pyyaml"))]
    assert undeclared("swm", without) == ["jsonschema", "yaml"]


def test_nothing_tracked_points_outside_the_repository():
    grep = ["git", "grep", "-I", "-l", "-F", "../shared", "--", ".", ":!tests/test_consistency.py"]
    tracked = subprocess.run(grep, cwd=ROOT, capture_output=True, text=True)
    assert tracked.returncode in (0, 1), tracked.stderr  # 1: no match
    assert tracked.stdout.split() == [], "these files point to ../shared, which a clone does not have"


def test_every_section_mark_of_the_config_is_a_section_of_the_definitions():
    text = (ROOT / "config.yaml").read_text()
    marks = set(re.findall(r"(?<!')#([a-z][\w-]*)", text))  # a comment's "#" has a space, a colour's a quote
    headings = re.findall(r"^## (.+)$", (ROOT / "docs/definitions.md").read_text(), flags=re.M)
    anchors = {re.sub(r"[^\w\- ]", "", h).strip().lower().replace(" ", "-") for h in headings}
    assert len(marks) > 5 and marks <= anchors, sorted(marks - anchors)
