"""Audit verb: run the split guard on split files already written."""

from __future__ import annotations

from swm.data.names import SPLITS
from swm.data.split import guard
from swm.verb import Argument, Contract

ARGUMENTS = tuple(Argument(name, help=f"{name} split Parquet file") for name in SPLITS)


def main(job) -> None:
    counts = guard({name: getattr(job.args, name) for name in SPLITS})
    for name, c in counts.items():
        print(f"{name}: {c['episodes']} episodes, {c['fingerprints']} fingerprints")
    print("guard passed: no episode or fingerprint in two splits")


CONTRACT = Contract(ARGUMENTS, main)
