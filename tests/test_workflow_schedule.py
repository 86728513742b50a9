"""How the DAG is run: priorities, Slurm groups, and the code-key cache of the dry run."""

import json
import re

import yaml

from conftest import ROOT, SMOKE, copy_project, snakemake
from swm import codegraph


def priorities(project) -> dict[str, set[int]]:
    """The priorities a dry run of every job gives, per rule (a job it prints none for: 0)."""
    out = snakemake(project, *SMOKE, "-n", "--forceall").stdout
    found: dict[str, set[int]] = {}
    for block in re.split(r"^\s*(?:localrule|rule) ", out, flags=re.M)[1:]:
        rule = block.split(":", 1)[0]
        condition = re.search(r"^\s+wildcards: .*condition=(\w+)", block, re.M)
        level = re.search(r"^\s+priority: (\d+)$", block, re.M)
        name = f"{rule} {condition[1]}" if condition else rule
        found.setdefault(name, set()).add(int(level[1]) if level else 0)
    return found


def test_the_oracle_starts_first_then_each_stage_before_what_reads_it(tmp_path):
    found = priorities(copy_project(tmp_path))
    assert found["plan oracle"] == {4}
    assert found["generate"] == {3} and found["split"] == {2} and found["train"] == {1}
    first = ("plan oracle", "generate", "split", "train")
    later = set().union(*(levels for name, levels in found.items() if name not in first))
    assert later == {0}, found  # evaluations, the other planning conditions, renders


def test_every_group_a_rule_declares_shares_slurm_submissions():
    """A group the slurm profile does not bundle would still be one submission per job."""
    rules = "".join(path.read_text() for path in (ROOT / "workflow/rules").glob("*.smk"))
    declared = set(re.findall(r'^\s+group:\n\s+"(\w+)"$', rules, re.M))
    bundled = yaml.safe_load((ROOT / "workflow/profiles/slurm/config.yaml").read_text())["group-components"]
    assert {"train", "evaluate", "render"} <= declared
    assert declared == set(bundled) and all(n > 1 for n in bundled.values()), (declared, bundled)


MODULE = "import math\nfrom . import b\n\n\ndef main(r):\n    return math.pi * r\n\n\nCONTRACT = main\n"


def test_the_code_cache_gives_what_parsing_gives_and_misses_on_an_edit(tmp_path, monkeypatch):
    package = tmp_path / "swm"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "b.py").write_text("")
    module = package / "a.py"
    module.write_text(MODULE)
    monkeypatch.setattr(codegraph, "ROOT", tmp_path)
    monkeypatch.setattr(codegraph, "_FACTS", {})
    parsed = codegraph.job_code(["swm.a"])
    cache = tmp_path / ".snakemake/swm/codegraph.json"
    codegraph._write_cache(cache)

    monkeypatch.setattr(codegraph, "_FACTS", {})  # a new run: what it knows comes from the file
    written = []
    monkeypatch.setattr(codegraph.atexit, "register", lambda *call: written.append(call))
    codegraph.use_cache(cache)
    assert written == [(codegraph._write_cache, cache)]

    def no_parsing(*args, **kwargs):
        raise AssertionError("parsed a module the cache holds")

    with monkeypatch.context() as m:
        m.setattr(codegraph.ast, "parse", no_parsing)
        assert codegraph.job_code(["swm.a"]) == parsed
    module.write_text(MODULE.replace("math.pi", "math.tau"))  # one token: a miss, never the old entry
    assert codegraph.job_code(["swm.a"]) != parsed
    codegraph._write_cache(cache)  # keeps the facts of the tree's current sources only
    kept = json.loads(cache.read_text())["facts"]
    assert set(kept) == {
        codegraph._source_key(f"swm.{p.stem}".removesuffix(".__init__"), p.read_text()) for p in package.glob("*.py")
    }


def test_a_plan_job_plays_the_episodes_its_conditions_type_gives(tmp_path):
    """planning.episodes_per_job, by type (paper config): the oracle's physics-bound episodes
    spread over jobs, a model condition's all in one job per seed (they share each imagination
    call), a policy's in one (random's per seed, swm.plan.perseed)."""
    out = snakemake(copy_project(tmp_path), "-n", "--forceall").stdout
    slices: dict[str, set] = {}
    for condition, seed, first, stop in re.findall(
        r"^\s+wildcards: condition=(\w+), seed=(\d+), first=(\d+), stop=(\d+)$", out, re.M
    ):
        slices.setdefault(condition, set()).add((int(seed), int(first), int(stop)))
    assert slices["oracle"] == {(0, first, first + 5) for first in range(0, 20, 5)}
    assert slices["sparse_contact"] == slices["dense_round1"] == {(seed, 0, 20) for seed in range(3)}
    assert slices["random"] == {(seed, 0, 20) for seed in range(3)}  # a draw of actions per training seed
    assert slices["scripted"] == slices["scripted_authors"] == slices["random_authors"] == {(0, 0, 20)}
