"""What the modules of a package declare about themselves, read without importing them.

A model family, a metric kind or a planning condition type is one module that says what it
is in one top-level literal assignment (``FAMILY = {...}``, ``METRIC = {...}``,
``CONDITION_TYPE = {...}``). The CLI and the workflow find them by reading the package's
source, so adding a module edits no list beside it: no other module's code changes. Reading is by syntax tree, not import,
so Snakemake can ask while it parses the DAG without loading torch. Each registry has the JSON
schema of its fields, whose ``description`` of each field is its documentation and whose
``default`` is what a declaration that leaves the field out means; ``check`` holds the
declarations to it.
"""

from __future__ import annotations

import ast
import functools

from swm import codegraph
from swm.errors import PipelineError
from swm.schema import check as check_against, validator


class DeclarationError(PipelineError, ValueError):
    """A module's declaration is not a literal, does not fit its schema, or two modules
    declare the same name."""


def check(package: str, name: str, key: str, schema: dict, where: str) -> None:
    """Each ``name`` declaration of ``package`` against ``schema`` (``check_each``)."""
    found = declarations(package, name, key).values()
    check_each(((f"{module}: {name}", declaration) for module, declaration in found), schema, where)


def check_each(found, schema: dict, where: str) -> None:
    """Fail naming what declares it, each key that does not fit and ``where`` (the schema's
    name) if one of the ``(who, declaration)`` pairs does not fit ``schema`` with its defaults
    filled in. The workflow checks every registry so before any job runs (``swm.config.check``);
    jobs read them as they are."""
    checker = validator(schema)
    defaults = {field: part["default"] for field, part in schema["properties"].items() if "default" in part}
    for who, declaration in found:
        try:
            check_against({**defaults, **declaration}, checker, who, every=True)
        except PipelineError as err:
            raise DeclarationError(f"{err} ({where} describes each field)") from None


def declarations(package: str, name: str, key: str) -> dict[str, tuple[str, dict]]:
    """``{declared[key]: (module, declared)}`` over the modules of ``package`` (not its
    subpackages) that assign a literal dict to the top-level ``name``, in module order."""
    folder = codegraph.module_path(package).parent
    found: dict[str, tuple[str, dict]] = {}
    for path in sorted(folder.glob("*.py")):
        if path.name == "__init__.py":
            continue
        module = f"{package}.{path.stem}"
        declared = _declared(path.read_text(), str(path.relative_to(codegraph.ROOT)), name)
        if declared is None:
            continue
        if not isinstance(declared, dict) or key not in declared:
            raise DeclarationError(f"{module}: {name} must be a dict literal with a {key!r} entry")
        if declared[key] in found:
            raise DeclarationError(
                f"{module} and {found[declared[key]][0]} both declare {name} {key} {declared[key]!r}"
            )
        found[declared[key]] = (module, declared)
    return found


def literal(module: str, name: str):
    """The literal that ``module`` assigns to its top-level ``name`` (None: it assigns none),
    read the same way, for a fact one module states for the workflow (a table's config keys)."""
    path = codegraph.module_path(module)
    if path is None:
        raise DeclarationError(f"no module {module} under {codegraph.ROOT}")
    return _declared(path.read_text(), str(path.relative_to(codegraph.ROOT)), name)


@functools.lru_cache(maxsize=None)
def _declared(source: str, filename: str, name: str):
    for node in ast.parse(source, filename).body:
        target = node.target if isinstance(node, ast.AnnAssign) else None
        if isinstance(node, ast.Assign) and len(node.targets) == 1:
            target = node.targets[0]
        if isinstance(target, ast.Name) and target.id == name and node.value is not None:
            try:
                return ast.literal_eval(node.value)
            except ValueError:
                raise DeclarationError(f"{filename}: {name} must be a literal (no names or calls)") from None
    return None
