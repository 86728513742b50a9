"""Which top-level definitions of swm a job can run: the function-level graph a rerun key could
hold, so that a body edit to a helper reruns only the jobs that can call it (a prototype beside
``swm.codegraph``, whose keys hold whole modules; not yet wired into the workflow).

A module's nodes are its top-level statements: a def or a class (its whole body) by its name,
an assignment by each name it binds, and its import-time effects (every other statement: a
call, an ``if``, a loop) as one node that runs whenever the module is imported. A node's
fingerprint is its syntax tree without docstrings; its edges are the names it loads:

- a top-level name of its own module: that node;
- a name bound by ``from swm.x import y``: node y of swm.x (module swm.x.y if y is one);
- ``m.attr`` where m is an imported swm module: node attr of m;
- an imported swm module used as an object (passed on, ``getattr`` on it): the whole module,
  as is a module loaded by name at run time (``codegraph.import_by_name``).

Reaching a module runs its packages' and its own import-time effects. Names that resolve to
nothing of swm (builtins, locals, other packages) are not edges; a local that shadows a
top-level name costs an edge too many, never one too few.
"""

from __future__ import annotations

import ast
import functools
import hashlib
from dataclasses import dataclass

from swm import codegraph

WHOLE = "*"  # every node of a module
EFFECTS = "<import>"  # a module's import-time statements


@dataclass(frozen=True)
class Module:
    nodes: dict[str, tuple[str, frozenset[str]]]  # name -> (fingerprint, the names it loads)
    aliases: dict[str, tuple[str, str | None]]  # local name -> (module, its attribute or None)


def digest(nodes: list[ast.AST]) -> str:
    stripped = [codegraph._strip_docstrings(ast.Module(body=[n], type_ignores=[])) for n in nodes]
    return hashlib.sha256("".join(ast.dump(t, annotate_fields=False) for t in stripped).encode()).hexdigest()


def loads(nodes: list[ast.AST]) -> frozenset[str]:
    """The names the statements load, ``base.attr`` where a name is an attribute's base."""
    found = set()
    for node in nodes:
        bases = {id(a.value): a.attr for a in ast.walk(node) if isinstance(a, ast.Attribute)}
        for n in ast.walk(node):
            if isinstance(n, ast.Name):
                found.add(f"{n.id}.{bases[id(n)]}" if id(n) in bases else n.id)
    return frozenset(found)


def bound(stmt: ast.AST) -> list[str] | None:
    """The names an assignment binds, None where it stores into something (``a[k] = v``,
    ``a.b = v``: an import-time effect)."""
    targets = stmt.targets if isinstance(stmt, ast.Assign) else [stmt.target]
    names = []
    for t in targets:
        for n in [t] if isinstance(t, ast.Name) else t.elts if isinstance(t, (ast.Tuple, ast.List)) else [None]:
            if not isinstance(n, ast.Name):
                return None
            names.append(n.id)
    return names


@functools.lru_cache(maxsize=None)
def parse(name: str) -> Module:
    path = codegraph.module_path(name)
    tree = ast.parse(path.read_text(), str(path))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    aliases: dict[str, tuple[str, str | None]] = {}
    for node in ast.walk(tree):  # imports anywhere, function-level ones included
        if isinstance(node, ast.Import):
            for a in node.names:
                aliases[a.asname or a.name.split(".")[0]] = (a.name if a.asname else a.name.split(".")[0], None)
        elif isinstance(node, ast.ImportFrom):
            base = package.rsplit(".", node.level - 1)[0] if node.level else ""
            base = ".".join(p for p in (base, node.module) if p)
            for a in node.names:
                inner = f"{base}.{a.name}"
                aliases[a.asname or a.name] = (inner, None) if codegraph._is_ours(inner) else (base, a.name)
    nodes, effects = {}, []
    for stmt in tree.body:
        if isinstance(stmt, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            nodes[stmt.name] = (digest([stmt]), loads([stmt]))
        elif isinstance(stmt, (ast.Assign, ast.AnnAssign)) and bound(stmt) is not None:
            for target in bound(stmt):
                nodes[target] = (digest([stmt]), loads([stmt]))
        elif isinstance(stmt, (ast.Import, ast.ImportFrom)):
            continue
        elif isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Constant):
            continue  # a docstring
        else:
            effects.append(stmt)
    nodes[EFFECTS] = (digest(effects), loads(effects))
    return Module(nodes, aliases)


def packages(module: str) -> list[str]:
    parts = module.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts) + 1)]


def edges(module: str, names: frozenset[str]) -> list[tuple[str, str]]:
    """The nodes ``names``, loaded in ``module``, lead to."""
    m, found = parse(module), []
    for ref in names:
        base, _, attr = ref.partition(".")
        if base in m.nodes:
            found.append((module, base))
        elif base in m.aliases:
            target, name = m.aliases[base]
            if not codegraph._is_ours(target):
                continue
            found.append((target, name) if name is not None else (target, attr or WHOLE))
    return found


def reach(roots: list[tuple[str, str]]) -> set[tuple[str, str]]:
    """Every node the ``roots`` (module, name) can run, with the import-time effects of every
    module and package on the way."""
    seen: set[tuple[str, str]] = set()
    todo = list(roots)
    while todo:
        module, name = todo.pop()
        if (module, name) in seen or not codegraph._is_ours(module):
            continue
        seen.add((module, name))
        todo += [(p, EFFECTS) for p in packages(module)]
        m = parse(module)
        if name == WHOLE:
            todo += [(module, n) for n in m.nodes]
        elif name in m.nodes:
            todo += edges(module, m.nodes[name][1])
        elif name in m.aliases:  # a name the module imported, read through it
            target, inner = m.aliases[name]
            todo.append((target, inner or WHOLE))
        elif codegraph._is_ours(f"{module}.{name}"):  # a submodule read as an attribute
            todo.append((f"{module}.{name}", WHOLE))
    return seen


def fingerprints(found: set[tuple[str, str]]) -> dict[str, str]:
    """{module:name: fingerprint} of the nodes ``reach`` found (whole-module marks left out:
    their nodes are there)."""
    return {f"{m}:{n}": parse(m).nodes[n][0] for m, n in sorted(found) if n in parse(m).nodes}


VERB_ENTRIES = ("add_arguments", "main", "rebuild")  # what the CLI and the audit call of a verb


def job_nodes(verb_module: str, *loaded_by_name: str) -> set[tuple[str, str]]:
    """The nodes a `python -m swm VERB` job can run: the CLI's parse and run, the verb's entry
    points, and the modules it loads by name whole."""
    roots = [("swm.cli", "parse"), ("swm.cli", "run")]
    roots += [(verb_module, e) for e in VERB_ENTRIES if e in parse(verb_module).nodes]
    roots += [(m, WHOLE) for m in loaded_by_name]
    return {(m, n) for m, n in reach(roots) if m not in codegraph.ENTRY_POINTS}
