"""A new model family is its module, its config entry and its test: adding one to a finished
build plans its own jobs and the tables and macros that gain it, nothing else."""

from __future__ import annotations

import re
import shutil

import pytest
import yaml

from conftest import SMOKE, copy_project, python_in, snakemake
from swm.cli import COMMAND_MARK
from swm.errors import ArtifactError
from swm.models import build_model, checkpoint

# a per-object linear map on each object's global features, read as a delta; ungated, so its
# changed mask thresholds the delta (FAMILY thresholds: the pipeline passes eps_xy, eps_yaw)
LINEAR = '''"""Toy family: one linear map per object on its global features, read as a residual."""

from torch import Tensor, nn

from swm.models.base import UngatedModel
from swm.models.features import feature_width, object_features
from swm.state import POSE

FAMILY = {"kind": "linear", "trainable": True, "gated": False, "thresholds": True, "options": {}}


class LinearModel(UngatedModel):
    kind = FAMILY["kind"]

    def __init__(self, n: int, *, eps_xy: float, eps_yaw: float, residual: bool = True) -> None:
        super().__init__(n, {}, residual=residual, eps_xy=eps_xy, eps_yaw=eps_yaw)
        self.net = nn.Linear(feature_width("global", n), POSE)

    def regress(self, state: Tensor, action: Tensor) -> Tensor:
        self.count(state)
        return self.net(object_features(state, action, "global"))


def build(n: int, **options) -> LinearModel:
    return LinearModel(n, **options)
'''


def add_model(project, name: str, entry: dict, tables: tuple[str, ...] = ()) -> None:
    path = project / "config.yaml"
    cfg = yaml.safe_load(path.read_text())
    cfg["models"][name] = entry
    for table in tables:
        cfg["tables"][table].append(name)
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))


def jobs_of(out: str) -> list[tuple[str, dict]]:
    """(rule, wildcards) of every job in a dry run's output."""
    jobs = []
    for block in re.split(r"^\s*(?:localrule|rule) ", out, flags=re.M)[1:]:
        rule = block.split(":", 1)[0]
        found = re.search(r"^\s+wildcards: (.*)$", block, re.M)
        jobs.append((rule, dict(kv.split("=", 1) for kv in found[1].split(", ")) if found else {}))
    return jobs


@pytest.fixture
def extended(smoke_project, tmp_path):
    """A copy of the finished smoke build with the toy family's module in it."""
    project = tmp_path / "project"
    shutil.copytree(smoke_project, project, symlinks=True)
    (project / "swm/models/linear.py").write_text(LINEAR)
    return project


def test_a_new_family_plans_its_jobs_and_the_tables_that_gain_it_only(extended):
    add_model(extended, "linear", {"kind": "linear", "epochs": 2}, tables=("ladder",))
    done = snakemake(extended, *SMOKE, "-n")
    assert "warning" not in done.stderr, done.stderr
    jobs = jobs_of(done.stdout)
    assert {(rule, w.get("model")) for rule, w in jobs if rule in ("train", "evaluate")} == {
        ("train", "linear"),
        ("evaluate", "linear"),
    }
    assert [w["table"] for rule, w in jobs if rule == "table"] == ["ladder"]
    # the macros, the comparison and the claims read the ladder's metrics; the report every table;
    # the pictures of the verdicts follow the claims
    assert sorted(rule for rule, _ in jobs if rule not in ("train", "evaluate", "table")) == [
        "all",
        "claims",
        "compare",
        "forest",
        "heatmap",
        "numbers",
        "reproduction",
        "robustness",
    ]
    # and it really trains (with the thresholds its family declares it takes) and takes its rung
    snakemake(extended, *SMOKE, "tables/ladder.tex")
    head = next(line for line in (extended / "tables/ladder.tex").read_text().splitlines() if "$N$" in line)
    assert head.rstrip("\\ ").split(" & ")[1:] == [
        "dense",
        "dense-residual",
        "\\textsc{oc-abs}",
        "\\textsc{oc-res}",
        "\\textbf{sparse}",
        "no-op",
        "linear",  # the default label of a model nobody styled
    ]


def test_a_model_no_target_reads_is_named_in_a_warning(extended):
    add_model(extended, "linear", {"kind": "linear", "epochs": 2})
    done = snakemake(extended, *SMOKE, "-n")
    warnings = [line for line in done.stderr.splitlines() if line.startswith("warning:")]
    assert warnings == [
        "warning: models.linear is trained by no target: no table or figure reads it (add it to a list of "
        "config tables, or to what a table reads: swm/results/outputs.py)"
    ]
    assert not any(w.get("model") == "linear" for _, w in jobs_of(done.stdout))


def test_a_constructor_that_rejects_what_its_model_records_fails_before_training(extended):
    # residual is recorded in the model's config (UngatedModel) but not taken back
    (extended / "swm/models/linear.py").write_text(
        LINEAR.replace(", residual: bool = True)", ")").replace("residual=residual", "residual=True")
    )
    add_model(extended, "linear", {"kind": "linear", "epochs": 2}, tables=("ladder",))
    done = snakemake(extended, *SMOKE, "results/models/linear/N3/seed0/model.pt", check=False)
    assert done.returncode != 0
    log = (extended / "logs/train/linear_N3.log").read_text()
    command, *error = log.strip().splitlines()  # the job's command, then one line
    assert command.startswith(f"{COMMAND_MARK} python -m swm train "), log
    assert error == [
        "error: swm.models.linear: build(n, **options) rejects the options its model records in its config to "
        "be rebuilt (eps_xy, eps_yaw, residual): LinearModel.__init__() got an unexpected keyword argument "
        "'residual'; its constructor must take each of them as a keyword option"
    ], log
    assert not (extended / "logs/train/linear_N3.log").read_text().count("epoch ")


def test_a_family_module_without_build_or_a_declaration_fails_naming_it(tmp_path):
    project = copy_project(tmp_path)
    module = project / "swm/models/linear.py"
    module.write_text(LINEAR.split("\n\ndef build")[0] + "\n")
    done = python_in(project, "from swm.models import build_model\nbuild_model('linear', 3, {})")
    assert done.stderr.strip().splitlines()[-1] == (
        "swm.models.FamilyError: swm.models.linear: a model family module needs a function "
        "build(n, **options); it has none"
    )
    module.write_text(LINEAR.replace('"thresholds": True, ', ""))
    done = snakemake(project, "-n", check=False)
    assert done.returncode == 1
    assert [line for line in done.stderr.splitlines() if line.startswith("error:")] == [
        "error: swm.models.linear: FAMILY: 'thresholds' is a required property"
        " (swm.models.FAMILY_SCHEMA describes each field)"
    ]


def test_an_unknown_option_of_a_kind_fails_the_config_check_naming_the_kinds_that_take_it(tmp_path):
    project = copy_project(tmp_path)
    (project / "swm/models/linear.py").write_text(LINEAR)
    add_model(project, "linear", {"kind": "linear", "epochs": 2, "hidden": 8}, tables=("ladder",))
    done = snakemake(project, "-n", check=False)
    assert [line for line in done.stderr.splitlines() if line.startswith("error:")] == [
        "error: config key models.linear.hidden: only dense, oc and sparse models take a hidden width"
    ]


def test_a_checkpoint_its_family_cannot_rebuild_says_so_not_retrain(tmp_path):
    model = build_model("dense", 3, {"eps_xy": 1e-3, "eps_yaw": 1e-2, "hidden": 4})
    model.config["width"] = 4  # a key its constructor does not take
    path = tmp_path / "model.pt"
    checkpoint.save(path, model, {"verb": "train"})
    with pytest.raises(ArtifactError) as err:
        checkpoint.load(path)
    assert str(err.value).startswith(
        f"{path}: cannot rebuild its model from its config: swm.models.dense: build(n, **options) rejects the "
        "options its model records in its config to be rebuilt"
    )
    assert "retrain" not in str(err.value)
    good = build_model("dense", 3, {"eps_xy": 1e-3, "eps_yaw": 1e-2, "hidden": 4})
    checkpoint.save(tmp_path / "good.pt", good, {"verb": "train"})
    assert checkpoint.load(tmp_path / "good.pt")[0].config == good.config  # one it can rebuild loads


def test_an_unstyled_model_gets_a_default_label_colour_and_macro_stem():
    from swm.render import style
    from swm.render.registry import DEFAULT_COLOURS, label, text, use
    from swm.results.macros import macro_stem

    use({"dense": {"label": "dense", "colour": "#d62728"}})

    assert label("my_linear") == "my\\_linear" and text("my_linear") == "my_linear"
    assert macro_stem("my_linear2.5") == "MyLinearTwoFive" and re.fullmatch(r"[A-Za-z]+", macro_stem("a_b.c9"))
    assert style.colour("my_linear") in DEFAULT_COLOURS
    assert style.colour("my_linear") == style.colour("my_linear")  # picked by name, the same every run
    assert label("dense") == "dense" and style.colour("dense") == "#d62728"  # a styled one as its style says
