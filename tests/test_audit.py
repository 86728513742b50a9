"""`python -m swm audit` on the smoke build: a clean chain passes, each kind of tampering
fails naming the file it touched. Tampering happens in a copy of the built project."""

import json
import shlex
import shutil
import subprocess
import sys

import pytest

from conftest import numbers_args, run_env, swm_cli
from fixtures.metrics import make_metrics

CELL = ("tables/headline.tex", "--row", "N=3", "--col", "sparse F1")
COMPARED = ("tables/comparison.tex", "--row", "Table I: sparse F1, N=3", "--col", "ours")
SPARSE = "results/metrics/onestep/sparse/N3/seed0.json"
CHECKPOINT = "results/models/sparse/N3/seed0/model.pt"
FIGURE = "figures/worldmodel.pdf"
SERIES = (FIGURE, "--row", "(a) rollout N=3", "--col", "sparse")
ROLLOUT = "results/metrics/rollout/sparse/N3/seed0.json"


@pytest.fixture
def project(smoke_project, tmp_path):
    """A copy of the built smoke project to tamper with."""
    return shutil.copytree(smoke_project, tmp_path / "project", symlinks=True)


def audit(project, *args):
    return swm_cli(project, "audit", *args, check=False)


def stale(done) -> str:
    assert done.returncode == 1, done.stdout + done.stderr
    return done.stdout + done.stderr


def test_all_is_clean_after_a_build(smoke_project):
    done = audit(smoke_project, "--all", "--recompute")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "clean" in done.stdout


def test_a_cell_is_traced_to_metrics_checkpoint_split_and_episodes(smoke_project):
    done = audit(smoke_project, *CELL, "--recompute")
    assert done.returncode == 0, done.stdout + done.stderr
    out = done.stdout
    for path in (
        SPARSE,
        CHECKPOINT,
        "data/N3/seed0/train.parquet",
        "data/N3/seed0/val.parquet",
        "data/N3/seed0/test.parquet",
        "data/N3/seed0/split.json",
        "data/N3/seed0/episodes.parquet",
    ):
        assert path in out, path
    assert "detection.f1" in out and "best epoch" in out and "swm/models/sparse.py" in out
    assert "─ results/metrics/onestep/dense" not in out  # only what the cell reads in the tree


def test_a_figure_series_is_traced_to_the_metric_files_it_plots(smoke_project):
    report = json.loads(audit(smoke_project, *SERIES, "--json").stdout)
    inputs = report["artifacts"][FIGURE]["inputs"]
    every_seed = {i["path"] for i in inputs if i["path"].startswith("results/metrics/rollout/sparse/N3/")}
    [entry] = [n["entry"] for n in report["numbers"]]
    assert every_seed and {r["file"] for r in entry["reads"]} == every_seed == {ROLLOUT}  # the smoke DAG: one seed
    assert {r["field"] for r in entry["reads"]} == {"horizon", "l2.overall"} and entry["text"].startswith("x 1 2 3 ")
    out = audit(smoke_project, *SERIES).stdout
    assert out.startswith("series --row '(a) rollout N=3' --col 'sparse' = x 1 2 3 ")
    assert CHECKPOINT in out and "─ results/metrics/rollout/dense" not in out  # only what the series reads in the tree


def test_recompute_on_each_figure_is_clean_after_a_build(smoke_project):
    for name in ("worldmodel", "deadband", "qualitative"):
        done = audit(smoke_project, f"figures/{name}.pdf", "--recompute")
        assert done.returncode == 0, done.stdout + done.stderr
        series = json.loads((smoke_project / f"figures/{name}.pdf.lineage.json").read_text())["numbers"]
        assert len(series) >= 3 and done.stdout.count(": matches") == len(series), name
        assert "DIFFERS" not in done.stdout


def test_a_hand_edited_metric_file_a_figure_plots_is_named(project):
    path = project / ROLLOUT
    record = json.loads(path.read_text())
    record["l2"]["overall"][0] += 0.5
    path.write_text(json.dumps(record, indent=1))
    out = stale(audit(project, FIGURE))
    assert f"{ROLLOUT} changed since {FIGURE} was built" in out
    out = stale(audit(project, FIGURE, "--recompute"))
    flagged = [line for line in out.splitlines() if line.startswith("  STALE") and " plots " in line]
    assert len(flagged) == 1, flagged  # only the series that plots the edited field, not its movers
    assert flagged[0].startswith(f"  STALE {FIGURE}: series --row '(a) rollout N=3' --col 'sparse' plots 'x 1 2 3")
    assert "but its metric files give 'x 1 2 3" in flagged[0]


def test_a_pdf_changed_after_its_lineage_is_named(project):
    pdf = project / FIGURE
    pdf.write_bytes(pdf.read_bytes() + b"\n")
    message = f"{FIGURE} changed since its lineage {FIGURE}.lineage.json was written"
    assert message in stale(audit(project, FIGURE))
    assert message in stale(audit(project, "--all"))
    assert "worldmodel.png.lineage" not in stale(audit(project, "--all"))  # the PNG beside it has none of its own


def test_json_is_one_document_with_the_chain(smoke_project):
    report = json.loads(audit(smoke_project, *CELL, "--json").stdout)
    assert [n["name"] for n in report["numbers"]] == ["N=3 | sparse F1"]
    assert CHECKPOINT in report["artifacts"] and report["stale"] == []
    assert report["artifacts"][CHECKPOINT]["details"]["seed"] == 0
    generation = report["artifacts"]["data/N3/seed0/episodes.parquet"]["details"]["generation"]
    assert generation == "12 scripted episodes of up to 100 steps, seed 0"  # the smoke profile's stream


def test_a_ratio_macro_names_every_metric_file_it_reads(smoke_project):
    report = json.loads(audit(smoke_project, "\\SparseDenseLtwoRatioNThree", "--json").stdout)
    files = {r["file"] for r in report["numbers"][0]["entry"]["reads"]}
    assert files == {SPARSE, "results/metrics/onestep/dense/N3/seed0.json"}


def test_a_range_macro_names_every_metric_file_of_every_n(tmp_path):
    paths = sorted(str(p.relative_to(tmp_path)) for p in make_metrics(tmp_path / "metrics"))
    swm_cli(tmp_path, *numbers_args("tables/numbers.tex", {"objects": [3, 5]}, *paths))
    report = json.loads(audit(tmp_path, "SparseDenseLtwoRatioRange", "--json").stdout)
    files = {r["file"] for r in report["numbers"][0]["entry"]["reads"]}
    expected = {p for p in paths if "/onestep/" in p and ("/sparse/" in p or "/dense/" in p)}
    assert len(expected) == 12 and files == expected  # 2 models x 2 N x 3 seeds
    assert report["numbers"][0]["entry"]["of"] == ["SparseDenseLtwoRatioNThree", "SparseDenseLtwoRatioNFive"]


def test_a_hand_edited_metric_file_is_named(project):
    path = project / SPARSE
    record = json.loads(path.read_text())
    record["detection"]["f1"] = 0.999
    path.write_text(json.dumps(record, indent=1))
    out = stale(audit(project, *CELL))
    assert f"{SPARSE} changed since tables/headline.tex was built" in out
    assert f"{SPARSE} changed since" in stale(audit(project, "--all"))


def test_a_comparison_cell_is_traced_to_the_metric_files_it_reads(smoke_project):
    report = json.loads(audit(smoke_project, *COMPARED, "--json", "--recompute").stdout)
    (number,) = report["numbers"]
    assert number["recompute"]["ok"] and report["stale"] == []
    assert {(r["file"], r["field"]) for r in number["entry"]["reads"]} == {(SPARSE, "detection.f1")}
    assert CHECKPOINT in report["artifacts"]
    ratio = json.loads(
        audit(
            smoke_project,
            "tables/comparison.tex",
            "--row",
            "Table III: sparse vs dense (dense / sparse), N=3",
            "--col",
            "ours",
            "--json",
        ).stdout
    )["numbers"][0]["entry"]
    assert "SparseDenseRolloutRatio" in ratio["op"]
    assert {r["file"] for r in ratio["reads"]} == {
        f"results/metrics/rollout/{m}/N3/seed0.json" for m in ("sparse", "dense")
    }


@pytest.mark.parametrize("cell", [CELL, COMPARED], ids=["table", "comparison"])
def test_a_hand_edited_cell_fails_the_recompute(project, cell):
    artifact, _, row, _, col = cell
    tex, side = project / artifact, project / f"{artifact}.lineage.json"
    lineage = json.loads(side.read_text())
    entry = lineage["numbers"][f"{row} | {col}"]
    lines = tex.read_text().splitlines(keepends=True)
    assert entry["text"] in lines[entry["line"]]
    lines[entry["line"]] = lines[entry["line"]].replace(entry["text"], "$0.999$", 1)
    tex.write_text("".join(lines))
    # a careful forger also fixes the lineage's hash of the file: only the recompute sees it
    lineage["sha256"] = __import__("hashlib").sha256(tex.read_bytes()).hexdigest()
    side.write_text(json.dumps(lineage))
    assert audit(project, *cell).returncode == 0
    out = stale(audit(project, *cell, "--recompute"))
    assert f"{artifact}: cell --row '{row}' --col '{col}' prints '$0.999$'" in out
    assert "prints '$0.999$'" in stale(audit(project, "--all", "--recompute"))


def test_an_edited_table_without_a_fixed_lineage_is_named(project):
    tex = project / "tables/headline.tex"
    tex.write_text(tex.read_text().replace("\\bottomrule", "\\midrule\n\\bottomrule"))
    assert "tables/headline.tex changed since its lineage" in stale(audit(project, "--all"))


def test_a_split_replaced_by_another_is_named(project):
    split = project / "data/N3/seed0"
    train, val = (split / "train.parquet").read_bytes(), (split / "val.parquet").read_bytes()
    (split / "train.parquet").write_bytes(val)
    (split / "val.parquet").write_bytes(train)
    out = stale(audit(project, *CELL))
    assert f"data/N3/seed0/train.parquet changed since {CHECKPOINT} was built" in out
    assert "data/N3/seed0/val.parquet changed since" in out


def test_a_split_replaced_by_another_seeds_is_named(project, tmp_path):
    other = tmp_path / "seed1"  # the same episodes split under seed 1, as a seed-1 build would have it
    swm_cli(
        project,
        "split",
        "data/N3/seed0/episodes.parquet",
        "--seed",
        "1",
        "--config",
        '{"fractions": [0.8, 0.1, 0.1]}',
        *(arg for name in ("train", "val", "test") for arg in (f"--{name}", str(other / f"{name}.parquet"))),
        "--meta",
        str(other / "split.json"),
    )
    test = project / "data/N3/seed0/test.parquet"
    assert test.read_bytes() != (other / "test.parquet").read_bytes()
    test.write_bytes((other / "test.parquet").read_bytes())
    out = stale(audit(project, *CELL))
    assert f"data/N3/seed0/test.parquet changed since {SPARSE} was built" in out


def test_a_model_module_edited_after_training_is_named(project):
    module = project / "swm/models/sparse.py"
    module.write_text(module.read_text() + "\n_EDITED = True\n")
    out = stale(audit(project, *CELL))
    assert f"swm/models/sparse.py differs from the version that trained {CHECKPOINT}" in out
    brief = stale(audit(project, *CELL, "--brief"))  # the code files listed only where they differ
    assert [ln for ln in brief.splitlines() if "swm/models/sparse.py" in ln and "DIFFERS (now" in ln]
    assert "swm/models/base.py" in out and "swm/models/base.py" not in brief
    comment_only = project / "swm/models/dense.py"
    comment_only.write_text(comment_only.read_text() + "\n# a comment changes no fingerprint\n")
    assert "swm/models/dense.py" not in stale(audit(project, "--all"))


def test_a_removed_or_truncated_provenance_is_named(project):
    numbers = project / "tables/numbers.tex"
    numbers.write_text("".join(ln for ln in numbers.read_text().splitlines(True) if not ln.startswith("% ")))
    headline = project / "tables/headline.tex"
    lines = headline.read_text().splitlines(True)
    headline.write_text("".join(lines[:5] + lines[[i for i, ln in enumerate(lines) if ln.startswith("% ")][-1] + 1 :]))
    checkpoint = project / CHECKPOINT
    checkpoint.write_bytes(checkpoint.read_bytes()[:1000])
    out = stale(audit(project, "--all"))
    assert "tables/numbers.tex: carries no swm provenance" in out
    assert "tables/headline.tex: provenance is not valid JSON" in out
    assert f"{CHECKPOINT}: not a readable checkpoint" in out
    assert "tables/numbers.tex: carries no swm provenance" in stale(audit(project, "\\SparseDenseLtwoRatioNThree"))


def test_the_answer_does_not_depend_on_workflow_state(project):
    before = audit(project, *CELL, "--json").stdout
    shutil.rmtree(project / ".snakemake")
    assert audit(project, *CELL, "--json").stdout == before


def test_a_cell_that_is_not_there_names_the_nearest_rows_or_the_columns(smoke_project):
    done = audit(smoke_project, "tables/comparison.tex", "--row", "Table I: sparse F1, N=4", "--col", "ours")
    assert done.returncode == 1
    assert "tables/comparison.tex: no row 'Table I: sparse F1, N=4'" in done.stderr
    assert "--row 'Table I: sparse F1, N=3'" in done.stderr
    done = audit(smoke_project, *CELL[:3], "--col", "sparse F2")
    assert done.returncode == 1 and "no column 'sparse F2' in row 'N=3'; columns: " in done.stderr
    assert "--col 'sparse F1'" in done.stderr and "--col 'dense L2'" in done.stderr


def test_a_reader_that_stops_early_is_no_error(smoke_project):
    # the whole tree as JSON is far more than a pipe holds, so the writer meets the closed pipe
    done = subprocess.run(
        f"{shlex.quote(sys.executable)} -m swm audit --all --json | head -1",
        shell=True,
        cwd=smoke_project,
        env=run_env(),
        capture_output=True,
        text=True,
    )
    assert done.stdout == "{\n"
    assert done.stderr == ""  # no BrokenPipeError traceback


def test_a_record_that_lacks_fields_is_named_not_a_crash(project):
    path = project / ROLLOUT
    metric = json.loads(path.read_text())
    metric["provenance"] = {"verb": "rollout"}
    path.write_text(json.dumps(metric))
    out = stale(audit(project, ROLLOUT))
    assert (
        f"{ROLLOUT}: provenance lacks args, config, inputs, code, environment, git, versions; rebuild it with its rule"
        in out
    )
