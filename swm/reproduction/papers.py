"""The paper's own numbers (``workflow/reference/paper.yaml``) as metric records, so that the
claims' checks run on the paper's tables exactly as on our metrics: a check that fails on the
paper's own numbers reads the claim wrong, unless the ledger says the paper disagrees with itself.

A claim over every seed takes a table's per-seed values where the paper prints them and its
mean over seeds otherwise; a claim of seed 0 the seed-0 tables; a number printed under one
protocol only serves the other too, as the paper's text does. A planning rate becomes that many
successes of its episodes. The paper's numbers stand for our variants that follow the released
code's definitions too (yaw unwrapped, the ``_authors`` conditions).
"""

from __future__ import annotations

from swm.reproduction.compare import kind as kind_of
from swm.results.lineage import Lineage
from swm.results.load import Metrics, Record

EPISODES = 20  # the paper's episodes per planning condition and seed (Table IV, App. G)
AUTHORS = "_authors"  # a planning condition under the released code's layout and action streams


def rows(groups: list[dict]) -> list[dict]:
    """Every field row of the paper as (kind, model, n, field, seeds, value, where, extra)."""
    found = []
    for group in groups:
        for spec in group["rows"]:
            if "macro" in spec:
                continue  # a number derived from several cells: the claims derive it themselves
            seeds = spec.get("seeds", group["seeds"])
            for n, value in spec["values"].items():
                found.append(
                    {
                        "kind": kind_of(group),
                        "model": spec["model"],
                        "n": int(n),
                        "field": spec["field"],
                        "seeds": seeds,
                        "value": float(value),
                        "where": f"paper.yaml: {group['table']}, {spec['label']}",
                        "horizon": group.get("horizon"),
                        "episodes": spec.get("episodes", EPISODES),
                    }
                )
    return found


def chosen(found: list[dict], seed_zero: bool) -> tuple[list[tuple[int, dict]], dict | None]:
    """(per-seed (seed, row)s, the mean row) of one (kind, model, N, field); one of them is empty."""
    per_seed = [(r["seeds"][0], r) for r in found if r["seeds"] != "all" and len(r["seeds"]) == 1]
    mean = next((r for r in found if r["seeds"] == "all"), None)
    if seed_zero:
        zero = [(s, r) for s, r in per_seed if s == 0]
        return (zero, None) if zero else ([], mean)
    if len({s for s, _ in per_seed}) > 1:
        return per_seed, None
    return ([], mean) if mean else ([(s, r) for s, r in per_seed if s == 0], None)


def paper_metrics(groups: list[dict], seed_zero: bool, ablation: dict[str, float] | None = None) -> Metrics:
    """The paper's numbers as Metrics under one protocol (seed 0, or every seed). A field the
    paper prints only as a mean over seeds takes that mean at every seed another field of the
    same (kind, model, N) is printed per seed at (the mean of the records is the paper's)."""
    by_key: dict[tuple, list[dict]] = {}
    for r in rows(groups):
        by_key.setdefault((r["kind"], r["model"], r["n"], r["field"]), []).append(r)
    per_seed: dict[tuple, dict[int, list[dict]]] = {}
    means: dict[tuple, list[dict]] = {}
    for (kind, model, n, _), found in by_key.items():
        seeded, mean = chosen(found, seed_zero)
        for seed, r in seeded:
            per_seed.setdefault((kind, model, n), {}).setdefault(seed, []).append(r)
        if mean:
            means.setdefault((kind, model, n), []).append(mean)
    data: dict[tuple, dict] = {}
    for key in sorted({*per_seed, *means}, key=str):
        kind, model, n = key
        for seed in sorted(per_seed.get(key, {0: []})):
            found = per_seed.get(key, {}).get(seed, []) + means.get(key, [])
            record = {"kind": kind, "model": model, "n": n, "seed": seed, "where": found[0]["where"]}
            for r in found:
                fill(record, r, ablation or {})
            data[(kind, model, n, seed)] = record
    for (kind, model, n, seed), record in list(data.items()):
        if kind == "planning":
            data.setdefault((kind, f"{model}{AUTHORS}", n, seed), {**record, "model": f"{model}{AUTHORS}"})
        if "l2" in record:
            record.setdefault("l2_unwrapped_yaw", record["l2"])
    lineage, records = Lineage(), {}
    for (kind, model, n, _), record in sorted(data.items(), key=lambda item: item[0][3]):
        records.setdefault((kind, model, n), []).append(Record(record["where"], record, lineage))
    return Metrics(records, "the paper's numbers", lineage=lineage)


def fill(record: dict, r: dict, ablation: dict[str, float]) -> None:
    """One printed number into its record (a rollout value as a curve of one horizon)."""
    place(record, r["field"], [r["value"]] if r["horizon"] else r["value"])
    if r["horizon"]:
        record["horizon"] = [r["horizon"]]
    if r["kind"] == "planning" and r["field"] == "success":
        hits = round(r["value"] * r["episodes"])
        record["episodes"] = r["episodes"]
        record["per_episode"] = {"success": [True] * hits + [False] * (r["episodes"] - hits)}
    if r["model"] in ablation:
        record["model_config"] = {"lambda_s": ablation[r["model"]]}


def place(record: dict, dotted: str, value) -> None:
    *parents, leaf = dotted.split(".")
    for part in parents:
        record = record.setdefault(part, {})
    record[leaf] = value
