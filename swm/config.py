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
