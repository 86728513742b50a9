"""swm.keytable: the table of what an edit to each module reruns, made from the paper DAG."""

import pytest

from conftest import ROOT
from swm import codegraph, keytable


@pytest.fixture(scope="module")
def jobs():
    return keytable.dag_jobs(ROOT)  # a dry run of the paper DAG: what every job's key holds


def test_the_key_table_of_the_architecture_doc_is_the_trees(jobs):
    document = (ROOT / "docs/architecture.md").read_text()
    assert keytable.placed(document, keytable.table(jobs), "docs/architecture.md") == document, (
        "stale: run python -m swm.keytable --write docs/architecture.md"
    )


def test_an_edit_to_a_config_helper_reruns_only_the_jobs_that_can_call_it(jobs):
    reruns = keytable.reruns(jobs)
    assert reruns["swm.config", "check_slice"] == len(jobs)  # the CLI checks every job's --config
    assert reruns["swm.config", "datasets"] == 0  # the workflow's alone
    assert 0 < reruns["swm.models", "build_model"] < len(jobs)  # the jobs that build a model
    core = [node for node, n in reruns.items() if n == len(jobs)]
    assert sum(codegraph.parse(m).nodes[name][3] for m, name in core) <= 600  # lines every key holds


def test_a_document_without_the_markers_is_named():
    with pytest.raises(keytable.PipelineError, match="README.md: has no key table markers"):
        keytable.placed("# a document\n", "| table |", "README.md")
