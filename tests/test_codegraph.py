"""swm.codegraph: which modules a job runs, and fingerprints that ignore comments and docstrings."""

import subprocess
import sys

import pytest

from swm import codegraph
from swm.verbs import VERBS
from swm.config import model_spec
from swm.models import training_modules


def test_a_verb_runs_its_import_graph_and_the_provenance_writer_not_the_dispatcher():
    modules = codegraph.job_modules(VERBS["split"].module)
    assert {"swm", "swm.data", "swm.data.split", "swm.data.transitions", "swm.state", "swm.io"} <= set(modules)
    assert {"swm.provenance", "swm.codegraph", "swm.errors"} <= set(modules)  # the CLI writes every record
    assert not {"swm.cli", "swm.verbs"} & set(modules) and "swm.sim.env" not in modules  # routing is no job's


def test_modules_loaded_by_name_are_found_for_exactly_the_models_that_load_them(study):
    matched = codegraph.job_modules(VERBS["train"].module, *training_modules(model_spec(study, "dense_matched")))
    assert "swm.models.budget" in matched and "swm.models.dense" in matched  # both imported through importlib
    assert "swm.models.sparse" not in matched
    plain = codegraph.job_modules(VERBS["train"].module, *training_modules(model_spec(study, "dense")))
    assert "swm.models.budget" not in plain


def test_function_level_and_relative_imports_are_edges(tmp_path, monkeypatch):
    pkg = tmp_path / "swm"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "sub" / "a.py").write_text("def f():\n    from . import b\n    return b\n")
    (pkg / "sub" / "b.py").write_text("from swm.c import thing\n")
    (pkg / "c.py").write_text("thing = 1\n")
    monkeypatch.setattr(codegraph, "ROOT", tmp_path)
    assert codegraph.closure("swm.sub.a") == ["swm", "swm.c", "swm.sub", "swm.sub.a", "swm.sub.b"]
    with pytest.raises(ValueError, match="no module swm.nope"):
        codegraph.closure("swm.nope")


def fingerprint_of(tmp_path, source):
    path = tmp_path / "m.py"
    path.write_text(source)
    return codegraph.fingerprint(path)


CODE = '''"""Module docstring."""
import math


def area(r):
    """Area of a circle."""
    return math.pi * r ** 2  # pi r squared
'''


def test_fingerprint_ignores_comments_docstrings_and_layout(tmp_path):
    base = fingerprint_of(tmp_path, CODE)
    assert fingerprint_of(tmp_path, CODE.replace("# pi r squared", "# another comment")) == base
    assert fingerprint_of(tmp_path, CODE.replace("Area of a circle.", "The area.")) == base
    assert fingerprint_of(tmp_path, CODE.replace('"""Module docstring."""\n', "")) == base
    assert fingerprint_of(tmp_path, CODE.replace("math.pi * r ** 2", "(math.pi\n            * r**2)")) == base
    assert fingerprint_of(tmp_path, CODE.replace("r ** 2", "r ** 3")) != base  # one token of code
    assert fingerprint_of(tmp_path, CODE.replace("math.pi", "math.tau")) != base
    assert fingerprint_of(tmp_path, CODE + "\nLABEL = 'a string that is data'\n") != base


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
