"""Follow an artifact's provenance back to the episodes, checking every link on the way.

Each artifact's record names its inputs with their sha256 and the fingerprints of the code
that made it. ``Chain`` reads the records (through ``swm.provenance.read``, the one reader),
hashes each file at most once per run, and compares: an input whose bytes differ from the
recorded hash, a module whose definitions the job could run differ from the recorded ones, a record that is
missing or unreadable, a table or figure whose lineage no longer matches it, or a job whose
numeric packages (``swm.environment``) had other versions than this interpreter has is a
named stale link; a tree whose artifacts were made under two versions of one package says
so once more (``mixed``).
Nothing but the artifacts is read: no workflow state (``.snakemake/``), no logs.
"""

from __future__ import annotations

from pathlib import Path

from swm import codegraph, environment, provenance
from swm.errors import ArtifactError
from swm.io import read_json
from swm.results.lineage import SUFFIX, sidecar

FORMATS = tuple(provenance.READERS)  # the suffixes of files that carry provenance
LINEAGE_VERBS = ("table", "numbers", "compare", "claims", "figure")  # the verbs that write a lineage beside their --out
PAST = {"train": "trained", "generate": "generated", "split": "split"}


class Chain:
    """Every artifact reached so far, by path: its node (see ``node``), and the stale links."""

    def __init__(self) -> None:
        self.nodes: dict[str, dict] = {}
        self.stale: list[str] = []
        self._sha: dict[str, str | None] = {}
        self._code: dict[tuple[str, str], str | None] = {}

    def flag(self, message: str) -> None:
        if message not in self.stale:
            self.stale.append(message)

    def sha256(self, path: str) -> str | None:
        if path not in self._sha:
            self._sha[path] = provenance.sha256(path) if Path(path).is_file() else None
        return self._sha[path]

    def now(self, file: str, recorded: str) -> str | None:
        """What a recorded entry of a job's code is for the code as it is now."""
        if (file, recorded) not in self._code:
            self._code[file, recorded] = codegraph.recorded_now(file, recorded)
        return self._code[file, recorded]

    def walk(self, path: str, only: set[str] | None = None) -> dict:
        """The node of ``path`` and, recursively, of its inputs (``only`` those, if given)."""
        if path in self.nodes:
            return self.nodes[path]
        node = self.nodes[path] = {"path": path}
        try:
            record = provenance.read(path)
        except ArtifactError as err:
            node["error"] = str(err)
            self.flag(str(err))
            return node
        node.update({k: record.get(k) for k in ("verb", "args", "config", "environment", "git", "versions")})
        node["code"] = self.code(path, record)
        self.environment(path, record)
        node["inputs"] = self.inputs(path, record, only)
        node["outputs"] = siblings(path, record)
        node["details"] = details(record)
        if has_lineage(path, record):
            self.lineage(path)
        for item in node["inputs"]:
            if item["now"] is not None and Path(item["path"]).suffix in FORMATS:
                self.walk(item["path"])
        return node

    def code(self, path: str, record: dict) -> dict[str, dict]:
        out = {}
        for file, recorded in sorted(record.get("code", {}).items()):
            now = self.now(file, recorded)
            out[file] = {"recorded": recorded, "now": now}
            if now != recorded:
                state = "is missing" if now is None else "differs from the version that"
                self.flag(f"{file} {state} {PAST.get(record['verb'], 'built')} {path}")
        return out

    def environment(self, path: str, record: dict) -> None:
        recorded = record["environment"]
        now = {dist: environment.installed(dist) for dist in recorded}
        moved = environment.differences(recorded, {d: v for d, v in now.items() if v is not None})
        if moved:
            self.flag(
                f"{path} was {PAST.get(record['verb'], 'built')} under other versions than this environment has: {', '.join(moved)}"
            )

    def mixed(self) -> list[str]:
        """One line per package whose artifacts in this chain were made under more than one
        version: the versions, each with its count of artifacts and a first one."""
        made: dict[str, dict[str, list[str]]] = {}
        for path, node in self.nodes.items():
            for dist, version in (node.get("environment") or {}).items():
                made.setdefault(dist, {}).setdefault(version, []).append(path)
        return [
            f"the tree mixes environments: {dist} "
            + ", ".join(f"{v} ({len(paths)} artifacts, e.g. {paths[0]})" for v, paths in sorted(versions.items()))
            for dist, versions in sorted(made.items())
            if len(versions) > 1
        ]

    def inputs(self, path: str, record: dict, only: set[str] | None) -> list[dict]:
        out = []
        for inp, recorded in sorted(record.get("inputs", {}).items()):
            if only is not None and inp not in only:
                continue
            now = self.sha256(inp)
            out.append({"path": inp, "sha256": recorded, "now": now})
            if now is None:
                self.flag(f"{inp} is missing (an input of {path})")
            elif now != recorded:
                self.flag(f"{inp} changed since {path} was built")
        return out

    def lineage(self, path: str) -> dict | None:
        """The lineage beside a rendered artifact, checked against the artifact's bytes."""
        side = sidecar(path)
        if not Path(side).is_file():
            self.flag(f"{side} is missing (the lineage of {path})")
            return None
        try:
            found = read_json(side, required=("sha256", "numbers"))
        except ArtifactError as err:
            self.flag(str(err))
            return None
        if self.sha256(path) != found["sha256"]:
            self.flag(f"{path} changed since its lineage {side} was written")
        return found


def has_lineage(path: str, record: dict) -> bool:
    """Whether the job wrote a lineage beside ``path``: its --out of a lineage verb (a figure's
    PNG, written beside the PDF, has none)."""
    out = (record.get("args") or {}).get("out")
    return record["verb"] in LINEAGE_VERBS and out is not None and Path(out).resolve() == Path(path).resolve()


def siblings(path: str, record: dict) -> list[str]:
    """The other files the same job wrote (arguments naming files that are not inputs)."""
    inputs = set(record.get("inputs", {}))
    named = [v for v in (record.get("args") or {}).values() if isinstance(v, str)]
    return sorted({v for v in named if v != path and v not in inputs and Path(v).is_file()})


def details(record: dict) -> dict:
    """What the tree shows first about a step: for a checkpoint its model, training slice,
    seed and best epoch (from the curve the job wrote beside it); for episodes the streams
    they were generated from, with their seeds."""
    args, cfg = record.get("args") or {}, record.get("config") or {}
    if record["verb"] == "train":
        out = {
            "model": args.get("name"),
            "n": args.get("n"),
            "seed": args.get("seed"),
            "model config": cfg.get("model"),
            "training": cfg.get("training"),
        }
        curve = args.get("curve")
        if curve and Path(curve).is_file():
            try:
                out["best epoch"] = read_json(curve).get("best_epoch")
            except ArtifactError:
                pass
        if "train_episodes" in record:
            out["train episodes"] = len(record["train_episodes"])
        return out
    if record["verb"] == "generate":
        streams = "; ".join(
            f"{s.get('episodes')} {s.get('policy')} episodes of up to {s.get('max_steps')} steps, seed {s.get('seed')}"
            for s in cfg.get("streams", [])
        )
        return {"n": args.get("n"), "generation": streams}
    if record["verb"] == "split":
        return {k: args[k] for k in ("n", "seed") if k in args}
    return {}


ROOTS = ("data", "results", "tables", "figures", "reports")


def artifacts(root: Path = Path(".")) -> list[str]:
    """Every file of the generated tree that carries provenance (lineage sidecars are read
    with their artifact)."""
    found = []
    for top in ROOTS:
        for p in sorted((root / top).rglob("*")):
            if p.is_file() and p.suffix in FORMATS and not p.name.endswith(SUFFIX):
                found.append(str(p.relative_to(root)))
    return found
