"""swm.codegraph: which definitions a job can run, and fingerprints that ignore comments and docstrings."""

import subprocess
import sys

import pytest

from swm import codegraph
from swm.verbs import VERBS
from swm.config import model_spec
from swm.models import training_modules


def modules(code: dict[str, str]) -> set[str]:
    return {codegraph.module_name(path) for path in code}


def test_a_verb_runs_what_it_reaches_and_the_provenance_writer_not_the_dispatcher():
    found = modules(codegraph.job_code([VERBS["split"].module]))
    assert {"swm", "swm.data", "swm.data.split", "swm.data.transitions", "swm.state", "swm.io"} <= found
    assert {"swm.provenance", "swm.codegraph", "swm.errors"} <= found  # the CLI writes every record
    assert not {"swm.cli", "swm.verbs"} & found and "swm.sim.env" not in found  # routing is no job's


def test_a_job_holds_the_helpers_of_its_modules_it_can_call_and_no_other():
    split = codegraph.job_nodes([VERBS["split"].module])
    table = codegraph.job_nodes([VERBS["table"].module])
    assert ("swm.config", "check_slice") in split and ("swm.config", "check_slice") in table  # the CLI's
    assert ("swm.config", "datasets") not in split | table  # the workflow's alone
    assert ("swm.provenance", "Job") in split and ("swm.provenance", "read") not in split


def test_modules_loaded_by_name_are_found_for_exactly_the_models_that_load_them(study):
    matched = modules(codegraph.job_code([VERBS["train"].module], training_modules(model_spec(study, "dense_matched"))))
    assert "swm.models.budget" in matched and "swm.models.dense" in matched  # both imported through importlib
    assert "swm.models.sparse" not in matched
    plain = modules(codegraph.job_code([VERBS["train"].module], training_modules(model_spec(study, "dense"))))
    assert "swm.models.budget" not in plain


@pytest.fixture
def tree(tmp_path, monkeypatch):
    """A scratch swm package that codegraph reads in place of the real one."""
    pkg = tmp_path / "swm"
    (pkg / "sub").mkdir(parents=True)
    files = {
        "__init__.py": "",
        "sub/__init__.py": "",
        "sub/a.py": "def main(job):\n    from . import b\n    return b\n\n\nCONTRACT = main\n",
        "sub/b.py": "from swm.c import thing\n",
        "c.py": "thing = 1\n",
        "helpers.py": "def used():\n    return 1\n\n\ndef unused():\n    return 2\n\n\nREGISTRY = {'a': used}\n",
        "verb.py": "from swm.helpers import used\n\n\ndef main(job):\n    return used()\n\n\nCONTRACT = main\n",
        "byname.py": "from swm import helpers\n\n\ndef main(job):\n    return getattr(helpers, 'unused')()\n",
        "effects.py": "import swm.c\nfrom swm import helpers\n\nhelpers.REGISTRY['b'] = 2\n\n\ndef main(job):\n    return 0\n",
        "script.py": "def main(job):\n    return 0\n\n\nif __name__ == '__main__':\n    import swm.helpers\n",
    }
    for name, text in files.items():
        (pkg / name).write_text(text)
    monkeypatch.setattr(codegraph, "ROOT", tmp_path)
    return pkg


def reached(module: str) -> set[tuple[str, str]]:
    return codegraph.reach([(module, "main")], codegraph.Modules())


def test_a_body_edit_reruns_the_jobs_that_can_call_it_and_no_other(tree):
    assert ("swm.helpers", "used") in reached("swm.verb") and ("swm.helpers", "unused") not in reached("swm.verb")
    before = codegraph.job_code(["swm.verb"])
    helpers = tree / "helpers.py"
    helpers.write_text(helpers.read_text().replace("return 2", "return 3"))
    assert codegraph.job_code(["swm.verb"]) == before  # unused's edit: no rerun
    helpers.write_text(helpers.read_text().replace("return 1", "return 4"))
    assert codegraph.job_code(["swm.verb"]) != before  # used's edit: a rerun


def test_function_level_relative_imports_run_the_imported_modules_effects(tree):
    assert {("swm.sub.b", codegraph.EFFECTS), ("swm.c", "thing")} <= reached("swm.sub.a")
    with pytest.raises(ValueError, match="no module swm.nope"):
        codegraph.parse("swm.nope")


def test_a_module_used_as_an_object_is_taken_whole(tree):
    assert {("swm.helpers", "used"), ("swm.helpers", "unused"), ("swm.helpers", "REGISTRY")} <= reached("swm.byname")


def test_import_time_statements_run_whenever_their_module_is_reached(tree):
    found = reached("swm.effects")
    assert ("swm.effects", codegraph.EFFECTS) in found and ("swm.helpers", "REGISTRY") in found
    assert ("swm", codegraph.EFFECTS) in found and ("swm.c", codegraph.EFFECTS) in found
    assert not any(m == "swm.helpers" for m, _ in reached("swm.script"))  # a script's guard runs on no import


def test_the_audit_recomputes_a_recorded_entry_from_the_code_as_it_is_now(tree):
    path, entry = next((p, e) for p, e in codegraph.job_code(["swm.verb"]).items() if p == "swm/helpers.py")
    assert entry.split()[1:] == [codegraph.EFFECTS, "used"] and codegraph.recorded_now(path, entry) == entry
    (tree / "helpers.py").write_text("def used():\n    return 5\n")
    assert codegraph.recorded_now(path, entry) != entry
    (tree / "helpers.py").unlink()
    assert codegraph.recorded_now(path, entry) is None


def fingerprint_of(tmp_path, monkeypatch, source):
    (tmp_path / "swm").mkdir(exist_ok=True)
    (tmp_path / "swm" / "__init__.py").write_text("")
    (tmp_path / "swm" / "m.py").write_text(source)
    monkeypatch.setattr(codegraph, "ROOT", tmp_path)
    return codegraph.digest("swm.m", ["area", "LABEL", codegraph.EFFECTS])


CODE = '''"""Module docstring."""
import math


def area(r):
    """Area of a circle."""
    return math.pi * r ** 2  # pi r squared
'''


def test_fingerprint_ignores_comments_docstrings_and_layout(tmp_path, monkeypatch):
    def fp(source):
        return fingerprint_of(tmp_path, monkeypatch, source)

    base = fp(CODE)
    assert fp(CODE.replace("# pi r squared", "# another comment")) == base
    assert fp(CODE.replace("Area of a circle.", "The area.")) == base
    assert fp(CODE.replace('"""Module docstring."""\n', "")) == base
    assert fp(CODE.replace("math.pi * r ** 2", "(math.pi\n            * r**2)")) == base
    assert fp(CODE.replace("r ** 2", "r ** 3")) != base  # one token of code
    assert fp(CODE.replace("math.pi", "math.tau")) != base
    assert fp(CODE + "\nLABEL = 'a string that is data'\n") != base


def top_packages_imported_by(verbs: list[str]) -> set[str]:
    """The top-level packages a fresh interpreter holds after importing the verbs' modules."""
    script = (
        "import importlib, sys\n"
        f"for m in {[VERBS[v].module for v in verbs]!r}: importlib.import_module(m)\n"
        "print(' '.join(sorted({m.split('.')[0] for m in sys.modules})))"
    )
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    return set(out.stdout.split())


def test_jobs_that_split_train_or_evaluate_never_import_mujoco():
    found = top_packages_imported_by(
        ["split", "guard", "train", "onestep", "efficiency", "latency", "deadband", "qualitative"]
    )
    assert "torch" in found and "mujoco" not in found


def test_render_jobs_import_neither_mujoco_nor_torch():
    found = top_packages_imported_by(["table", "figure", "numbers", "compare", "reproduction"])
    assert "matplotlib" in found and not found & {"mujoco", "torch"}
