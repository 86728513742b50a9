"""What the modules of a package declare about themselves, read without importing them.

A model family, a metric kind or a planning condition type is one module that says what it
is in one top-level literal assignment (``FAMILY = {...}``, ``METRIC = {...}``,
``CONDITION_TYPE = {...}``). The CLI and the workflow find them by reading the package's
source, so adding a module edits no list beside it: no other module's code changes. Reading is by syntax tree, not import,
so Snakemake can ask while it parses the DAG without loading torch.
"""

from __future__ import annotations

import ast
import functools

from swm import codegraph


class DeclarationError(ValueError):
    """A module's declaration is not a literal, or two modules declare the same name."""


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
