"""Read metric JSON files once and index them by (kind, model, N, seed); ``take`` remembers
the records it handed out, so a caption can say which seeds and split its numbers use.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from swm.errors import ArtifactError, PipelineError
from swm.eval.kinds import metric_kinds
from swm.io import read_json
from swm.plan.perseed import per_training_seed
from swm.plan.stats import FIELDS as PLAN_FIELDS
from swm.results.lineage import Lineage

# Fields each kind must carry besides "kind": the metric kinds declare theirs (swm.eval.kinds).
REQUIRED = {
    **{kind: tuple(metric["fields"]) for kind, metric in metric_kinds().items()},
    # "model" is the planning condition (oracle, scripted, random, or a model condition)
    "planning": ("model", "n", "seed", "condition", "episodes", "layout_seeds", *PLAN_FIELDS, "per_episode"),
    "plantime": ("model", "n", "seed", "seconds_per_step", "threads", "steps"),
}


@dataclass(frozen=True)
class Record:
    path: str
    data: dict
    lineage: Lineage | None = field(default=None, compare=False, repr=False)  # notes the fields handed out

    @property
    def seed(self) -> int:
        return self.data["seed"]

    def get(self, dotted: str, note: bool = True):
        """A nested field such as ``l2.overall`` or ``scenes.0.truth``, noted in the lineage
        unless the caller notes the part it uses; fail naming the file if it is absent."""
        value = self.data
        for part in dotted.split("."):
            if isinstance(value, list) and part.isdigit() and int(part) < len(value):
                value = value[int(part)]
            elif isinstance(value, dict) and part in value:
                value = value[part]
            else:
                raise ArtifactError(f"{self.path}: missing field '{dotted}'")
        if note:
            self.note(dotted, value)
        return value

    def note(self, field: str, value) -> None:
        if self.lineage is not None:
            self.lineage.note(self.path, field, self.seed, value)


@dataclass
class Metrics:
    records: dict[tuple, list[Record]]
    context: str = ""
    used: list[Record] = field(default_factory=list)
    lineage: Lineage = field(default_factory=Lineage)  # what each rendered number read
    views: dict = field(default_factory=dict, repr=False, compare=False)  # per-seed views, built once (checks.at_seed)

    def of_seeds(self, seeds: list[int], lineage: Lineage | None = None) -> Metrics:
        """The same records, only those of ``seeds``; noting their reads in ``lineage`` if given."""
        lineage = self.lineage if lineage is None else lineage
        kept = {
            key: [replace(r, lineage=lineage) for r in found if r.seed in seeds] for key, found in self.records.items()
        }
        return Metrics({key: found for key, found in kept.items() if found}, self.context, lineage=lineage)

    def seeds(self) -> list[int]:
        return sorted({r.seed for found in self.records.values() for r in found})

    def ns(self, kind: str, model: str | None = None) -> list[int]:
        return sorted({k[2] for k in self.records if k[0] == kind and (model is None or k[1] == model)})

    def models(self, kind: str) -> list[str]:
        return sorted({k[1] for k in self.records if k[0] == kind and k[1] is not None})

    def required_ns(self, kind: str, model: str | None = None) -> list[int]:
        """The Ns of (kind, model); fail naming what is missing if there are none."""
        ns = self.ns(kind, model)
        if not ns:
            self._missing(kind, model, "at any N")
        return ns

    def take(self, kind: str, model: str | None, n: int) -> list[Record]:
        """Every seed's record of (kind, model, N), sorted by seed; fail naming what is missing."""
        found = self.records.get((kind, model, n))
        if not found:
            self._missing(kind, model, f"at N={n}")
        self.used.extend(found)
        return found

    def _missing(self, kind: str, model: str | None, where: str):
        have = ", ".join(f"{m} (N {', '.join(map(str, self.ns(kind, m)))})" for m in self.models(kind))
        if not have:  # no file of this kind at all: say what the inputs are instead
            given = {key[0]: found[0].path for key, found in sorted(self.records.items())}
            have = "none; the inputs are " + ", ".join(f"{k} files (e.g. {p})" for k, p in given.items())
        what = f"{kind} metrics" + (f" for model '{model}'" if model else "") + f" {where}"
        raise PipelineError(f"{self.context}: no {what} among the inputs (have {kind}: {have})")

    def values(self, kind: str, model: str | None, n: int, dotted: str) -> list[float]:
        """Every seed's ``dotted`` field; a null one (the steps of solved episodes when none was
        solved, a measure with no slot in its subset) fails as absent, naming its file."""
        found = [(r, r.get(dotted)) for r in self.take(kind, model, n)]
        empty = [r.path for r, v in found if v is None]
        if empty:
            raise ArtifactError(f"{empty[0]}: '{dotted}' is null")
        return [float(v) for _, v in found]

    def mean(self, kind: str, model: str | None, n: int, dotted: str) -> float:
        return float(np.mean(self.values(kind, model, n, dotted)))

    def learned(self, condition: str, n: int) -> bool:
        """Whether a planning condition is played once per training seed (``swm.plan.perseed``),
        from the condition its records hold; not counted as used."""
        found = self.records.get(("planning", condition, n))
        if not found:
            self._missing("planning", condition, f"at N={n}")
        per_seed = []
        for r in found:
            try:
                per_seed.append(per_training_seed(r.get("condition")))
            except PipelineError as err:
                raise ArtifactError(f"{r.path}: {err} (rerun its planstats)") from None
        return all(per_seed)

    def only_n(self, kind: str) -> int:
        """The one N of ``kind``'s records (planning runs at one object count); fail otherwise."""
        ns = self.ns(kind)
        if len(ns) != 1:
            raise PipelineError(f"{self.context}: {kind} metrics at N {', '.join(map(str, ns)) or 'none'}, not one N")
        return ns[0]

    def transfer_f1_by_seed(self, model: str, trained: int, evaluated: int) -> list[float] | None:
        """Every seed's F1 of ``model`` trained at N=``trained`` on N=``evaluated``; None if it cannot run there."""
        values = []
        for r in self.take("transfer", model, trained):
            found = [t for t in r.get("targets", note=False) if t["n"] == evaluated]
            if not found:
                raise ArtifactError(f"{r.path}: no transfer target N={evaluated}")
            if "cannot_run" in found[0]:
                r.note(f"targets[n={evaluated}].cannot_run", found[0]["cannot_run"])
                return None
            values.append(float(found[0]["detection"]["f1"]))
            r.note(f"targets[n={evaluated}].detection.f1", values[-1])
        return values

    def transfer_means(self, model: str, ns: list[int]) -> dict[tuple[int, int], float | None]:
        """(trained, evaluated) -> the seed-mean F1 of ``model``, None where it cannot run."""
        return {(i, j): self.transfer_mean(model, i, j) for i in ns for j in ns}

    def transfer_mean(self, model: str, trained: int, evaluated: int) -> float | None:
        f1 = self.transfer_f1_by_seed(model, trained, evaluated)
        return None if f1 is None else float(np.mean(f1))

    def last_horizon(self) -> int:
        """The horizon every rollout record reaches (their curves' last point); fail if they differ."""
        ends = {
            r.data["horizon"][-1] for (kind, _, _), found in self.records.items() if kind == "rollout" for r in found
        }
        if len(ends) != 1:
            raise PipelineError(f"{self.context}: rollout curves end at horizons {sorted(ends) or 'none'}, not one")
        return ends.pop()

    def at_horizon(self, model: str, n: int, dotted: str, horizon: int) -> list[float]:
        """Every seed's rollout value of ``dotted`` (a per-horizon list, e.g. ``l2.mover``) at ``horizon``."""
        return self._on_curves("rollout", model, n, dotted, horizon)

    def last_of(self, kind: str, model: str, n: int, dotted: str) -> list[float]:
        """Every seed's value of the per-horizon curve ``dotted`` at the record's last horizon."""
        return self._on_curves(kind, model, n, dotted, None)

    def _on_curves(self, kind: str, model: str, n: int, dotted: str, horizon: int | None) -> list[float]:
        out = []
        for r in self.take(kind, model, n):
            curve, horizons = r.get(dotted, note=False), r.get("horizon", note=False)
            at = horizons[-1] if horizon is None and horizons else horizon
            if not (isinstance(curve, list) and len(curve) == len(horizons) and at in horizons) or (
                curve[horizons.index(at)] is None
            ):
                raise ArtifactError(f"{r.path}: no '{dotted}' at horizon {'?' if at is None else at}")
            out.append(float(curve[horizons.index(at)]))
            r.note(f"{dotted}[horizon={at}]", out[-1])
        return out


def load(paths: list[str | Path], context: str) -> Metrics:
    """Read every file; ``context`` (e.g. "table headline") prefixes lookup errors."""
    records: dict[tuple, list[Record]] = {}
    seen: dict[tuple, str] = {}
    lineage = Lineage()
    for path in paths:
        data = read_json(path, required=("kind",))
        kind = data["kind"]
        if kind not in REQUIRED:
            raise ArtifactError(f"{path}: unknown metric kind '{kind}'")
        _check_fields(path, data, REQUIRED[kind])
        key = (kind, data.get("model"), int(data["n"]))
        ident = (*key, int(data["seed"]))
        if ident in seen:
            raise ArtifactError(f"{path}: same (kind, model, N, seed) as {seen[ident]}")
        seen[ident] = str(path)
        records.setdefault(key, []).append(Record(str(path), data, lineage))
    for found in records.values():
        found.sort(key=lambda r: r.seed)
    return Metrics(records, context, lineage=lineage)


def _check_fields(path, data: dict, required: tuple[str, ...]) -> None:
    missing = [k for k in required if k not in data]
    if missing:
        raise ArtifactError(f"{path}: missing field(s) {', '.join(missing)} of a '{data['kind']}' file")


def ablation_groups(m: Metrics, sweep: dict[str, float]) -> dict[tuple[int, float], str]:
    """(N, lambda_s, from the records' model config) -> name, of the one-step models of the
    sparsity sweep ``sweep`` (``swm.config.ablation_names``)."""
    models = [model for model in m.models("onestep") if model in sweep]
    if not models:
        raise PipelineError(
            f"{m.context}: no onestep metrics of a model of the sparsity sweep ({', '.join(sweep) or 'none configured'})"
            " among the inputs"
        )
    groups: dict[tuple[int, float], str] = {}
    for model in models:
        for n in m.ns("onestep", model):
            lams = {float(r.get("model_config.lambda_s")) for r in m.take("onestep", model, n)}
            if len(lams) != 1:
                raise PipelineError(f"{m.context}: model {model} at N={n} has several lambda_s {sorted(lams)}")
            key = (n, lams.pop())
            if key in groups:
                raise PipelineError(f"{m.context}: {groups[key]} and {model} both have lambda_s={key[1]} at N={n}")
            groups[key] = model
    return dict(sorted(groups.items()))


def seeds_phrase(records: list[Record], spread: bool = True) -> str:
    """'mean $\\pm$ sample std over 3 seeds (0, 1, 2)' or '1 seed (0)', per cell when cells differ."""
    per_cell: dict[tuple, set] = {}
    for r in records:
        per_cell.setdefault((r.data["kind"], r.data.get("model"), r.data["n"]), set()).add(r.seed)
    listed = ", ".join(str(s) for s in sorted({r.seed for r in records}))
    sets = {frozenset(s) for s in per_cell.values()}
    lo, hi = min(map(len, sets)), max(map(len, sets))
    how = "mean $\\pm$ sample std" if spread else "mean"
    if len(sets) == 1:
        return f"1 seed ({listed})" if hi == 1 else f"{how} over {hi} seeds ({listed})"
    if hi == 1:
        return f"1 seed per cell (seeds {listed})"
    count = str(hi) if lo == hi else f"{lo}--{hi}"
    note = "; a cell of one seed shows its value alone" if lo == 1 else ""
    return f"{how} over {count} seeds per cell (seeds {listed}{note})"


def split_names(records: list[Record]) -> tuple[list[str], list[str]]:
    """The splits and the subsets of the records that carry them (efficiency has none)."""
    return tuple(sorted({r.data[key] for r in records if key in r.data}) for key in ("split", "subset"))


def split_phrase(records: list[Record]) -> str:
    """'test split, hard subset' from the records that carry a split."""
    parts = [
        f"{', '.join(names)} {noun}" + ("s" if len(names) > 1 else "")
        for names, noun in zip(split_names(records), ("split", "subset"))
        if names
    ]
    return tex_escape(", ".join(parts))


def episodes_phrase(records: list[Record], noun: str = "episodes") -> str:
    """'20 episodes per condition and seed (layout seeds 1000--1019)' from planning records."""
    planning = [r for r in records if r.data["kind"] == "planning"]
    counts = sorted({int(r.data["episodes"]) for r in planning})
    layouts = {tuple(r.data["layout_seeds"]) for r in planning}
    text = f"{'/'.join(map(str, counts))} {noun} per condition and seed"
    if len(layouts) == 1:
        seeds = layouts.pop()
        contiguous = len(seeds) > 1 and list(seeds) == list(range(seeds[0], seeds[0] + len(seeds)))
        text += f" (layout seeds {f'{seeds[0]}--{seeds[-1]}' if contiguous else ', '.join(map(str, seeds))})"
    return text


def tex_escape(text: str) -> str:
    for char in "&%$#_{}":
        text = text.replace(char, "\\" + char)
    return text
