"""Declarations are read from a package's source: literal, unique, and without importing."""

from __future__ import annotations

import pytest

from swm import codegraph
from swm.declared import DeclarationError, declarations, literal


@pytest.fixture
def package(tmp_path, monkeypatch):
    """A scratch package ``swm.scratch`` under a scratch tree that codegraph reads."""
    folder = tmp_path / "swm" / "scratch"
    folder.mkdir(parents=True)
    (tmp_path / "swm" / "__init__.py").write_text("")
    (folder / "__init__.py").write_text("")
    monkeypatch.setattr(codegraph, "ROOT", tmp_path)
    return folder


def test_a_module_declares_itself_without_being_imported(package):
    (package / "toy.py").write_text('raise SystemExit("imported")\nTHING = {"name": "toy", "size": 2}\n')
    (package / "other.py").write_text("x = 1\n")  # declares nothing: not listed
    assert declarations("swm.scratch", "THING", "name") == {"toy": ("swm.scratch.toy", {"name": "toy", "size": 2})}


@pytest.mark.parametrize(
    "source, message",
    [
        ('THING = {"size": SIZE}\n', "must be a literal"),
        ('THING = {"size": 2}\n', "with a 'name' entry"),
        ('THING = ["toy"]\n', "must be a dict literal"),
    ],
)
def test_a_declaration_that_is_not_a_literal_dict_is_named(package, source, message):
    (package / "bad.py").write_text(source)
    with pytest.raises(DeclarationError, match=message):
        declarations("swm.scratch", "THING", "name")


def test_two_modules_declaring_one_name_are_both_named(package):
    for module in ("a", "b"):
        (package / f"{module}.py").write_text('THING = {"name": "toy"}\n')
    with pytest.raises(DeclarationError, match="swm.scratch.b and swm.scratch.a both declare THING name 'toy'"):
        declarations("swm.scratch", "THING", "name")


def test_one_modules_literal_is_read_without_importing_it(package):
    (package / "toy.py").write_text('raise SystemExit("imported")\nCONFIG = {"a": {"key": "env.x"}}\n')
    assert literal("swm.scratch.toy", "CONFIG") == {"a": {"key": "env.x"}}
    assert literal("swm.scratch.toy", "OTHER") is None
    with pytest.raises(DeclarationError, match="no module swm.scratch.absent"):
        literal("swm.scratch.absent", "CONFIG")


def test_a_kind_naming_no_data_source_or_no_job_rule_is_refused():
    from swm.eval.kinds import check_jobs, metric_kinds

    kinds = metric_kinds()
    check_jobs(
        kinds,
        ["split", "every_count", "heldout", "split_train_heldout", "planning_episodes"],
        ["evaluate_qualitative", "evaluate_nocontact"],
    )
    bad = {"x": {**kinds["onestep"], "data": "nowhere"}}
    with pytest.raises(DeclarationError, match=r"^swm.eval.onestep: METRIC data 'nowhere' is no data source"):
        check_jobs(bad, ["split"], [])
    bad = {"x": {**kinds["onestep"], "job": "elsewhere"}}
    with pytest.raises(DeclarationError, match=r"METRIC job 'elsewhere' is no rule of evaluate.smk"):
        check_jobs(bad, ["split"], [])
