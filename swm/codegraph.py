"""Which swm source a job runs, and a key of that source that ignores what cannot change a result.

Snakemake does not see the modules a `python -m swm VERB` command imports, so the workflow
asks this module: the verb's module, every swm module reachable from it through static
imports (function-level ones included), and their packages. Modules a verb loads by name
at run time (a model family) are named by the caller, from the same function that loads
them (``swm.models.family_module``).

A module's fingerprint hashes its syntax tree without docstrings, comments or layout, so
a touch, a fresh clone, a comment or a docstring edit leaves every key as it was, and a
code edit changes the keys of exactly the jobs that import that module. Provenance
records the same fingerprints.

A job's key also names the versions of the numeric packages its modules import
(``swm.environment.NUMERIC``: MuJoCo where it simulates, torch where it trains or evaluates,
numpy and scipy where they compute), readably, so that after an upgrade Snakemake reruns
exactly the jobs whose numbers can change and its reason shows both versions.
"""

from __future__ import annotations

import ast
import atexit
import functools
import hashlib
import importlib
import json
import os
from pathlib import Path

from swm import environment

ROOT = Path(__file__).resolve().parent.parent  # the tree that holds the swm package
PACKAGE = "swm"
ENTRY_POINTS = ("swm.cli", "swm.__main__", "swm.verbs")  # route to a verb; part of no job's code


def module_path(name: str) -> Path | None:
    base = ROOT.joinpath(*name.split("."))
    for candidate in (base / "__init__.py", base.with_suffix(".py")):
        if candidate.is_file():
            return candidate
    return None


def _is_ours(name: str) -> bool:
    return name.split(".")[0] == PACKAGE and module_path(name) is not None


def imports(name: str) -> frozenset[str]:
    """The swm modules ``name`` imports anywhere in its source (``from a import b`` may name a module b)."""
    path = module_path(name)
    if path is None:
        raise ValueError(f"codegraph: no module {name} under {ROOT}")
    return _imports(name, path.read_text(), str(path), ROOT)


@functools.lru_cache(maxsize=None)
def _imports(name: str, source: str, filename: str, root: Path) -> frozenset[str]:
    """Cached by content (and tree): the workflow asks for the closures of some twenty jobs'
    modules at parse time, which share most of their modules."""
    package = name if filename.endswith("__init__.py") else name.rpartition(".")[0]
    found: set[str] = set()
    for level, module, names, _ in _facts(source, filename)[0]:
        base = package.rsplit(".", level - 1)[0] if level else ""
        target = ".".join(p for p in (base, module) if p)
        found.add(target)
        found.update(f"{target}.{alias}" for alias in names)
    return frozenset(m for m in found if _is_ours(m))


def external_imports(name: str) -> frozenset[str]:
    """The top-level names of the packages outside swm that ``name`` imports at module level.

    A job's environment counts these only: the function-level imports of numeric packages in
    swm are lazy ones that compute nothing unless the job loaded the package itself
    (``swm.state`` takes the tensors of a job that imported torch; ``swm.provenance`` reads a
    checkpoint's record), and counting them would key data generation and every table on torch.
    """
    path = module_path(name)
    statements = _facts(path.read_text(), str(path))[0]
    tops = (module.split(".")[0] for level, module, _, top in statements if level == 0 and top)
    return frozenset(t for t in tops if t != PACKAGE)


def closure(*modules: str) -> list[str]:
    """``modules``, everything they import from swm, and the packages of all of them, sorted."""
    seen: set[str] = set()
    todo = list(modules)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        if not _is_ours(name):
            raise ValueError(f"codegraph: no module {name} under {ROOT}")
        seen.add(name)
        parts = name.split(".")
        todo.extend(".".join(parts[:i]) for i in range(1, len(parts)))
        todo.extend(imports(name))
    return sorted(seen)


def relative(name: str) -> str:
    return module_path(name).relative_to(ROOT).as_posix()


def _strip_docstrings(tree: ast.AST) -> ast.AST:
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                if isinstance(body[0].value.value, str):
                    node.body = body[1:]
    return tree


def fingerprint(path: Path) -> str:
    """sha256 of the module's syntax tree with docstrings dropped (comments and layout never reach it)."""
    return _facts(Path(path).read_text(), str(path))[1]


# What parsing a source gives, by the source's sha256: its import statements as (level,
# module, names, whether at module level) and its fingerprint. Parsing is most of what the
# workflow spends on code keys (some sixty modules); with ``use_cache`` the facts outlive the process, so a run
# parses only what changed since the last. A digest names exactly one source: no entry
# can be stale.
_FACTS: dict[str, list] = {}


def _facts(source: str, filename: str) -> list:
    digest = hashlib.sha256(source.encode()).hexdigest()
    if digest not in _FACTS:
        tree = ast.parse(source, filename)
        in_functions = {
            id(inner)
            for node in ast.walk(tree)
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            for inner in ast.walk(node)
        }
        statements = []
        for node in ast.walk(tree):
            top = id(node) not in in_functions
            if isinstance(node, ast.Import):
                statements += [[0, alias.name, [], top] for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                statements.append([node.level, node.module, [alias.name for alias in node.names], top])
        tree = _strip_docstrings(tree)
        _FACTS[digest] = [statements, hashlib.sha256(ast.dump(tree, annotate_fields=False).encode()).hexdigest()]
    return _FACTS[digest]


FACTS_FORMAT = 2  # of the cache file: a file of another format (or none) is ignored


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
    current = {hashlib.sha256(p.read_text().encode()).hexdigest() for p in (ROOT / PACKAGE).rglob("*.py")}
    kept = {digest: facts for digest, facts in sorted(_FACTS.items()) if digest in current}
    text = json.dumps({"format": FACTS_FORMAT, "facts": kept}, separators=(",", ":"))
    if path.is_file() and path.read_text() == text:
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text)
    tmp.replace(path)  # atomic: a run that reads it meanwhile sees the old or the new file


def fingerprints(modules: list[str]) -> dict[str, str]:
    """{path inside the tree: fingerprint} of the closure of ``modules``."""
    return {relative(m): fingerprint(module_path(m)) for m in closure(*modules)}


def key(code: dict[str, str], env: dict[str, str]) -> str:
    """What a rule carries as its code param: one digest of a {path: fingerprint} map, then
    the versions of its numeric packages as words (``mujoco==4.0.1 numpy==2.4.6``), which
    Snakemake's rerun reason quotes before and now."""
    text = "".join(f"{path} {digest}\n" for path, digest in sorted(code.items()))
    return " ".join([hashlib.sha256(text.encode()).hexdigest(), environment.describe(env)]).strip()


def job_modules(verb_module: str, *loaded_by_name: str) -> list[str]:
    """Every swm module a `python -m swm VERB` job runs: what the CLI itself imports (the
    provenance writer), the verb's module and the modules it loads by name, with all they
    import; the entry points left out."""
    return [m for m in closure(ENTRY_POINTS[0], verb_module, *loaded_by_name) if m not in ENTRY_POINTS]


def job_environment(modules: list[str]) -> dict[str, str]:
    """{distribution: version} of the numeric packages ``modules`` import (swm.environment)."""
    return environment.of_imports(frozenset().union(*(external_imports(m) for m in modules)))


def job_key(verb_module: str, *loaded_by_name: str) -> str:
    """The code key of a job: what its rule carries as a param and its provenance reproduces."""
    modules = job_modules(verb_module, *loaded_by_name)
    return key(fingerprints(modules), job_environment(modules))


LOADED_BY_NAME: set[str] = set()  # what import_by_name was asked for since the CLI started this run


def import_by_name(name: str):
    """Import an swm module named at run time, and note it: provenance records it with the
    static graph of the verb, as the workflow's key includes it."""
    module = importlib.import_module(name)
    LOADED_BY_NAME.add(name)
    return module
