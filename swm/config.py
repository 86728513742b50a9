"""Slices of the study config that jobs receive (the Snakefile and the tests share these),
and the checks of the study config and of each verb's slice against the config schema."""

from __future__ import annotations

import copy
import math
from functools import lru_cache
from pathlib import Path

import yaml

from swm import declared, plan
from swm.data.names import SPLITS, SUBSETS
from swm.errors import PipelineError
from swm.schema import check as check_against, validator
from swm.eval.kinds import check_declarations as check_metric_kinds, lookup, metric_kinds
from swm.models import check_declarations as check_families, families

ROOT = Path(__file__).resolve().parent.parent
SCHEMA_FILE = ROOT / "workflow" / "schemas" / "config.schema.yaml"
SCHEMA_ID = "urn:swm:config-schema"


def load_study(path: str | Path = ROOT / "config.yaml") -> dict:
    with open(path) as f:
        return yaml.safe_load(f)


def env_for(config: dict, n: int) -> dict:
    """The env section with the layout of object count ``n`` resolved."""
    env = {k: v for k, v in config["env"].items() if k != "layout"}
    layout = {k: v for k, v in config["env"]["layout"].items() if k != "by_count"}
    chosen = [e for e in config["env"]["layout"]["by_count"] if e["n"] == n]
    if not chosen:
        raise PipelineError(f"config key env.layout.by_count has no entry for n = {n}")
    env["layout"] = {**layout, "bound": chosen[0]["bound"], "separation": chosen[0]["separation"]}
    return env


def generation(config: dict, n: int, streams: list[dict]) -> dict:
    return {
        "env": env_for(config, n),
        "policies": config["policies"],
        "labels": config["labels"],
        "fingerprint_decimals": config["split"]["fingerprint_decimals"],
        "streams": streams,
    }


def datasets(config: dict) -> dict[str, dict]:
    """Every data set of the study, keyed by its folder under ``data/``: its object count
    ``n``, its policy ``streams``, ``split_seed`` (None: kept as whole trajectories) and the
    ``subset`` of its splits that models train on."""
    data, sets = config["data"], {}
    prediction = {k: data["prediction"][k] for k in ("episodes", "max_steps")}
    for n in config["objects"]:
        for seed in config["seeds"]:
            stream = {"policy": "scripted", "seed": seed, **prediction}
            sets[f"N{n}/seed{seed}"] = {
                "n": n,
                "streams": [stream],
                "split_seed": seed,
                "subset": data["prediction"]["subset"],
            }
    for n in config["objects"]:
        sets[f"heldout/N{n}"] = {"n": n, "streams": [{"policy": "scripted", **data["heldout"]}], "split_seed": None}
    planning = data["planning"]
    streams = [{"policy": policy, **planning[policy]} for policy in ("scripted", "random")]
    sets["planning"] = {
        "n": planning["n"],
        "streams": streams,
        "split_seed": planning["split_seed"],
        "subset": planning["subset"],
    }
    return sets


def planning_conditions(config: dict) -> dict[str, dict]:
    """Every condition the study plays: Table IV's (``planning.conditions``), then those beside them."""
    return config["planning"]["conditions"] | config["planning"].get("beside", {})


def unread_models(config: dict, read: set[str]) -> list[str]:
    """The models of ``models:`` no target needs: not among ``read`` (the models of the metric
    files the tables, figures, macros and claims read), not a qualitative model, no planning
    condition's. The workflow never trains them."""
    needed = {
        *read,
        *config["evaluation"]["qualitative"]["models"],
        *(c["model"] for c in planning_conditions(config).values() if "model" in c),
    }
    return [name for name in config["models"] if name not in needed]


def plan_slice(config: dict, name: str) -> dict:
    """The `plan` verb's config of condition ``name``: what its type declares it takes."""
    condition = planning_conditions(config)[name]
    kind, planning, n = plan.condition_type(condition), config["planning"], config["data"]["planning"]["n"]
    return {
        "n": n,
        "env": env_for(config, n),
        "condition": condition,
        "planning": {k: planning[k] for k in (*plan.EVERY_EPISODE, *kind.planning)},
        **{k: config[k] for k in kind.study},
    }


def training_count(config: dict, data: str) -> int:
    """The object count of models trained on the `train` rule's ``data`` (N3 or planning)."""
    return config["data"]["planning"]["n"] if data == "planning" else int(data[1:])


def training_set(config: dict, data: str, seed: int) -> str:
    """The folder under ``data/`` whose splits train a model of the `train` rule's ``data``
    wildcard: ``N3`` (prediction data of that N and seed) or ``planning`` (one data set,
    whatever the training seed)."""
    return data if data == "planning" else f"{data}/seed{seed}"


def training_slice(config: dict, name: str, data: str) -> dict:
    """The train verb's --config for model ``name`` on the `train` rule's ``data`` (N3 or
    planning): the model's entry, the architecture it is sized against (``match``), the
    training settings, the subset it trains on (the entry's own ``subset``, else its data
    set's: every seed's data set trains on the same one), the labels and, for contact
    features, the env's geometry."""
    model = dict(model_spec(config, name))
    subset = model.pop("subset", datasets(config)[training_set(config, data, config["seeds"][0])]["subset"])
    target = model.get("match")
    return {
        "model": model,
        "match": architecture(model_spec(config, target)) if target else None,
        "training": config["training"],
        "subset": subset,
        "labels": config["labels"],
        **({"geometry": contact_geometry(config)} if model.get("mode") == "contact" else {}),
    }


def contact_geometry(config: dict) -> dict:
    """What `contact` features take from the env: the action step, the pusher's range, and
    the centre distance at which pusher and box touch."""
    env = config["env"]
    return {
        "step": env["action_scale"],
        "limit": env["pusher"]["range"],
        "contact_offset": env["pusher"]["radius"] + env["box"]["half_size"],
    }


TRAINING_ONLY = ("epochs", "lambda_s", "temperature", "fraction")  # change the training, not the architecture


def architecture(spec: dict) -> dict:
    """The keys of a model entry that fix its parameter count (what `match` sizes against)."""
    return {k: v for k, v in spec.items() if k not in TRAINING_ONLY}


def ablation_names(config: dict) -> dict[str, float]:
    """Model names of the sparsity sweep, e.g. ``sparse_ls0.05``, with their lambda_s."""
    base = config["ablation"]["model"]
    return {f"{base}_ls{lam:g}": lam for lam in config["ablation"]["lambda_s"]}


def fraction_names(config: dict) -> dict[str, tuple[str, float]]:
    """Model names of the sample-efficiency series, e.g. ``dense_frac0.25``, with (base model, fraction)."""
    se = config["sample_efficiency"]
    return {f"{model}_frac{f:g}": (model, f) for model in se["models"] for f in se["fractions"]}


def beside_conditions(config: dict) -> list[str]:
    """The planning conditions beside Table IV's (config ``planning.beside``, optional)."""
    return list(config["planning"].get("beside", {}))


DERIVED = {  # settings made of several keys, or of an optional one
    "fraction_names()": fraction_names,
    "ablation_names()": ablation_names,
    "beside_conditions()": beside_conditions,
}


def slice_for(config: dict, sources: dict[str, str], what: str) -> dict:
    """A verb's --config from the study config: ``{key: source}`` names where each key's value
    is, a dotted path (``swm.eval.kinds.lookup``) or a name in DERIVED; ``what`` names the
    declaration in an error."""
    found = {}
    for key, source in sources.items():
        if source in DERIVED:
            found[key] = DERIVED[source](config)
            continue
        try:
            found[key] = lookup(config, source)
        except (KeyError, IndexError, ValueError, TypeError):
            raise PipelineError(f"{what}: {key} comes from config key {source}, which is not in the config") from None
    return found


def model_names(config: dict) -> list[str]:
    """Every model the study can train: config's, the sparsity sweep's, the sample-efficiency
    series' and the planning models."""
    return sorted({*config["models"], *ablation_names(config), *fraction_names(config), *config["planning"]["models"]})


def model_spec(config: dict, name: str) -> dict:
    """A model's config entry without its ``style`` (how render shows it, which no training
    reads); sweep variants are the base entry with their lambda_s, the sample-efficiency series
    the base entry with the fraction of train episodes it sees."""
    return {key: value for key, value in _model_entry(config, name).items() if key != "style"}


def _model_entry(config: dict, name: str) -> dict:
    if name in config["models"]:
        return config["models"][name]
    if name in config["planning"]["models"]:
        return config["planning"]["models"][name]
    sweep, fractions = ablation_names(config), fraction_names(config)
    if name in sweep:
        return {**config["models"][config["ablation"]["model"]], "lambda_s": sweep[name]}
    if name in fractions:
        base, fraction = fractions[name]
        return {**config["models"][base], "fraction": fraction}
    raise KeyError(
        f"no model '{name}' in config key models (nor in the ablation sweep, sample_efficiency or planning.models)"
    )


# ---------------------------------------------------------------- checks against the schema


@lru_cache(maxsize=None)
def schema() -> dict:
    """The config schema (``SCHEMA_FILE``) with what the modules declare: feature modes, model kinds
    and options (``swm.models``), condition types (``swm.plan``), split and subset names
    (``swm.data.names``), each metric kind's --config slice (``swm.eval.kinds``). Not to be modified."""
    whole = yaml.safe_load(SCHEMA_FILE.read_text())
    defs = whole["$defs"]
    defs["feature_mode"]["enum"] = list(declared.literal("swm.models.features", "MODES"))
    declared_families = families()
    fields = defs["model_fields"]
    fields["properties"]["kind"]["enum"] = list(declared_families)
    fields["properties"] |= {"epochs": {}} | {key: {} for key in _takers(declared_families)}  # known keys
    fields["allOf"] = [_kind_rule(kind, f, _takers(declared_families)) for kind, f in declared_families.items()]
    defs["condition"] = plan.condition_schema()  # what the condition types declare (swm.plan)
    defs["episodes_per_job"] |= {  # a count for every condition type
        "additionalProperties": False,
        "required": list(plan.TYPES),
        "properties": {name: {"$ref": "#/$defs/count"} for name in plan.TYPES},
    }
    defs["split"] = {"enum": list(SPLITS)}
    defs["subset"] = {"enum": list(SUBSETS)}
    for kind, metric in metric_kinds().items():
        defs["slices"][kind] = {
            "type": "object",
            "additionalProperties": False,
            "required": [*metric["config"], *metric["constants"]],
            "properties": {
                **{key: part_of(whole, dotted, metric["module"]) for key, dotted in metric["config"].items()},
                **{key: {"const": value} for key, value in metric["constants"].items()},
            },
        }
    return whole


def part_of(whole: dict, dotted: str, who: str) -> dict:
    """The part of the schema ``whole`` that describes the dotted config key (``env.table.half_size.0``)."""
    node = whole
    for part in dotted.split("."):
        while part not in node.get("properties", {}) and not (part.isdigit() and "items" in node):
            if "$ref" not in node:
                raise PipelineError(f"{who}: config key {dotted} is not in the config schema ({SCHEMA_FILE.name})")
            node = resolve(whole, node["$ref"])
        node = node["items"] if part.isdigit() else node["properties"][part]
    return node


def resolve(whole: dict, ref: str) -> dict:
    """The schema part a local ``$ref`` (``#/$defs/...``) points to."""
    node = whole
    for part in ref.removeprefix("#/").split("/"):
        node = node[part]
    return node


def _takers(declared_families: dict[str, dict]) -> dict[str, tuple[list[str], str]]:
    """Each option some family takes -> (the kinds that take it, what it is, for messages)."""
    takers: dict[str, tuple[list[str], str]] = {}
    for kind, family in declared_families.items():
        for key, rule in family["options"].get("properties", {}).items():
            takers.setdefault(key, ([], rule.get("description", key)))[0].append(kind)
    return takers


def _kind_rule(kind: str, family: dict, takers: dict[str, tuple[list[str], str]]) -> dict:
    """The rule of one kind: its options' schema, ``epochs`` if it trains, no other kind's option."""
    options = family["options"]
    own = options.get("properties", {})
    properties, required = dict(own), list(options.get("required", []))
    if family["trainable"]:
        properties["epochs"], required = {"$ref": "#/$defs/count"}, [*required, "epochs"]
    else:
        properties["epochs"] = {"not": {}, "message": f"a {kind} model is not trained"}
    for key, (kinds, what) in takers.items():
        if key not in own:
            named = ", ".join(kinds[:-1]) + " and " + kinds[-1] if len(kinds) > 1 else kinds[0]
            properties[key] = {"not": {}, "message": f"only {named} models take {what}"}
    rule = {"properties": properties, "required": required}
    rest = {k: v for k, v in options.items() if k not in rule}  # e.g. oneOf, with its own message
    return {"if": {"properties": {"kind": {"const": kind}}}, "then": {**rule, **({"allOf": [rest]} if rest else {})}}


@lru_cache(maxsize=None)
def _registry():
    """The whole schema as the one resource its references (``#/$defs/...``) resolve in."""
    from referencing import Registry, Resource

    return Registry().with_resource(SCHEMA_ID, Resource.from_contents(schema()))


@lru_cache(maxsize=None)
def _validator(pointer: str):
    """A validator of the schema part at ``pointer`` (``#/...``)."""
    return validator({"$ref": f"{SCHEMA_ID}{pointer}"}, _registry())


def validate(instance, pointer: str, what: str) -> None:
    """Fail with one line naming the key if ``instance`` does not fit the schema part at ``pointer``."""
    check_against(instance, _validator(pointer), what)


def fill_defaults(config: dict) -> None:
    """Fill in each key of ``config`` the schema gives a default for and the config leaves out
    (what ``check`` then validates)."""
    from jsonschema import Draft202012Validator, validators

    properties = Draft202012Validator.VALIDATORS["properties"]

    def filled(validator, props, instance, part):
        if isinstance(instance, dict):
            for key, sub in props.items():
                if "default" in sub:
                    instance.setdefault(key, copy.deepcopy(sub["default"]))
        yield from properties(validator, props, instance, part)

    filling = validators.extend(Draft202012Validator, {"properties": filled})
    for _ in filling({"$ref": f"{SCHEMA_ID}#"}, registry=_registry()).iter_errors(config):
        pass  # check names the first error


def check_slice(verb: str, cfg: dict) -> None:
    """A verb's --config against ``$defs/slices/<verb>``: what its rule passes."""
    validate(cfg, f"#/$defs/slices/{verb}", f"--config of {verb}")


def check(config: dict) -> None:
    """The whole study config: the schema, whose defaults it fills in, then what a schema cannot
    say (names that must exist, fractions that must sum to 1, a layout for every object count,
    planning models of the planning scenes' N). The modules' declarations are checked first, as
    the schema is built from them."""
    for check_declarations in (check_families, check_metric_kinds, plan.check_declarations):
        check_declarations()
    fill_defaults(config)
    validate(config, "#", "config")
    models = config["models"]

    def exists(key: str, name: str) -> None:
        if name not in models:
            raise PipelineError(f"config key {key}: no model '{name}' in models (have {', '.join(sorted(models))})")

    for name, spec in models.items():
        if "match" in spec:
            exists(f"models.{name}.match", spec["match"])
    evaluation = config["evaluation"]
    named = {
        "ablation.model": [config["ablation"]["model"]],
        "sample_efficiency.models": config["sample_efficiency"]["models"],
        "evaluation.deadband.models": evaluation["deadband"]["models"],
        "evaluation.qualitative.models": evaluation["qualitative"]["models"],
        "evaluation.diagnosis.variants": evaluation["diagnosis"]["variants"],
        **{f"tables.{table}": names for table, names in config["tables"].items()},
    }
    for key, names in named.items():
        for name in names:
            exists(key, name)
    fractions = config["split"]["fractions"]
    if not math.isclose(sum(fractions), 1.0, abs_tol=1e-9):
        raise PipelineError(f"config key split.fractions: {fractions} sum to {sum(fractions):g}, not 1")
    for n in sorted(set(config["objects"]) | {config["data"]["planning"]["n"]}):
        env_for(config, n)
    planning_n = config["data"]["planning"]["n"]
    played = [
        (f"planning.{group}.{name}", condition)
        for group in ("conditions", "beside")
        for name, condition in config["planning"].get(group, {}).items()
    ]
    twice = sorted(set(config["planning"]["conditions"]) & set(config["planning"].get("beside", {})))
    if twice:
        raise PipelineError(f"config key planning.beside: {', '.join(twice)} also in planning.conditions")
    for key, condition in played:
        if not plan.condition_type(condition).checkpoint:
            continue
        model, data = condition["model"], condition["data"]
        trained_on = config["planning"]["models"] if data == "planning" else models
        if model not in trained_on:
            where = "planning.models" if data == "planning" else "models"
            raise PipelineError(
                f"config key {key}.model: no model '{model}' in {where} (have "
                f"{', '.join(sorted(trained_on))}), which data '{data}' trains"
            )
        n = training_count(config, data)
        if n != planning_n or (data != "planning" and n not in config["objects"]):
            raise PipelineError(
                f"config key {key}.data: '{data}' gives models of N={n}, but planning scenes have "
                f"N={planning_n} (data.planning.n) and the study trains N in {config['objects']}"
            )
