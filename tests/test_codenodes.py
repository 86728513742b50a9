"""swm.codenodes: the function-level graph of what a job can run (a prototype for the rerun keys)."""

import pytest

from swm import codegraph, codenodes


@pytest.fixture
def tree(tmp_path, monkeypatch):
    pkg = tmp_path / "swm"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    files = {
        "helpers.py": "def used():\n    return 1\n\n\ndef unused():\n    return 2\n\nREGISTRY = {'a': used}\n",
        "verb.py": "from swm.helpers import used\n\n\ndef main(job):\n    return used()\n",
        "byname.py": "from swm import helpers\n\n\ndef main(job):\n    return getattr(helpers, 'unused')()\n",
        "effects.py": "from swm import helpers\n\nhelpers.REGISTRY['b'] = 2\n\n\ndef main(job):\n    return 0\n",
    }
    for name, text in files.items():
        (pkg / name).write_text(text)
    monkeypatch.setattr(codegraph, "ROOT", tmp_path)
    codenodes.parse.cache_clear()
    yield pkg
    codenodes.parse.cache_clear()


def test_a_job_reaches_the_helpers_it_calls_and_no_other(tree):
    found = codenodes.reach([("swm.verb", "main")])
    assert ("swm.helpers", "used") in found and ("swm.helpers", "unused") not in found
    before = codenodes.fingerprints(found)
    (tree / "helpers.py").write_text((tree / "helpers.py").read_text().replace("return 2", "return 3"))
    codenodes.parse.cache_clear()
    assert codenodes.fingerprints(codenodes.reach([("swm.verb", "main")])) == before  # unused's edit: no rerun
    (tree / "helpers.py").write_text((tree / "helpers.py").read_text().replace("return 1", "return 4"))
    codenodes.parse.cache_clear()
    assert codenodes.fingerprints(codenodes.reach([("swm.verb", "main")])) != before  # used's edit: a rerun


def test_a_module_used_as_an_object_is_taken_whole(tree):
    found = codenodes.reach([("swm.byname", "main")])
    assert {("swm.helpers", "used"), ("swm.helpers", "unused"), ("swm.helpers", "REGISTRY")} <= found


def test_import_time_statements_run_whenever_their_module_is_reached(tree):
    found = codenodes.reach([("swm.effects", "main")])
    assert ("swm.effects", codenodes.EFFECTS) in found and ("swm.helpers", "REGISTRY") in found
    assert ("swm", codenodes.EFFECTS) in found  # the package's own
