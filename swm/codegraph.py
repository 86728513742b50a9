"""Which swm code a job can run, and a key of that code that ignores what cannot change a result.

Snakemake does not see the code a `python -m swm VERB` command runs, so the workflow asks this
module. The unit is a module's top-level definition, not its file: a body edit to a helper
reruns exactly the jobs that can call it.

A module's nodes are its top-level statements: a def or a class (its whole body) by its name,
an assignment by each name it binds, and its import-time effects (every other statement: a
call, an ``if``, a loop) as one node, ``EFFECTS``. A node's fingerprint hashes its syntax tree
without docstrings, so a comment, a docstring or layout changes no key. Its edges:

- a top-level name of its own module it loads: that node;
- a name bound by ``from swm.x import y``: node y of swm.x (the whole of module swm.x.y if y is
  one); ``m.attr`` where m is an imported swm module: node attr of m;
- an imported swm module used as an object (passed on, ``getattr`` on it): the whole module, as
  is a module loaded by name at run time (``import_by_name``; the workflow names those, from
  the same functions that load them), unless it is loaded for one attribute (a table's
  builder): then that attribute;
- an import statement it runs: the import-time effects of the imported modules.

Reaching any node of a module reaches the import-time effects of it and of its packages. A
local that shadows a top-level name costs an edge too many, never one too few.

A job's code is, per module it reaches, the names of its nodes with one digest of their
fingerprints (``job_code``): the rule's key hashes it and the job's provenance records it,
so the audit recomputes the same digest from the code as it is now. The key also names the
versions of the numeric packages imported at module level by the modules whose import-time
effects the job runs (``swm.environment.NUMERIC``: MuJoCo where it simulates, torch where it
trains or evaluates), readably, so that after an upgrade Snakemake reruns exactly the jobs whose
numbers can change and its reason shows both versions.
"""

from __future__ import annotations

import ast
import atexit
import hashlib
import importlib
import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

from swm import environment

ROOT = Path(__file__).resolve().parent.parent  # the tree that holds the swm package
PACKAGE = "swm"
ENTRY_POINTS = ("swm.cli", "swm.__main__", "swm.verbs")  # route to a verb; part of no job's code
WHOLE = "*"  # every node of a module
EFFECTS = "<import>"  # a module's import-time statements
VERB_ENTRIES = ("CONTRACT",)  # what the CLI and the audit take of a verb module (swm.verb)


def module_path(name: str) -> Path | None:
    base = ROOT.joinpath(*name.split("."))
    for candidate in (base / "__init__.py", base.with_suffix(".py")):
        if candidate.is_file():
            return candidate
    return None


def module_name(path: str) -> str:
    """``swm/eval/__init__.py`` -> ``swm.eval``: the module of a path inside the tree."""
    parts = Path(path).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def is_ours(name: str) -> bool:
    return name.split(".")[0] == PACKAGE and module_path(name) is not None


def relative(name: str) -> str:
    return module_path(name).relative_to(ROOT).as_posix()


def packages(module: str) -> list[str]:
    parts = module.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts) + 1)]


# ---------------------------------------------------------------- one module's nodes


@dataclass(frozen=True)
class Module:
    # name -> [fingerprint, the names it loads, the imports it runs as [base, [names]], lines]
    nodes: dict[str, list]
    aliases: dict[str, list]  # local name -> [base, attribute or None], from its import statements
    externals: list[str]  # top-level packages outside swm it imports at module level


def _strip_docstrings(tree: ast.AST) -> ast.AST:
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(getattr(body[0].value, "value", None), str):
                node.body = body[1:]
    return tree


def _digest(statements: list[ast.AST]) -> str:
    trees = [_strip_docstrings(ast.Module(body=[s], type_ignores=[])) for s in statements]
    return hashlib.sha256("".join(ast.dump(t, annotate_fields=False) for t in trees).encode()).hexdigest()


def _loads(statements: list[ast.AST]) -> list[str]:
    """The names the statements load, ``base.attr`` where a name is an attribute's base."""
    found = set()
    for statement in statements:
        bases = {id(a.value): a.attr for a in ast.walk(statement) if isinstance(a, ast.Attribute)}
        for n in ast.walk(statement):
            if isinstance(n, ast.Name):
                found.add(f"{n.id}.{bases[id(n)]}" if id(n) in bases else n.id)
    return sorted(found)


def _imports(statements: list[ast.AST], package: str) -> list[list]:
    """[base, [names]] of every import the statements run, relative ones resolved."""
    found = []
    for statement in statements:
        for n in ast.walk(statement):
            if isinstance(n, ast.Import):
                found += [[a.name, []] for a in n.names]
            elif isinstance(n, ast.ImportFrom):
                base = package.rsplit(".", n.level - 1)[0] if n.level else ""
                found.append([".".join(p for p in (base, n.module) if p), [a.name for a in n.names]])
    return found


def _bound(statement: ast.AST) -> list[str] | None:
    """The names an assignment binds, None where it stores into something (``a[k] = v``,
    ``a.b = v``: an import-time effect)."""
    targets = statement.targets if isinstance(statement, ast.Assign) else [statement.target]
    names = []
    for t in targets:
        for n in [t] if isinstance(t, ast.Name) else t.elts if isinstance(t, (ast.Tuple, ast.List)) else [None]:
            if not isinstance(n, ast.Name):
                return None
            names.append(n.id)
    return names


def _inert(statement: ast.AST) -> bool:
    """A docstring, or ``if __name__ == "__main__":``, which runs only as a script, not on import."""
    if isinstance(statement, ast.Expr):
        return isinstance(statement.value, ast.Constant)
    return isinstance(statement, ast.If) and ast.unparse(statement.test) in ("__name__ == '__main__'",)


def _node(statements: list[ast.AST], package: str) -> list:
    lines = sum(s.end_lineno - s.lineno + 1 for s in statements)
    return [_digest(statements), _loads(statements), _imports(statements, package), lines]


def _parsed(name: str, source: str, filename: str) -> dict:
    tree = ast.parse(source, filename)
    package = name if filename.endswith("__init__.py") else name.rpartition(".")[0]
    aliases = {}
    for n in ast.walk(tree):  # imports anywhere, function-level ones included
        if isinstance(n, ast.Import):
            for a in n.names:
                top = a.name.split(".")[0]
                aliases[a.asname or top] = [a.name if a.asname else top, None]
        elif isinstance(n, ast.ImportFrom):
            base = _imports([n], package)[0][0]
            aliases.update({a.asname or a.name: [base, a.name] for a in n.names})
    nodes, effects, imported = {}, [], []
    for statement in tree.body:
        if isinstance(statement, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            nodes[statement.name] = _node([statement], package)
        elif isinstance(statement, (ast.Assign, ast.AnnAssign)) and _bound(statement) is not None:
            for target in _bound(statement):
                nodes[target] = _node([statement], package)
        elif isinstance(statement, (ast.Import, ast.ImportFrom)):
            imported.append(statement)  # its effects are the imported module's, not this one's code
        elif not _inert(statement):
            effects.append(statement)
    runs = _imports(imported + effects, package)
    externals = {base.split(".")[0] for base, _ in runs} - {PACKAGE, ""}
    nodes[EFFECTS] = _node(effects, package)
    nodes[EFFECTS][2] = runs  # the imports it runs, not its code
    return {"nodes": nodes, "aliases": aliases, "externals": sorted(externals)}


# What parsing gives, by module name and source sha256. Parsing is most of what the workflow
# spends on code keys; with ``use_cache`` the facts outlive the process, so a run parses only
# what changed since the last. A digest names exactly one source: no entry can be stale.
_FACTS: dict[str, dict] = {}
FACTS_FORMAT = 3  # of the cache file: a file of another format (or none) is ignored


def _source_key(name: str, source: str) -> str:
    return f"{name} {hashlib.sha256(source.encode()).hexdigest()}"


def parse(name: str) -> Module:
    path = module_path(name)
    if path is None:
        raise ValueError(f"codegraph: no module {name} under {ROOT}")
    source = path.read_text()
    key = _source_key(name, source)
    if key not in _FACTS:
        _FACTS[key] = _parsed(name, source, str(path))
    return Module(**_FACTS[key])


class Modules(dict):
    """Each module of one walk, read once: name -> ``Module`` (None outside swm)."""

    def __missing__(self, name: str) -> Module | None:
        self[name] = parse(name) if is_ours(name) else None
        return self[name]


def use_cache(path: str | Path) -> None:
    """Read the facts of earlier runs from ``path`` (JSON) and write them back at exit,
    those of the tree's current sources only (a foreign, older or broken file is ignored)."""
    path = Path(path)
    try:
        earlier = json.loads(path.read_text())
    except (OSError, ValueError):
        earlier = None
    if isinstance(earlier, dict) and earlier.get("format") == FACTS_FORMAT and isinstance(earlier.get("facts"), dict):
        _FACTS.update(earlier["facts"])
    atexit.register(_write_cache, path)


def _write_cache(path: Path) -> None:
    current = {
        _source_key(module_name(p.relative_to(ROOT).as_posix()), p.read_text()) for p in (ROOT / PACKAGE).rglob("*.py")
    }
    kept = {key: facts for key, facts in sorted(_FACTS.items()) if key in current}
    text = json.dumps({"format": FACTS_FORMAT, "facts": kept}, separators=(",", ":"))
    if path.is_file() and path.read_text() == text:
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text)
    tmp.replace(path)  # atomic: a run that reads it meanwhile sees the old or the new file


# ---------------------------------------------------------------- what a job reaches


def _target(base: str, name: str | None) -> tuple[str, str]:
    """The node ``from base import name`` (or ``import base``, name None) binds."""
    if name is None or is_ours(f"{base}.{name}"):
        return (base if name is None else f"{base}.{name}"), WHOLE
    return base, name


def _edges(module: str, m: Module, node: list) -> list[tuple[str, str]]:
    found = []
    for ref in node[1]:
        base, _, attr = ref.partition(".")
        if base in m.nodes:
            found.append((module, base))
        elif base in m.aliases:
            target, name = _target(*m.aliases[base])
            found.append((target, attr) if name == WHOLE and attr else (target, name))
    for base, names in node[2]:
        found += [(p, EFFECTS) for p in packages(base)]
        found += [(f"{base}.{n}", EFFECTS) for n in names]  # a submodule's, where n is one
    return found


def reach(roots: list[tuple[str, str]], parsed: Modules) -> set[tuple[str, str]]:
    """Every (module, name) the ``roots`` can run, import-time effects included."""
    seen: set[tuple[str, str]] = set()
    todo = list(roots)
    while todo:
        name, node = todo.pop()
        m = parsed[name]
        if (name, node) in seen or m is None:
            continue
        seen.add((name, node))
        todo += [(p, EFFECTS) for p in packages(name)]
        if node == WHOLE:  # its definitions, and what it imported, which an attribute can read
            todo += [(name, n) for n in m.nodes] + [_target(*alias) for alias in m.aliases.values()]
        elif node in m.nodes:
            todo += _edges(name, m, m.nodes[node])
        elif node in m.aliases:  # a name the module imported, read through it
            todo.append(_target(*m.aliases[node]))
        elif is_ours(f"{name}.{node}"):  # a submodule read as an attribute
            todo.append((f"{name}.{node}", WHOLE))
    return {(m, n) for m, n in seen if n != WHOLE and n in parsed[m].nodes}


def job_nodes(
    verb_modules: Iterable[str], loaded_by_name: Iterable[str] = (), parsed: Modules | None = None
) -> set[tuple[str, str]]:
    """The nodes a job of `python -m swm VERB` invocations can run from the CLI's parse and run, each
    verb's entry points and what they load by name; the entry points' own nodes left out."""
    parsed = Modules() if parsed is None else parsed
    roots = [("swm.cli", "parse"), ("swm.cli", "run")]
    roots += [(m, e) for m in verb_modules for e in VERB_ENTRIES if e in parsed[m].nodes]
    roots += [loaded_root(m) for m in loaded_by_name]
    return {(m, n) for m, n in reach(roots, parsed) if m not in ENTRY_POINTS}


def loaded_root(name: str) -> tuple[str, str]:
    """(module, attribute) of what a job loads by name: ``module:attribute`` (``import_by_name``
    with an attribute), or a module, whole (``WHOLE``)."""
    module, _, attribute = name.partition(":")
    return module, attribute or WHOLE


def digest(module: str, names: list[str], parsed: Modules | None = None) -> str:
    """``DIGEST name name ...`` as a job's code records them: one digest of the nodes' fingerprints (a
    name no longer defined counts as empty), then the names (``*`` alone: every node it has)."""
    found = (Modules() if parsed is None else parsed)[module]
    nodes = found.nodes if found else {}
    listed = sorted(nodes) if names == [WHOLE] else sorted(names)
    text = "".join(f"{n} {nodes[n][0] if n in nodes else ''}\n" for n in listed)
    return " ".join([hashlib.sha256(text.encode()).hexdigest(), *sorted(names)])


def job_code(verb_modules: Iterable[str], loaded_by_name: Iterable[str] = ()) -> dict[str, str]:
    """{path inside the tree: ``digest`` of the nodes of that module the job can run}; a
    module loaded by name counts whole, so that a definition added to it is a change too."""
    loaded_by_name = list(loaded_by_name)
    whole = [module for module, attribute in map(loaded_root, loaded_by_name) if attribute == WHOLE]
    by_module: dict[str, list[str]] = {m: [WHOLE] for m in whole}
    parsed = Modules()
    for module, name in job_nodes(verb_modules, loaded_by_name, parsed):
        if module not in whole:
            by_module.setdefault(module, []).append(name)
    return {relative(m): digest(m, names, parsed) for m, names in sorted(by_module.items())}


def recorded_now(path: str, recorded: str) -> str | None:
    """What ``recorded`` (one entry of a job's code) is for the code as it is now; None if the
    module is gone."""
    module = module_name(path)
    return digest(module, recorded.split()[1:]) if is_ours(module) else None


def job_environment(code: dict[str, str]) -> dict[str, str]:
    """{distribution: version} of the numeric packages that the modules of a job's ``code``
    import at module level (swm.environment): it runs the import-time effects of each."""
    modules = [module_name(p) for p in code]
    return environment.of_imports(frozenset().union(*(parse(m).externals for m in modules)))


def key(code: dict[str, str], env: dict[str, str]) -> str:
    """What a rule carries as its code param: one digest of a job's code, then the versions of
    its numeric packages as words (``mujoco==4.0.1 numpy==2.4.6``), which Snakemake's rerun
    reason quotes before and now."""
    text = "".join(f"{path} {entry}\n" for path, entry in sorted(code.items()))
    return " ".join([hashlib.sha256(text.encode()).hexdigest(), environment.describe(env)]).strip()


def job_key(verb_modules: Iterable[str], loaded_by_name: Iterable[str] = ()) -> str:
    """The code key of a job: what its rule carries as a param and, for one verb, what its
    provenance reproduces."""
    code = job_code(verb_modules, loaded_by_name)
    return key(code, job_environment(code))


LOADED_BY_NAME: set[str] = set()  # what import_by_name was asked for since the CLI started this run


def import_by_name(name: str, attribute: str | None = None):
    """Import an swm module named at run time (and give its ``attribute``, if named), and note
    it: provenance records it with what the verb can run, as the workflow's key includes it. A
    module is noted whole; an attribute as ``module:attribute``, which holds only what it reaches."""
    module = importlib.import_module(name)
    if attribute is None:
        LOADED_BY_NAME.add(name)
        return module
    LOADED_BY_NAME.add(f"{name}:{attribute}")
    return getattr(module, attribute)
