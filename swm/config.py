"""Slices of the study config that jobs receive (the Snakefile and the tests share these)."""

from __future__ import annotations

from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


def load_study(path: str | Path = ROOT / "config.yaml") -> dict:
    with open(path) as f:
        return yaml.safe_load(f)


def env_for(config: dict, n: int) -> dict:
    """The env section with the layout of object count ``n`` resolved."""
    env = {k: v for k, v in config["env"].items() if k != "layout"}
    layout = {k: v for k, v in config["env"]["layout"].items() if k != "by_count"}
    chosen = [e for e in config["env"]["layout"]["by_count"] if e["n"] == n]
    if not chosen:
        raise KeyError(f"config key env.layout.by_count has no entry for n = {n}")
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
            sets[f"N{n}/seed{seed}"] = {"n": n, "streams": [stream], "split_seed": seed,
                                        "subset": data["prediction"]["subset"]}
    for n in config["objects"]:
        sets[f"heldout/N{n}"] = {"n": n, "streams": [{"policy": "scripted", **data["heldout"]}], "split_seed": None}
    planning = data["planning"]
    streams = [{"policy": policy, **planning[policy]} for policy in ("scripted", "random")]
    sets["planning"] = {"n": planning["n"], "streams": streams, "split_seed": planning["split_seed"],
                        "subset": planning["subset"]}
    return sets


def training_set(config: dict, data: str, seed: int) -> str:
    """The folder under ``data/`` whose splits train a model of the `train` rule's ``data``
    wildcard: ``N3`` (prediction data of that N and seed) or ``planning`` (one data set,
    whatever the training seed)."""
    return data if data == "planning" else f"{data}/seed{seed}"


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


def model_names(config: dict) -> list[str]:
    """Every model the study can train: config's, the sparsity sweep's, the sample-efficiency
    series' and the planning models."""
    return sorted({*config["models"], *ablation_names(config), *fraction_names(config), *config["planning"]["models"]})


def model_spec(config: dict, name: str) -> dict:
    """A model's config entry; sweep variants are the base entry with their lambda_s, the
    sample-efficiency series the base entry with the fraction of train episodes it sees."""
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
    raise KeyError(f"no model '{name}' in config key models (nor in the ablation sweep, sample_efficiency "
                   "or planning.models)")
