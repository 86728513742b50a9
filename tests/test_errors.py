"""Every bad input a verb can be given, tried as a new user would on the smoke tree: the real
`python -m swm ...` in a subprocess, exit code 1, one line on stderr naming the file or key,
no traceback, nothing written."""

import json

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq
import pytest
import torch

from conftest import MACROS_FILE, eval_args, swm_cli

SPARSE = "results/models/sparse/N3/seed0/model.pt"
TEST = "data/N3/seed0/test.parquet"
ONESTEP = {"split": "test", "subset": "hard", "upright_tilt_deg": 10}


def fails_naming(project, out, needle, *args):
    """Run the verb; it must fail with exactly one line that contains ``needle`` and write nothing to ``out``."""
    done = swm_cli(project, *args, check=False)
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 1, (done.returncode, done.stderr)
    assert len(lines) == 1 and lines[0].startswith("error: ") and needle in lines[0], done.stderr
    assert "Traceback" not in done.stderr
    assert not out.exists(), out
    return lines[0]


def onestep(ckpt, data, out, cfg=ONESTEP):
    return eval_args("onestep", ckpt, data, cfg, out)


def train_config(project) -> str:
    return json.dumps(
        json.loads((project / "results/models/dense/N3/seed0/curve.json").read_text())["provenance"]["config"]
    )


def train(project, data, out, n=3, cfg=None):
    return (
        "train",
        "--n",
        str(n),
        "--seed",
        "0",
        "--name",
        "dense",
        "--config",
        cfg or train_config(project),
        "--train",
        str(data),
        "--val",
        "data/N3/seed0/val.parquet",
        "--out",
        str(out),
        "--curve",
        str(out.with_suffix(".json")),
    )


def table(name, out, *inputs):
    """`swm table NAME` words: the table of the metric files ``inputs``, no settings, into ``out``."""
    return ("table", name, "--out", str(out), "--config", "{}", *map(str, inputs))


def rows_of(project, tmp_path, name, keep):
    """A copy of the test split (its swm metadata kept) with only the rows ``keep(table)`` selects."""
    table = pq.read_table(project / TEST)
    path = tmp_path / name
    pq.write_table(table.filter(keep(table)).replace_schema_metadata(table.schema.metadata), path)
    return path


@pytest.fixture(scope="module")
def n5_data(smoke_project, tmp_path_factory):
    """A few N=5 transitions made by the generate verb."""
    from swm import config

    study = config.load_study()
    cfg = config.generation(study, 5, [{"policy": "scripted", "seed": 0, "episodes": 3, "max_steps": 30}])
    path = tmp_path_factory.mktemp("n5") / "n5.parquet"
    swm_cli(smoke_project, "generate", "--n", "5", "--config", json.dumps(cfg), "--out", str(path))
    return path


def test_a_missing_file(smoke_project, tmp_path):
    out = tmp_path / "o.json"
    fails_naming(smoke_project, out, f"{tmp_path}/none.pt: file not found", *onestep(tmp_path / "none.pt", TEST, out))
    fails_naming(
        smoke_project, out, f"{tmp_path}/none.parquet: file not found", *onestep(SPARSE, tmp_path / "none.parquet", out)
    )


def test_a_truncated_checkpoint(smoke_project, tmp_path):
    cut = tmp_path / "cut.pt"
    cut.write_bytes((smoke_project / SPARSE).read_bytes()[:2000])
    out = tmp_path / "o.json"
    fails_naming(smoke_project, out, f"{cut}: not a readable checkpoint", *onestep(cut, TEST, out))


def test_parquet_given_as_checkpoint(smoke_project, tmp_path):
    out = tmp_path / "o.json"
    fails_naming(smoke_project, out, f"{TEST}: not a readable checkpoint", *onestep(TEST, TEST, out))


def test_checkpoint_given_as_data(smoke_project, tmp_path):
    out = tmp_path / "o.json"
    fails_naming(smoke_project, out, f"{SPARSE}: not a readable Parquet file", *onestep(SPARSE, SPARSE, out))


def test_checkpoint_given_as_metrics(smoke_project, tmp_path):
    out = tmp_path / "t.tex"
    fails_naming(smoke_project, out, f"{SPARSE}: not valid JSON", *table("headline", out, SPARSE))


def test_json_of_another_kind_given_to_a_table(smoke_project, tmp_path):
    out = tmp_path / "t.tex"
    rollout = "results/metrics/rollout/sparse/N3/seed0.json"
    fails_naming(
        smoke_project,
        out,
        f"no onestep metrics for model 'sparse' at any N among the inputs "
        f"(have onestep: none; the inputs are rollout files (e.g. {rollout}))",
        *table("headline", out, rollout),
    )
    curve = "results/models/sparse/N3/seed0/curve.json"
    fails_naming(smoke_project, out, f"{curve}: unknown metric kind 'curve'", *table("headline", out, curve))


def test_a_metric_file_missing_a_field_a_table_needs(smoke_project, tmp_path):
    record = json.loads((smoke_project / "results/metrics/onestep/sparse/N3/seed0.json").read_text())
    del record["l2"]
    path = tmp_path / "seed0.json"
    path.write_text(json.dumps(record))
    out = tmp_path / "t.tex"
    fails_naming(
        smoke_project, out, f"{path}: missing field(s) l2 of a 'onestep' file", *table("oraclegate", out, path)
    )


@pytest.mark.parametrize("verb", ["onestep", "rollout"])
def test_a_checkpoint_for_another_object_count(smoke_project, tmp_path, n5_data, verb):
    out = tmp_path / "o.json"
    cfg = {
        "onestep": ONESTEP,
        "rollout": {"horizon": 3, "eps_xy": 1e-3, "eps_yaw": 1e-2, "subset": "all", "upright_tilt_deg": 10},
    }[verb]
    needle = f"{n5_data}: has N=5 objects, but {SPARSE} is a sparse model for N=3 only"
    fails_naming(smoke_project, out, needle, *eval_args(verb, SPARSE, n5_data, cfg, out))


def test_training_on_data_of_another_object_count(smoke_project, tmp_path):
    out = tmp_path / "m.pt"
    fails_naming(
        smoke_project,
        out,
        "data/N3/seed0/train.parquet: has N=3 objects, but --n is 5",
        *train(smoke_project, "data/N3/seed0/train.parquet", out, n=5),
    )


@pytest.mark.parametrize("edit", ["layout", "kind"])
def test_a_checkpoint_whose_model_does_not_fit_this_code(smoke_project, tmp_path, edit):
    """Weights for another state layout (here: another N's width) or a model kind this code lacks."""
    payload = torch.load(smoke_project / SPARSE, weights_only=True)
    payload["model_config"] = {**payload["model_config"], **({"n": 5} if edit == "layout" else {"kind": "banana"})}
    bad = tmp_path / "bad.pt"
    torch.save(payload, bad)
    out = tmp_path / "o.json"
    fails_naming(smoke_project, out, f"{bad}: its model", *onestep(bad, TEST, out))


@pytest.mark.parametrize(
    "cfg,needle",
    [
        ({"subset": "hard"}, "--config of onestep: 'split' is a required property"),
        (
            {"split": 3, "subset": "hard", "upright_tilt_deg": 10},
            "--config of onestep key split: 3 is not one of ['train', 'val', 'test']",
        ),
        ({**ONESTEP, "horizon": 3}, "--config of onestep: Additional properties"),
    ],
)
def test_an_evaluation_config_slice_missing_a_key_or_of_the_wrong_type(smoke_project, tmp_path, cfg, needle):
    out = tmp_path / "o.json"
    fails_naming(smoke_project, out, needle, *onestep(SPARSE, TEST, out, cfg))


def test_a_training_config_slice_with_a_wrong_value(smoke_project, tmp_path):
    cfg = json.loads(train_config(smoke_project))
    cfg["model"]["epochs"] = "25"
    out = tmp_path / "m.pt"
    fails_naming(
        smoke_project,
        out,
        "--config of train key model.epochs: '25' is not of type 'integer'",
        *train(smoke_project, "data/N3/seed0/train.parquet", out, cfg=json.dumps(cfg)),
    )
    del cfg["training"]
    fails_naming(
        smoke_project,
        out,
        "--config of train: 'training' is a required property",
        *train(smoke_project, "data/N3/seed0/train.parquet", out, cfg=json.dumps(cfg)),
    )


def test_a_split_config_slice_of_the_wrong_type(smoke_project, tmp_path):
    outs = {name: tmp_path / f"{name}.parquet" for name in ("train", "val", "test")}
    fails_naming(
        smoke_project,
        outs["train"],
        "--config of split key fractions: 'abc' is not of type 'array'",
        "split",
        "data/N3/seed0/episodes.parquet",
        "--seed",
        "0",
        "--config",
        '{"fractions": "abc"}',
        *(f"--{k}={v}" for k, v in outs.items()),
        "--meta",
        str(tmp_path / "split.json"),
    )


def test_an_empty_split(smoke_project, tmp_path):
    empty = rows_of(smoke_project, tmp_path, "empty.parquet", lambda t: pc.less(t.column("step"), 0))
    out = tmp_path / "o.json"
    fails_naming(smoke_project, out, f"{empty}: no transitions in subset 'hard'", *onestep(SPARSE, empty, out))
    fails_naming(
        smoke_project,
        tmp_path / "train.parquet",
        f"{empty}: no transitions to split",
        "split",
        str(empty),
        "--seed",
        "0",
        "--config",
        '{"fractions": [0.8, 0.1, 0.1]}',
        *(f"--{k}={tmp_path / k}.parquet" for k in ("train", "val", "test")),
        "--meta",
        str(tmp_path / "split.json"),
    )


def test_a_split_without_hard_transitions(smoke_project, tmp_path):
    easy = rows_of(smoke_project, tmp_path, "easy.parquet", lambda t: pc.invert(t.column("hard")))
    out = tmp_path / "m.pt"
    fails_naming(smoke_project, out, f"{easy}: no transitions in subset 'hard'", *train(smoke_project, easy, out))
    out = tmp_path / "o.json"
    fails_naming(
        smoke_project,
        out,
        f"{easy}: no transitions in subset 'hard'",
        *eval_args("efficiency", SPARSE, easy, {"subset": "hard"}, out),
    )


def test_every_verb_with_a_config_has_a_slice_in_the_schema():
    from swm.cli import verb_parser
    from swm.verbs import VERBS
    from swm.config import schema

    slices = schema()["$defs"]["slices"]  # the metric kinds' made from their declarations
    for name in VERBS:
        takes_config = any(a.dest == "config" for a in verb_parser(name)._actions)
        assert takes_config == (name in slices), name


def test_a_missing_input_of_a_render_verb(smoke_project, tmp_path):
    out = tmp_path / "c.tex"
    fails_naming(
        smoke_project,
        out,
        f"{tmp_path}/paper.yaml: file not found",
        "compare",
        "--paper",
        str(tmp_path / "paper.yaml"),
        "--macros",
        MACROS_FILE,
        "--out",
        str(out),
        "--config",
        '{"seeds": [0]}',
        "results/metrics/onestep/sparse/N3/seed0.json",
    )
    fails_naming(
        smoke_project, out, f"{tmp_path}/seed0.json: file not found", *table("headline", out, tmp_path / "seed0.json")
    )
    numbers = ("numbers", "--macros", str(tmp_path / "macros.yaml"), "--out", str(out), "--config", "{}")
    fails_naming(
        smoke_project,
        out,
        f"{tmp_path}/macros.yaml: file not found",
        *numbers,
        "results/metrics/onestep/sparse/N3/seed0.json",
    )


def with_values(project, tmp_path, source, name, column, row, value):
    """A copy of ``source`` (its swm metadata kept) with ``column`` of ``row`` set to ``value``
    (every entry of a fixed-size list column)."""
    table = pq.read_table(project / source)
    values = table.column(column).to_pylist()
    values[row] = [value] * len(values[row]) if isinstance(values[row], list) else value
    field = table.schema.field(column)
    changed = table.set_column(table.schema.get_field_index(column), field, pa.array(values, type=field.type))
    path = tmp_path / name
    pq.write_table(changed.replace_schema_metadata(table.schema.metadata), path)
    return path


def test_a_non_finite_number_in_a_split(smoke_project, tmp_path):
    table = pq.read_table(smoke_project / TEST)
    row = table.column("hard").to_pylist().index(True)  # a row the hard subset keeps
    episode, step = table.column("episode")[row].as_py(), table.column("step")[row].as_py()
    nan = with_values(smoke_project, tmp_path, TEST, "nan.parquet", "state", row, float("nan"))
    out = tmp_path / "o.json"
    fails_naming(
        smoke_project,
        out,
        f"{nan}: column 'state' holds nan at episode {episode}, step {step}",
        *onestep(SPARSE, nan, out),
    )
    inf = with_values(smoke_project, tmp_path, TEST, "inf.parquet", "reward", row + 1, float("inf"))
    fails_naming(smoke_project, out, f"{inf}: column 'reward' holds inf at episode", *onestep(SPARSE, inf, out))


def test_a_simulation_that_blows_up_is_not_written(tmp_path):
    from swm import config

    study = config.load_study()
    study["env"]["timestep"] = 1.0  # far past what the contacts and the actuator gain can take
    cfg = config.generation(study, 3, [{"policy": "scripted", "seed": 4, "episodes": 2, "max_steps": 20}])
    out = tmp_path / "data" / "episodes.parquet"
    # run where MuJoCo may leave its MUJOCO_LOG.TXT; before the error line come the progress bar and MuJoCo's warning
    done = swm_cli(tmp_path, "generate", "--n", "3", "--config", json.dumps(cfg), "--out", str(out), check=False)
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith("error: generation of N=3, stream seed 4: episode 0 went unstable at step "), line
    assert "nothing written; try a smaller env.timestep" in line
    assert not out.parent.exists()  # not even its folder: nothing was written


PLANNED = "results/planning/dense_planning/seed0"


def planstats(project, out, episodes=(f"{PLANNED}/episodes0-1.parquet", f"{PLANNED}/episodes1-2.parquet")):
    timing = [f"results/plantime/dense_planning/seed0/episodes{part}.json" for part in ("0-1", "1-2")]
    cfg = json.loads((project / "results/metrics/planning/dense_planning/N3/seed0.json").read_text())
    return (
        "planstats",
        "--episodes",
        *map(str, episodes),
        "--timing",
        *timing,
        "--condition",
        "dense_planning",
        "--n",
        "3",
        "--seed",
        "0",
        "--config",
        json.dumps(cfg["provenance"]["config"]),
        "--out",
        str(out),
        "--out-timing",
        str(out.with_name("timing.json")),
    )


def test_planstats_takes_its_episode_files_as_they_are(smoke_project, tmp_path):
    """The check the failing cases below are measured against: the files as `plan` wrote them pass."""
    out = tmp_path / "planning.json"
    swm_cli(smoke_project, *planstats(smoke_project, out))
    assert json.loads(out.read_text())["episodes"] == 2


def test_planstats_episode_files_missing_a_column_or_of_another_condition(smoke_project, tmp_path):
    first = f"{PLANNED}/episodes0-1.parquet"
    table = pq.read_table(smoke_project / first)
    older = tmp_path / "older.parquet"
    pq.write_table(table.drop_columns(["initial_distance"]), older)
    out = tmp_path / "planning.json"
    fails_naming(
        smoke_project,
        out,
        f"{older}: no column initial_distance (written by an older `plan`: rerun it)",
        *planstats(smoke_project, out, [older]),
    )
    for column, value in (("condition", "oracle"), ("seed", 1)):
        other = with_values(smoke_project, tmp_path, first, f"{column}.parquet", column, 0, value)
        fails_naming(
            smoke_project,
            out,
            f"{other}: episodes of another condition or seed than dense_planning seed 0",
            *planstats(smoke_project, out, [other]),
        )


def test_planstats_given_an_episode_twice(smoke_project, tmp_path):
    first = f"{PLANNED}/episodes0-1.parquet"
    out = tmp_path / "planning.json"
    fails_naming(
        smoke_project,
        out,
        f"{first}, {first}: an episode appears twice",
        *planstats(smoke_project, out, [first, first]),
    )


def test_planstats_with_a_non_finite_distance(smoke_project, tmp_path):
    nan = with_values(
        smoke_project, tmp_path, f"{PLANNED}/episodes0-1.parquet", "nan.parquet", "final_distance", 0, float("nan")
    )
    out = tmp_path / "planning.json"
    fails_naming(
        smoke_project,
        out,
        f"{out}: field final_distance is nan, not a number JSON can hold",
        *planstats(smoke_project, out, [nan]),
    )
