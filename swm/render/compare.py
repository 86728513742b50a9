"""Verb `compare`: the paper's reported numbers beside ours, cell by cell.

`python -m swm compare --paper workflow/reference/paper.yaml --out tables/comparison.tex
--config '{"seeds": [...]}' METRIC_FILES...` writes one LaTeX table per paper table. Ours is the mean ± sample std over the seeds the paper used for that table
("all": the config's seeds). For L2 fields a second column repeats ours under the released
code's unwrapped-yaw convention, the likeliest source of the gap. Cells we did not run
(e.g. in the smoke DAG) show "--": the comparison never fills a gap.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from swm.errors import ArtifactError
from swm.render import verb
from swm.render.latex import fixed, mean_std, pm, provenance_header, row, table, tabular
from swm.render.load import Metrics, load

UNWRAPPED = {f"l2.{k}": f"l2_unwrapped_yaw.{k}" for k in ("overall", "changed", "mover")}


def read_paper(path: str) -> list[dict]:
    try:
        groups = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as err:
        raise ArtifactError(f"{path}: not a readable paper-numbers file ({err})") from None
    for i, group in enumerate(groups if isinstance(groups, list) else [None]):
        if not isinstance(group, dict) or not {"table", "seeds", "rows"} <= set(group):
            raise ArtifactError(f"{path}: entry {i} needs keys table, seeds, rows")
    return groups


def ours(m: Metrics, group: dict, model: str, n: int, field: str, seeds: list[int]) -> list[float] | None:
    """Our values over ``seeds`` (of the group's metric kind, at its horizon for rollout), or
    None when any of them was not run."""
    records = {r.seed: r for r in m.records.get((group.get("kind", "onestep"), model, n), [])}
    if not all(s in records for s in seeds):
        return None
    if "horizon" not in group:
        return [float(records[s].get(field)) for s in seeds]
    values = [records[s].get(field)[records[s].get("horizon").index(group["horizon"])] for s in seeds]
    return None if None in values else [float(v) for v in values]


def data_phrase(group: dict) -> str:
    if group.get("kind") == "rollout":
        return f"held-out trajectories, horizon {group['horizon']}"
    return "test split, hard subset"


def comparisons(m: Metrics, groups: list[dict], all_seeds: list[int]):
    """Rows of (table, seeds, label, N, paper value, our values, our unwrapped values, note, data)."""
    for group in groups:
        seeds = all_seeds if group["seeds"] == "all" else group["seeds"]
        for spec in group["rows"]:
            for n, paper in sorted(spec["values"].items()):
                mine = ours(m, group, spec["model"], int(n), spec["field"], seeds)
                unwrapped = spec["field"] in UNWRAPPED and mine is not None
                alt = ours(m, group, spec["model"], int(n), UNWRAPPED[spec["field"]], seeds) if unwrapped else None
                yield (group["table"], seeds, spec["label"], int(n), float(paper), mine, alt, group.get("note"),
                       data_phrase(group))


def latex(rows: list[tuple], prov: dict) -> str:
    out, by_table = [provenance_header(prov)], {}
    for r in rows:
        by_table.setdefault(r[0], []).append(r)
    for name, items in by_table.items():
        seeds, note, data = items[0][1], items[0][7], items[0][8]
        body = [
            row(
                [
                    label,
                    str(n),
                    fixed(paper),
                    f"${pm(mine)}$" if mine else "--",
                    f"${pm(alt)}$" if alt else "--",
                    fixed(mean_std(mine)[0] - paper) if mine else "--",
                ]
            )
            for _, _, label, n, paper, mine, alt, _, _ in items
        ]
        head = [row(["quantity", "$N$", "paper", "ours", "ours, yaw unwrapped", "ours $-$ paper"])]
        caption = (
            f"{name}: the paper's value beside ours ("
            + (f"mean $\\pm$ sample std over seeds {', '.join(map(str, seeds))}" if len(seeds) > 1 else f"seed {seeds[0]}")
            + f", {data}; yaw error wrapped, and for $L_2$ also unwrapped as in the released code)"
            + (f"; {note}." if note else ".")
        )
        label = "tab:compare-" + "".join(c for c in name.split(" (")[0].lower() if c.isalnum())
        out.append(table(tabular("@{}lccccc@{}", head, body), caption, label, size="\\scriptsize"))
    return "\n".join(out)


def add_arguments(parser) -> None:
    verb.add_arguments(
        parser,
        metrics="one-step metric JSON files",
        paper="YAML of the paper's reported numbers",
        out="LaTeX file to write",
        config='JSON: {"seeds": [...]} the seeds "all" means',
    )


def main(job) -> None:
    paths, prov = verb.inputs(job, job.args.paper)
    rows = list(comparisons(load(paths, context="compare"), read_paper(job.args.paper), job.config["seeds"]))
    missing = sum(r[5] is None for r in rows)
    verb.write(job, latex(rows, prov), f"{len(rows)} cells, {missing} not run")
