"""Verb `claims-diff`: the verdicts and numbers of two builds side by side, and what differs between them.

`python -m swm claims-diff A/results/claims.json B/results/claims.json [--json]`

Each build is the tree its claims file lies in (``TREE/results/claims.json``). Claims whose
verdict flips come first, then those whose numbers moved under the same verdict; each names
how many of the metric files it read (``tables/claims.tex``'s lineage) differ in content
between the builds. Then what differs between the builds as a whole, from the provenance of
every artifact upstream of the claims, matched by path: the study's seeds and object counts,
the versions of the numeric packages the jobs ran under (``environment``; where a build is
older than that field, the numeric packages of ``versions``), config slices (by key) and code files, and the artifacts only
one build has. It is what to run after any change: which verdicts did it move, and why.

A build from before the equivalence policy names its verdicts as that policy did ("holds",
"holds in direction only", "inconclusive", "does not hold": ``swm.results.verdicts.EARLIER``). They are read
as they are, not renamed: the earlier policy judged otherwise, so "holds" and "reproduced" are
different verdicts, and such a claim is a flip, shown as "holds (earlier policy) -> reproduced".
The JSON keeps the names as each file has them, and says each build's policy.
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

from swm import environment, provenance
from swm.audit import outputs_diff
from swm.errors import ArtifactError, PipelineError
from swm.results.verdicts import EARLIER
from swm.results.lineage import sidecar
from swm.verb import Argument, Contract

CLAIMS_TABLE = "tables/claims.tex"


def named(verdict: str | None) -> str | None:
    """A verdict as the text shows it: the earlier policy's marked so."""
    return f"{verdict} (earlier policy)" if verdict in EARLIER else verdict


ARGUMENTS = (
    Argument("a", type=Path, help="the first build's results/claims.json"),
    Argument("b", type=Path, help="the second build's results/claims.json"),
    Argument("--json", action="store_true", help="the comparison as one JSON document"),
)


class Build:
    """One build's claims, the metric files each claim read, and the records upstream of them."""

    def __init__(self, claims_file: Path) -> None:
        self.tree = claims_file.resolve().parent.parent
        try:
            found = json.loads(claims_file.read_text())
            self.claims = {c["id"]: c for c in found["claims"]}
            self.record = found["provenance"]
        except (OSError, ValueError, KeyError, TypeError) as err:
            raise ArtifactError(f"{claims_file}: not a claims file of a build ({err})") from None
        self.reads = self._reads()
        self.records = self._upstream()
        self.policy = "earlier" if any(c.get("verdict") in EARLIER for c in self.claims.values()) else "current"

    def _reads(self) -> dict[str, set[str]]:
        side = self.tree / sidecar(CLAIMS_TABLE)
        if not side.is_file():
            return {}
        numbers = json.loads(side.read_text())["numbers"]
        out: dict[str, set[str]] = {}
        for name, entry in numbers.items():
            out.setdefault(name.split(" | ")[0], set()).update(r["file"] for r in entry.get("reads", []))
        return out

    def _upstream(self) -> dict[str, dict]:
        """{path: record} of every artifact the claims file was made from, back to the episodes."""
        records: dict[str, dict] = {}
        todo = list(self.record.get("inputs", {}))
        while todo:
            path = todo.pop()
            if path in records or Path(path).suffix not in provenance.READERS:
                continue
            try:
                records[path] = provenance.read(self.tree / path, fields=("verb", "inputs"))
            except ArtifactError:
                records[path] = {}
                continue
            todo.extend(records[path]["inputs"])
        return records

    def content(self, path: str) -> str | None:
        """A metric file without its provenance, for comparing two builds' numbers."""
        try:
            return outputs_diff.json_object(self.tree / path)
        except (OSError, ValueError):
            return None


def environments(ra: dict, rb: dict) -> tuple[dict[str, str], dict[str, str]]:
    """The two records' keyed versions; where one is older than that field, both records'
    versions of the numeric packages that both recorded."""
    if "environment" in ra and "environment" in rb:
        return ra["environment"], rb["environment"]
    va, vb = ra.get("versions") or {}, rb.get("versions") or {}
    both = set(environment.DISTRIBUTIONS) & set(va) & set(vb)
    return {d: va[d] for d in both}, {d: vb[d] for d in both}


def flat(value, prefix: str = "") -> dict[str, object]:
    if isinstance(value, dict):
        return {k: v for key, item in value.items() for k, v in flat(item, f"{prefix}{key}.").items()}
    return {prefix.rstrip("."): value}


def build_differences(a: Build, b: Build) -> dict:
    shared = sorted(set(a.records) & set(b.records))
    versions: Counter = Counter()
    config: Counter = Counter()
    code: Counter = Counter()
    for path in shared:
        ra, rb = a.records[path], b.records[path]
        for line in environment.differences(*environments(ra, rb)):
            versions[line] += 1
        fa, fb = flat(ra.get("config") or {}), flat(rb.get("config") or {})
        for key in sorted(set(fa) | set(fb)):
            if fa.get(key) != fb.get(key):
                config[f"{ra.get('verb')} {key}"] += 1
        ca, cb = ra.get("code") or {}, rb.get("code") or {}
        for file in sorted(set(ca) | set(cb)):
            if ca.get(file) != cb.get(file):
                code[file] += 1
    study_a, study_b = a.record.get("config") or {}, b.record.get("config") or {}
    return {
        "study": {
            k: [study_a.get(k), study_b.get(k)] for k in ("seeds", "objects") if study_a.get(k) != study_b.get(k)
        },
        "versions": dict(versions),
        "config": dict(config),
        "code": dict(code),
        "only_in_a": sorted(set(a.records) - set(b.records)),
        "only_in_b": sorted(set(b.records) - set(a.records)),
        "compared": len(shared),
    }


def compare(a: Build, b: Build) -> dict:
    rows = []
    for cid in sorted(set(a.claims) | set(b.claims)):
        ca, cb = a.claims.get(cid), b.claims.get(cid)
        files = sorted(a.reads.get(cid, set()) | b.reads.get(cid, set()))
        moved = [f for f in files if a.content(f) != b.content(f)]
        rows.append(
            {
                "id": cid,
                "claim": (ca or cb)["claim"],
                "verdict": [ca and ca["verdict"], cb and cb["verdict"]],
                "ours": [ca and ca["ours"], cb and cb["ours"]],
                "inputs_read": len(files),
                "inputs_differing": moved,
            }
        )
    counts = [dict(Counter(c["verdict"] for c in build.claims.values())) for build in (a, b)]
    return {
        "a": str(a.tree),
        "b": str(b.tree),
        "policy": [a.policy, b.policy],
        "counts": counts,
        "claims": rows,
        "builds": build_differences(a, b),
    }


def top(counter: dict, limit: int = 8) -> str:
    items = sorted(counter.items(), key=lambda kv: (-kv[1], kv[0]))
    shown = ", ".join(f"{k} (in {n} artifacts)" for k, n in items[:limit])
    return shown + (f", and {len(items) - limit} more" if len(items) > limit else "")


def text(report: dict) -> str:
    def counts(c: dict) -> str:
        return ", ".join(f"{n} {named(v)}" for v, n in sorted(c.items()))

    out = [f"A: {report['a']}  ({counts(report['counts'][0])})", f"B: {report['b']}  ({counts(report['counts'][1])})"]
    policy = report.get("policy", ["current", "current"])
    if policy[0] != policy[1]:
        earlier_, current = ("A", "B") if policy[0] == "earlier" else ("B", "A")
        out.append(
            f"{earlier_} was judged under the earlier verdict policy, {current} under the current one "
            "(docs/claims.md): their verdicts differ by policy as well as by build."
        )
    flips = [r for r in report["claims"] if r["verdict"][0] != r["verdict"][1]]
    moved = [r for r in report["claims"] if r["verdict"][0] == r["verdict"][1] and r["ours"][0] != r["ours"][1]]

    def line(r: dict) -> str:
        inputs = f"{len(r['inputs_differing'])} of {r['inputs_read']} metric files differ"
        if r["inputs_differing"]:
            inputs += f", e.g. {r['inputs_differing'][0]}"
        return f"  {r['id']} {r['claim']}\n      ours: {r['ours'][0]}  ->  {r['ours'][1]}   [{inputs}]"

    out.append(f"\n{len(flips)} verdicts differ:")
    out += [f"{line(r)}\n      verdict: {named(r['verdict'][0])} -> {named(r['verdict'][1])}" for r in flips]
    out.append(f"\n{len(moved)} claims keep their verdict with other numbers:")
    out += [f"{line(r)}  ({named(r['verdict'][0])})" for r in moved]
    same = len(report["claims"]) - len(flips) - len(moved)
    out.append(f"\n{same} claims the same in both.")
    d = report["builds"]
    out.append(f"\nWhat differs between the builds ({d['compared']} artifacts upstream of the claims in both):")
    if d["study"]:
        out.append("  study: " + "; ".join(f"{k} {v[0]} -> {v[1]}" for k, v in d["study"].items()))
    out.append(f"  package versions: {top(d['versions']) or 'none'}")
    out.append(f"  config: {top(d['config']) or 'none'}")
    out.append(f"  code: {top(d['code']) or 'none'}")
    for side in ("a", "b"):
        only = d[f"only_in_{side}"]
        if only:
            out.append(f"  only in {side.upper()}: {len(only)} artifacts, e.g. {only[0]}")
    return "\n".join(out)


def main(job) -> None:
    args = job.args
    for path in (args.a, args.b):
        if not path.is_file():
            raise PipelineError(f"{path}: file not found (give each build's results/claims.json)")
    report = compare(Build(args.a), Build(args.b))
    print(json.dumps(report, indent=1, sort_keys=True) if args.json else text(report))


CONTRACT = Contract(ARGUMENTS, main)
