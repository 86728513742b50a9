"""A new table is its module in swm/render/ declaring it (swm.results.outputs) and, for its
settings, its config entry: added to a copy of the finished smoke build, it plans its own job
and the reproduction, which shows every table, and nothing else."""

import shutil

import pytest

from conftest import SMOKE, snakemake
from swm import provenance
from test_workflow import planned

TOY = '''"""A toy table: the F1 of each model of config tables.toy per N."""

from swm.results.latex import cell, row, tabular
from swm.results.lineage import MEAN_STD
from swm.results.quantities import values
from swm.render.tables import Built

TABLES = {"toy": {"reads": [["onestep", "tables.toy"]], "config": {"models": "tables.toy"}}}


def toy(m, models):
    body = []
    for n in m.ns("onestep", models[0]):
        cells = [str(n)]
        for model in models:
            with m.lineage.cell(f"N={n}", model, MEAN_STD) as found:
                found.text = cell(values(model, "detection.f1")(m, n))
            cells.append(found)
        body.append(row(m.lineage.row(f"N={n}", cells)))
    return Built("Toy: F1 per N.", tabular("@{}" + "c" * (len(models) + 1) + "@{}", [row(["$N$", *models])], body))
'''


@pytest.fixture(scope="module")
def extended(smoke_project, tmp_path_factory):
    """A copy of the finished smoke build with the toy table's module and config entry."""
    project = tmp_path_factory.mktemp("extend_table") / "project"
    shutil.copytree(smoke_project, project, symlinks=True)
    (project / "swm/render/toytable.py").write_text(TOY)
    config = project / "config.yaml"
    text = config.read_text()
    assert text.count("\ntables:") == 1
    config.write_text(text.replace("\ntables:", "\ntables:\n  toy: [sparse, dense]", 1))
    return project


def test_adding_a_table_plans_only_its_job_and_the_reproduction(extended):
    jobs = [(rule, w) for rule, w in planned(extended) if rule != "all"]
    assert sorted(jobs, key=str) == [("reproduction", {}), ("table", {"table": "toy"})], jobs


def test_the_toy_table_builds_from_its_declared_reads(extended):
    snakemake(extended, *SMOKE, "tables/toy.tex")
    text = (extended / "tables/toy.tex").read_text()
    assert "Toy: F1 per N." in text and "\\label{tab:toy}" in text
    inputs = provenance.read(extended / "tables/toy.tex")["inputs"]
    assert {"results/metrics/onestep/sparse/N3/seed0.json", "results/metrics/onestep/dense/N3/seed0.json"} <= set(
        inputs
    )
    assert (extended / "tables/toy.tex.lineage.json").exists()
