"""Render stage: tables, macros and figures formatted from hand-made metric files
(``tests/fixtures/metrics.py``), whose means and sample std are known, plus a one-seed case.
"""

from __future__ import annotations

import hashlib
import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from conftest import MACROS_FILE, numbers_args, swm_cli
from fixtures.metrics import (
    DEADBAND_CFG,
    FIXTURE_TABLES,
    HORIZONS,
    LISTED,
    NS,
    NUMBERS_CFG,
    ONESTEP,
    PLAN_CFG,
    QUAL_CFG,
    ROLLOUT,
    SEEDS,
    STUDY,
    make_metrics,
    make_planning,
    onestep,
    planning_record,
    table_cfg,
    write,
)

from swm.declared import DeclarationError
from swm.errors import ArtifactError, PipelineError
from swm import config as swm_config
from swm.render import numbers, tables
from swm.results import outputs, reads
from swm.results import quantities
from swm.results.macros import expand
from swm.results.latex import cell, integer, pm

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def metrics(tmp_path) -> list[Path]:
    return make_metrics(tmp_path / "metrics")


def table_text(name: str, paths: list[str], prov: dict, cfg: dict | None = None) -> str:
    return tables.rendered({"name": name, "metrics": paths}, cfg or {}, lambda: prov)[0]


def numbers_text(paths: list[str], cfg: dict, prov: dict) -> str:
    return numbers.rendered({"metrics": paths, "macros": MACROS_FILE}, cfg, lambda: prov)[0]


def render_table(name: str, paths: list[Path]) -> str:
    return table_text(name, sorted(map(str, paths)), {"verb": "table"}, PLAN_CFG.get(name))


def body_rows(tex: str) -> list[str]:
    r"""Data rows of a rendered tabular (between \midrule and \bottomrule, rules and block titles dropped)."""
    inner = tex.split("\\midrule", 1)[1].split("\\bottomrule")[0]
    return [line for line in inner.splitlines() if line.endswith("\\\\") and "multicolumn" not in line]


def caption(tex: str) -> str:
    return re.search(r"\\caption\{(.*)\}\n\\label", tex).group(1)


def macros(text: str) -> dict[str, str]:
    return dict(re.findall(r"^\\newcommand\{\\([A-Za-z]+)\}\{(.*)\}$", text, flags=re.M))


# ---------------------------------------------------------------- cells


def test_cells_mean_sample_std_and_single_seed():
    assert pm([0.846, 0.867, 0.888]) == "0.867 \\pm 0.021"  # sample std (ddof=1), not population
    assert cell([0.5]) == "$0.500$"  # one seed: the value alone, no fake ±0
    assert cell([0.1, 0.3], bold=True) == "$\\mathbf{0.200 \\pm 0.141}$"
    assert integer(6916) == "6\\,916" and integer(152576) == "152\\,576" and integer(916) == "916"


# ---------------------------------------------------------------- model registry


@pytest.mark.parametrize("verb", ["table", "figure"])
def test_declared_settings_come_from_the_study_config_and_fit_the_verbs_slice(verb):
    for name, (_, entry) in outputs.declared(f"{verb}s").items():
        cfg = json.loads(json.dumps(reads.config_of(f"{verb}s", name, STUDY)))  # as the rule passes it
        assert set(cfg) == {*entry.get("config", {}), "styles"}, name
        swm_config.check_slice(verb, cfg)  # and as the verb checks it


def test_outputs_read_what_they_declare_under_the_study_config():
    every = list(STUDY["objects"])
    assert reads.reads("tables", "headline", STUDY) == [
        ("onestep", ["sparse", "dense"], every),
        ("efficiency", ["sparse", "dense"], every),
    ]
    assert reads.reads("tables", "ladder", STUDY) == [  # the roles it names, then its rungs
        ("onestep", ["sparse", "noop"], every),
        ("onestep", STUDY["tables"]["ladder"], every),
    ]
    ((kind, sweep, objects),) = reads.reads("tables", "ablation", STUDY)
    assert sweep == list(swm_config.ablation_names(STUDY)) and objects == STUDY["ablation"]["objects"]
    paper = reads.reads("macros", "paper", STUDY)  # references followed
    assert all(read in paper for read in reads.reads("tables", "ladder", STUDY))
    names = list(outputs.declared("tables"))
    assert names[:2] == ["headline", "ladder"] and names[-1] == "rollout_diagnosis"  # tables.py's first


def test_a_bad_read_is_named_with_its_declaration():
    with pytest.raises(DeclarationError, match=r"^here: read 'tabel:x' is no KIND:NAME reference"):
        reads.resolve(["tabel:x"], STUDY, "here")
    with pytest.raises(PipelineError, match=r"^here: reads comes from config key tables.nope, which is not"):
        reads.resolve([["onestep", "tables.nope"]], STUDY, "here")
    with pytest.raises(DeclarationError, match=r"^no table 'nope' is declared \(there are: headline, ladder"):
        reads.reads("tables", "nope", STUDY)


def test_an_entry_that_does_not_fit_the_output_schema_is_named_with_its_module(monkeypatch):
    outputs.check_declarations()  # the tree's own fit
    bad = {"tables": {"x": ("swm.render.tables", {"reeds": [], "config": {"k": 1}})}}
    monkeypatch.setattr(outputs, "declared", lambda kind: bad.get(kind, {}))
    with pytest.raises(
        DeclarationError,
        match=r"^swm.render.tables: TABLES\['x'\] key config.k: 1 is not of type 'string'; Additional properties"
        r" are not allowed \('reeds' was unexpected\) \(swm.results.outputs.OUTPUT_SCHEMA describes each field\)$",
    ):
        outputs.check_declarations()


def test_a_setting_from_a_key_the_config_lacks_fails_naming_both():
    with pytest.raises(PipelineError, match=r"^figures.CONFIG x: floor comes from config key labels.nope, which"):
        swm_config.slice_for(STUDY, {"floor": "labels.nope"}, "figures.CONFIG x")
    assert swm_config.slice_for(STUDY, {"half": "env.table.half_size.1"}, "x") == {"half": 0.34}


def test_tables_and_figures_show_models_as_the_config_styles_them():
    from swm.render.registry import DEFAULT_COLOURS, STYLES, style, use
    from swm.results.macros import macro_stem

    styles = PLAN_CFG["ladder"]["styles"]
    assert styles["oc_abs"] == STUDY["models"]["oc_abs"]["style"] and "sparse_ls0.05" not in styles
    assert "styles" not in reads.config_of("macros", "paper", STUDY)  # macros show no model
    assert "style" not in swm_config.model_spec(STUDY, "oc_abs")  # no training reads it
    use(styles)
    assert style("oc_abs") == ("\\textsc{oc-abs}", "#8c564b", "oc-abs")
    assert STUDY["tables"] == LISTED
    assert style("linear_v2.x") == ("linear\\_v2.x", style("linear_v2.x").colour, "linear_v2.x")
    assert macro_stem("linear_v2.x") == "LinearVTwoX"
    assert style("linear_v2.x").colour in DEFAULT_COLOURS
    assert not set(DEFAULT_COLOURS) & {model.colour for model in STYLES.values()}


# ---------------------------------------------------------------- tables


def test_headline_cells_caption_and_provenance(metrics):
    tex = render_table("headline", metrics)
    assert body_rows(tex) == [
        "3 & $0.867 \\pm 0.021$ & $0.136 \\pm 0.046$ & $0.347 \\pm 0.004$ & $11.1\\times$ \\\\",
        "5 & $0.802 \\pm 0.004$ & $0.101 \\pm 0.004$ & $0.319 \\pm 0.004$ & $9.8\\times$ \\\\",
    ]
    text = caption(tex)
    assert "sample std over 3 seeds (0, 1, 2)" in text and "test split" in text and "hard subset" in text
    assert "\\label{tab:headline}" in tex and "\\toprule" in tex and "\\bottomrule" in tex


def test_provenance_header_is_the_json(metrics, tmp_path):
    out = tmp_path / "tables" / "headline.tex"
    swm_cli(tmp_path, "table", "headline", "--out", out, "--config", "{}", *metrics)
    lines = out.read_text().splitlines()
    header = [line[2:] for line in lines if line.startswith("% ")]
    assert lines[0] == "% {" and lines[len(header)] == "\\begin{table}[t]"
    prov = json.loads("\n".join(header))
    assert prov["verb"] == "table" and prov["args"]["name"] == "headline"
    assert sorted(prov["inputs"]) == sorted(map(str, metrics)) and "swm/render/tables.py" in prov["code"]


def test_each_provenance_format_is_read_back_as_its_writer_wrote_it(tmp_path):
    import pyarrow as pa

    from swm import provenance
    from swm.io import write_parquet
    from swm.render import style

    record = dict.fromkeys(provenance.FIELDS, {}) | {
        "verb": "test",
        "args": {"name": "a (b) \\ c -- d"},  # parentheses, a backslash and an HTML comment's end mark
        "inputs": {"x.json": "0" * 64},
    }
    write_parquet(tmp_path / "a.parquet", pa.table({"x": [1]}), "test", record)
    (tmp_path / "a.tex").write_text(provenance.latex_header(record) + "\\begin{table}\n")
    style.save(style.figure(1, 1), tmp_path / "a.pdf", "title", record)  # and a.png beside it
    (tmp_path / "a.html").write_text(provenance.html_comment(record) + "<table></table>\n")
    for name in ("a.parquet", "a.tex", "a.pdf", "a.png", "a.html"):
        assert provenance.read(tmp_path / name) == record, name


def test_single_seed_shows_mean_alone(tmp_path):
    paths = make_metrics(tmp_path / "one", seeds=(0,), ns=(3,))
    tex = render_table("headline", paths)
    assert body_rows(tex) == ["3 & $0.846$ & $0.090$ & $0.343$ & $11.1\\times$ \\\\"]
    assert "1 seed (0)" in caption(tex) and "std" not in caption(tex)
    assert "1 seed (0)" in caption(render_table("efficiency", paths))


def test_caption_says_when_cells_have_different_seeds(metrics):
    kept = [p for p in metrics if "onestep/dense/N5/seed2" not in p.as_posix()]
    tex = render_table("headline", kept)
    assert "over 2--3 seeds per cell (seeds 0, 1, 2)" in caption(tex)
    assert body_rows(tex)[1].split(" & ")[3] == "$0.317 \\pm 0.003$"  # dense N=5 from seeds 0, 1 only


def test_every_table_is_a_complete_labelled_float(metrics):
    for name in FIXTURE_TABLES:
        tex = render_table(name, metrics)
        env = "table*" if name in ("ladder", "ablation") else "table"
        body = tex[tex.index("\\begin{") :]
        assert body.startswith(f"\\begin{{{env}}}") and body.rstrip().endswith(f"\\end{{{env}}}"), name
        assert f"\\label{{tab:{name}}}" in tex and "\\midrule" in tex, name
        if name not in ("planning", "planseed"):  # their seeds differ per condition or are columns
            assert "3 seeds (0, 1, 2)" in caption(tex), name


def test_ladder_blocks_and_bold_sparse(metrics):
    tex = render_table("ladder", metrics)
    head = tex.split("\\toprule")[1].split("\\midrule")[0]
    assert "\\textbf{sparse}" in head and head.index("dense-residual") < head.index("oc-abs")
    rows = body_rows(tex)
    assert len(rows) == 6  # overall, unchanged, F1 blocks x 2 N
    unchanged_n3 = rows[2].split(" & ")
    assert [c.split(" \\pm")[0].strip("$") for c in unchanged_n3[1:6]] == [
        "0.211",
        "0.150",
        "0.111",
        "0.086",
        "\\mathbf{0.001",
    ]
    assert rows[4].endswith("& -- \\\\")  # no-op has no F1


def test_efficiency_cells(metrics):
    rows = body_rows(render_table("efficiency", metrics))
    assert rows[0] == "3 & 6\\,916 & 76\\,809 & $11.1\\times$ & 39\\,936 & 152\\,576 & 0.19 / 0.04 \\\\"
    assert rows[1].startswith("5 & 8\\,452 & 82\\,959 & $9.8\\times$ & 81\\,920 & 164\\,864")


def test_ablation_reads_lambda_from_model_config(metrics):
    for path in metrics:
        if "sparse_ls0.5" in str(path):
            rec = json.loads(path.read_text())
            rec["model_config"]["lambda_s"] = 0.3
            path.write_text(json.dumps(rec))
    tex = render_table("ablation", metrics)
    rows = body_rows(tex)
    assert [r.split(" & ")[0] for r in rows] == ["0", "0.05", "0.2", "0.3", "1"]
    assert rows[3] == (
        "0.3 & $0.845 \\pm 0.004$ & $0.967 \\pm 0.004$ & $0.750 \\pm 0.004$ & "
        "$0.387 \\pm 0.004$ & $0.144 \\pm 0.004$ \\\\"
    )
    assert "$N{=}3$" in caption(tex)


def test_matched_and_oraclegate_cells(metrics):
    assert body_rows(render_table("matched", metrics))[1] == (
        "5 & $0.101 \\pm 0.004$ & $0.404 \\pm 0.004$ & $0.802 \\pm 0.004$ & $0.389 \\pm 0.004$ \\\\"
    )
    assert body_rows(render_table("oraclegate", metrics)) == [
        "3 & $0.312 \\pm 0.004$ & $0.314 \\pm 0.004$ & $0.348 \\pm 0.000$ \\\\",
        "5 & $0.426 \\pm 0.004$ & $0.432 \\pm 0.004$ & $0.446 \\pm 0.000$ \\\\",
    ]


def test_missing_model_fails_naming_table_model_and_n(metrics, tmp_path):
    kept = [p for p in metrics if "onestep/dense/N5" not in p.as_posix()]
    with pytest.raises(PipelineError, match=r"table headline: no onestep metrics for model 'dense' at N=5"):
        render_table("headline", kept)
    done = swm_cli(
        tmp_path, "table", "ladder", "--out", tmp_path / "x.tex", "--config", table_cfg("ladder"), *kept, check=False
    )
    assert done.returncode == 1 and not (tmp_path / "x.tex").exists()
    assert done.stderr.startswith("error: table ladder: no onestep metrics for model 'dense' at N=5")
    assert len(done.stderr.strip().splitlines()) == 1


def test_missing_field_and_duplicate_name_the_file(metrics, tmp_path):
    sparse = next(p for p in metrics if "onestep/sparse/N3/seed1" in p.as_posix())
    rec = json.loads(sparse.read_text())
    del rec["oracle_gate"]
    sparse.write_text(json.dumps(rec))
    with pytest.raises(ArtifactError, match=re.escape(f"{sparse}: missing field 'oracle_gate.l2_changed'")):
        render_table("oraclegate", metrics)
    copy = tmp_path / "copy.json"
    shutil.copy(sparse, copy)
    with pytest.raises(ArtifactError, match="same \\(kind, model, N, seed\\)"):
        render_table("headline", [*metrics, copy])


# ---------------------------------------------------------------- numbers


def test_numbers_macros_have_expected_values(metrics):
    found = macros(numbers_text(sorted(map(str, metrics)), NUMBERS_CFG, {"verb": "numbers"}))
    times = "\\ensuremath{\\times}"
    expected = {
        "SeedCount": "3",
        "SparseDenseLtwoRatioNThree": "2.6" + times,  # 0.347 / 0.136
        "SparseDenseLtwoRatioRange": "2.6--3.2" + times,  # 0.319 / 0.101 = 3.16
        "SparseDenseParamsRatioRange": "9.8--11.1" + times,
        "SparseDenseParamsRatioMax": "11.1",
        "SparseFoneRange": "0.802--0.867",
        "SparsePrecisionRange": "0.920--0.941",
        "SparseLtwoNFive": "0.101",
        "NoopLtwoNFive": "0.107",
        "SparseLtwoChangedNFive": "0.426",
        "NoopLtwoChangedNFive": "0.446",
        "SparseLtwoPmNThree": "\\ensuremath{0.136 \\pm 0.046}",
        "DenseLtwoUnchangedNThree": "0.211",
        "OcAbsLtwoUnchangedNThree": "0.111",
        "OcResLtwoUnchangedNThree": "0.086",
        "SparseLtwoUnchangedNThree": "0.001",
        "NoopLtwoUnwrappedNThree": "0.510",  # mean of 0.50, 0.51, 0.52
        "DenseLtwoChangedUnwrappedNFive": "0.700",
        "SparseDenseFlopsRatioNThree": "3.8" + times,
        "SparseDenseFlopsRatioNFive": "2.0" + times,
        "SparseDenseMatchedLtwoRatioRange": "2.7--4.0" + times,  # 0.363/0.136, 0.404/0.101
        "SparseOcResLtwoRatioRange": "1.7--1.7" + times,  # 0.225/0.136, 0.171/0.101
        "OcAbsDenseLtwoRatioNThree": "1.5" + times,  # 0.367/0.239, featurisation's step
        "OcResOcAbsLtwoRatioNThree": "1.1" + times,  # 0.239/0.221, the residual's
        "FeaturisationShareNThree": "51\\%",
        "FeaturisationShareRange": "51--57\\%",  # 0.108/0.211, 0.125/0.218
        "ResidualShareNThree": "7\\%",
        "ResidualShareNFive": "11\\%",  # 0.014/0.211, 0.023/0.218
        "OcParamMismatchMax": "0.04",  # 3 / 8452
        "AblationLambdaMinNThree": "0",
        "AblationLambdaMaxNThree": "1",
        "AblationPrecisionLambdaMinNThree": "0.941",
        "AblationPrecisionLambdaMaxNThree": "0.965",
        "AblationRecallLambdaMinNThree": "0.814",
        "AblationRecallLambdaMaxNThree": "0.705",
        "DenseResidualLtwoNThree": "0.250",
        "DenseResidualDenseLtwoRatioNThree": "1.4" + times,
    }
    assert {k: found.get(k) for k in expected} == expected
    assert all(re.fullmatch("[A-Za-z]+", name) for name in found)


def test_every_macro_has_a_lineage_plain_text_ones_too(metrics):
    paths = sorted(map(str, metrics))
    text, lineage, _ = numbers.rendered(
        {"metrics": paths, "macros": MACROS_FILE}, NUMBERS_CFG, lambda: {"verb": "numbers"}
    )
    found = macros(text)
    assert set(found) == set(lineage.numbers) and all(found[k] == e["text"] for k, e in lineage.numbers.items())
    seeds = lineage.numbers["SeedCount"]["reads"]
    assert {r["file"] for r in seeds} == {p for p in paths if "/onestep/" in p} and {r["field"] for r in seeds} == {
        "seed"
    }
    lam = lineage.numbers["AblationLambdaMaxNThree"]["reads"]
    assert {r["field"] for r in lam} == {"model_config.lambda_s"} and all("/sparse_ls1/N3/" in r["file"] for r in lam)
    _, planning, _ = numbers.rendered(
        {"metrics": planning_paths(metrics), "macros": MACROS_FILE}, {}, lambda: {"verb": "numbers"}
    )
    assert {r["field"] for r in planning.numbers["PlanEpisodesNThree"]["reads"]} == {"episodes"}


def test_macros_are_data_checked_against_their_schema():
    (ratio,) = expand(
        [{"name": "SparseDenseLtwoRatio", "format": "times", "ranged": True, "quantity": RATIO_SPEC}], "set"
    )
    assert (ratio.name, ratio.fmt, ratio.ranged) == ("SparseDenseLtwoRatio", "times", True)
    group = {"each": ["sparse", "oc_res"], "macros": [{"name": "{Model}Fone", "format": "value", "quantity": F1_SPEC}]}
    assert [q.name for q in expand([group], "set")] == ["SparseFone", "OcResFone"]
    with pytest.raises(PipelineError, match=r"^set, entry 0 key format: 'percent3' is not one of"):
        expand([{"name": "A", "format": "percent3", "quantity": RATIO_SPEC}], "set")
    with pytest.raises(PipelineError, match=r"^set, entry 0: a macro takes name, format, quantity; 'name' is"):
        expand([{"format": "value", "quantity": RATIO_SPEC}], "set")
    with pytest.raises(
        PipelineError, match=r"^set, entry 0 key macros.0: a macro takes name, format, quantity; 'format'"
    ):
        expand([{**group, "macros": [{"name": "{Model}Fone", "quantity": F1_SPEC}]}], "set")
    with pytest.raises(PipelineError, match=r"^set, macro A: quantity 'mean' takes model, field \(optional kind\)"):
        expand([{"name": "A", "format": "value", "quantity": {"of": "mean", "model": "sparse"}}], "set")


def macros_file_edited(path: Path, edit) -> str:
    """The project's macros file, edited by ``edit``, written at ``path``."""
    import yaml

    from swm.results import macros

    declared = yaml.safe_load((ROOT / macros.FILE).read_text())
    edit(declared)
    path.write_text(yaml.safe_dump(declared))
    return str(path)


def test_a_bad_entry_of_the_macros_file_fails_naming_the_file_and_the_entry(metrics, tmp_path):
    from swm.results import macros
    from swm.results.load import load

    m = load(sorted(map(str, metrics)), "numbers")
    entry = macros_file_edited(tmp_path / "entry.yaml", lambda d: d["per_n"]["paper"][3].update(format="percent3"))
    with pytest.raises(PipelineError, match=rf"^{entry}, macro set paper, entry 3 key format: 'percent3'"):
        macros.compute(m, NUMBERS_CFG, entry)
    section = macros_file_edited(tmp_path / "section.yaml", lambda d: d["planning"].pop("compared"))
    with pytest.raises(PipelineError, match=rf"^{section} key planning: planning takes conditions, compared"):
        macros.compute(m, NUMBERS_CFG, section)


def test_a_planning_macro_of_a_field_takes_the_fields_format():
    from swm.plan.stats import FIELDS
    from swm.results import macros

    fields = [e for e in macros.declared()["planning"]["conditions"] if e["quantity"]["of"] == "mean"]
    assert fields and all(e["format"] == FIELDS[e["quantity"]["field"]].format for e in fields)


def test_every_macro_set_of_the_macros_file_is_declared_and_every_count_of_a_study_is_named():
    from swm.results import macros

    per_n = [name for name, (_, entry) in outputs.declared("macros").items() if not entry.get("timed")]
    assert list(macros.declared()["per_n"]) == per_n  # what each reads is its declaration's
    objects = swm_config.schema()["properties"]["objects"]["items"]
    assert macros.COUNTS == range(objects["minimum"], objects["maximum"] + 1)


RATIO_SPEC = {"of": "ratio", "num": "dense", "den": "sparse", "field": "l2.overall"}
F1_SPEC = {"of": "mean", "field": "detection.f1"}


def test_numbers_skip_what_is_absent(tmp_path):
    paths = make_metrics(tmp_path / "one", seeds=(0,), ns=(3,))
    text = numbers_text(sorted(map(str, paths)), NUMBERS_CFG, {"verb": "numbers"})
    found = macros(text)
    assert found["SparseLtwoNThree"] == "0.090" and found["SparseLtwoPmNThree"] == "\\ensuremath{0.090}"
    assert found["SeedCount"] == "1"
    for name in ("SparseLtwoNFive", "SparseDenseLtwoRatioRange", "SparseDenseParamsRatioMin"):
        assert name not in found
        assert re.search(rf"^% skipped \\{name}: ", text, flags=re.M), name
    assert "needs N 5" in text and "model 'sparse' at N=5" in text


# ---------------------------------------------------------------- determinism and LaTeX


def test_tables_and_numbers_are_byte_identical_across_runs(metrics, tmp_path):
    jobs = [("table", name, "--out", f"tables/{name}.tex", "--config", table_cfg(name)) for name in FIXTURE_TABLES]
    jobs.append(tuple(numbers_args("tables/numbers.tex", {})))
    for job in jobs:
        out = tmp_path / job[job.index("--out") + 1]
        swm_cli(tmp_path, *job, *metrics)
        first = out.read_bytes()
        swm_cli(tmp_path, *job, *metrics)
        assert out.read_bytes() == first, job


@pytest.mark.parametrize("name,cfg", [("qualitative", QUAL_CFG), ("deadband", DEADBAND_CFG)])
def test_figures_pdf_and_png_with_provenance_byte_identical(metrics, tmp_path, name, cfg):
    from PIL import Image

    pdf, png = tmp_path / "figures" / f"{name}.pdf", tmp_path / "figures" / f"{name}.png"
    side = tmp_path / "figures" / f"{name}.pdf.lineage.json"
    swm_cli(tmp_path, "figure", name, "--out", pdf, "--config", cfg, *metrics)
    first = pdf.read_bytes(), png.read_bytes(), side.read_bytes()
    swm_cli(tmp_path, "figure", name, "--out", pdf, "--config", cfg, *metrics)
    assert (pdf.read_bytes(), png.read_bytes(), side.read_bytes()) == first
    assert first[0].startswith(b"%PDF") and first[1].startswith(b"\x89PNG")
    assert json.loads(first[2])["sha256"] == hashlib.sha256(first[0]).hexdigest()
    assert b"/Subject" in first[0] and b'"verb":"figure"' in first[0] and b"CreationDate" not in first[0]
    prov = json.loads(Image.open(png).info["Description"])
    assert prov["args"]["name"] == name and sorted(prov["inputs"]) == sorted(map(str, metrics))


def test_figure_errors_name_what_is_missing(metrics, tmp_path):
    done = swm_cli(
        tmp_path, "figure", "qualitative", "--out", tmp_path / "q.pdf", "--config", "{}", *metrics, check=False
    )
    assert done.returncode == 1 and "box_half_size, table_half" in done.stderr
    kept = [p for p in metrics if "onestep/sparse/N5" not in p.as_posix()]
    done = swm_cli(
        tmp_path, "figure", "deadband", "--out", tmp_path / "d.pdf", "--config", DEADBAND_CFG, *kept, check=False
    )
    assert done.returncode == 1 and "model 'sparse' at N=5" in done.stderr and not (tmp_path / "d.pdf").exists()
    done = swm_cli(tmp_path, "figure", "deadband", "--out", tmp_path / "d.pdf", "--config", "{}", *metrics, check=False)
    assert done.returncode == 1 and "--config needs paper_range" in done.stderr and not (tmp_path / "d.pdf").exists()


def test_generated_latex_compiles(metrics, tmp_path):
    pdflatex = shutil.which("pdflatex")
    if pdflatex is None:
        pytest.fail("pdflatex not found: run ./install.sh (it installs TeX Live with booktabs)")
    for name in FIXTURE_TABLES:
        swm_cli(tmp_path, "table", name, "--out", f"{name}.tex", "--config", table_cfg(name), *metrics)
    swm_cli(tmp_path, *numbers_args("numbers.tex", NUMBERS_CFG, *metrics))
    text = (
        "Sparse is \\SparseDenseLtwoRatioRange{} more accurate at \\SparseDenseParamsRatioRange{} fewer "
        "parameters; $L_2$ \\SparseLtwoPmNThree{} vs.\\ \\NoopLtwoNThree; shares \\FeaturisationShareRange; "
        "mismatch within \\OcParamMismatchMax\\%; parameters \\SparseParamsNThree; planning "
        "\\SparseContactSuccessPmNThree{} vs.\\ \\RandomSuccessNThree, "
        "weakest seed \\SparseContactSuccessSeedMinNThree.\n"
    )
    inputs = "\n".join(f"\\input{{{name}.tex}}" for name in FIXTURE_TABLES)
    doc = (
        "\\documentclass{article}\n\\usepackage{booktabs}\n\\usepackage{amsmath}\n\\input{numbers.tex}\n"
        f"\\begin{{document}}\n{text}{inputs}\n\\end{{document}}\n"
    )
    (tmp_path / "doc.tex").write_text(doc)
    done = subprocess.run(
        [pdflatex, "-interaction=nonstopmode", "-halt-on-error", "doc.tex"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stdout[-3000:]
    assert (tmp_path / "doc.pdf").stat().st_size > 0


# ---------------------------------------------------------------- paper comparison


def compared(metrics: list[Path], tmp_path: Path, paper: str, cfg: dict | None = None):
    """The paper comparison of ``metrics`` with a paper file of text ``paper``: its cells (at seeds
    0-2 unless ``cfg`` says), the groups read from the file, and the metrics loaded."""
    from swm.reproduction import compare
    from swm.results.load import load as load_metrics

    (tmp_path / "paper.yaml").write_text(paper)
    groups = compare.read_paper(str(tmp_path / "paper.yaml"))
    m = load_metrics(sorted(map(str, metrics)), "test")
    return list(compare.comparisons(m, groups, cfg or {"seeds": [0, 1, 2]}, MACROS_FILE)), groups, m


def test_comparison_puts_ours_beside_the_papers_numbers(metrics, tmp_path):
    from swm.reproduction import compare

    cells, groups, m = compared(
        metrics,
        tmp_path,
        "- table: Table I\n  seeds: all\n  rows:\n"
        "    - {label: sparse L2, model: sparse, field: l2.overall, values: {5: 0.100, 8: 0.2}}\n"
        "- table: Table II\n  seeds: [0]\n  note: seed 0 only\n  rows:\n"
        "    - {label: sparse F1, model: sparse, field: detection.f1, values: {3: 0.9}}\n",
    )
    assert [(c.table, c.n) for c in cells] == [("Table I", 5), ("Table I", 8), ("Table II", 3)]
    n5, n8, n3 = cells
    assert n5.ours == pytest.approx([0.097, 0.101, 0.105]) and n5.unwrapped == pytest.approx([0.50, 0.51, 0.52])
    assert n8.ours is None  # not run at N=8: shown as "--", never filled
    assert n3.ours == pytest.approx([0.846]) and n3.unwrapped is None  # seed 0 only; F1 has no unwrapped variant
    text = compare.comparison_text(cells, groups, [0, 1, 2], {"verb": "compare"}, m)
    assert "sparse L2 & 5 & 0.100 & $0.101 \\pm 0.004$ & $0.510 \\pm 0.010$ & 0.001 \\\\" in text
    assert "sparse F1 & 3 & 0.900 & $0.846$ & -- & -0.054 \\\\" in text
    assert "sparse L2 & 8 & 0.200 & -- & -- & -- \\\\" in text
    assert "seed 0, test split" in text and "; seed 0 only." in text
    # each computed cell's lineage: the text it printed and the files and fields it read
    cells = m.lineage.numbers
    assert cells["Table I: sparse L2, N=5 | paper"] == {
        **cells["Table I: sparse L2, N=5 | paper"],
        "text": "0.100",
        "reads": [],
    }  # the paper's value reads no metric file
    ours, alt = cells["Table I: sparse L2, N=5 | ours"], cells["Table I: sparse L2, N=5 | ours, yaw unwrapped"]
    n5_files = {str(p) for p in metrics if "/onestep/sparse/N5/" in str(p)}
    assert ours["text"] == "$0.101 \\pm 0.004$" and ours["row"] == "Table I: sparse L2, N=5"
    assert {(r["file"], r["field"]) for r in ours["reads"]} == {(f, "l2.overall") for f in n5_files}
    assert {r["field"] for r in alt["reads"]} == {"l2_unwrapped_yaw.overall"} and alt["text"] == "$0.510 \\pm 0.010$"
    assert [r["seed"] for r in cells["Table II: sparse F1, N=3 | ours"]["reads"]] == [0]
    assert cells["Table I: sparse L2, N=8 | ours"] == {
        **cells["Table I: sparse L2, N=8 | ours"],
        "text": "--",
        "reads": [],
    }


def test_comparison_rejects_a_malformed_paper_file(tmp_path):
    from swm.errors import ArtifactError
    from swm.reproduction import compare

    bad = tmp_path / "paper.yaml"
    bad.write_text("- {table: Table I, rows: []}\n")
    with pytest.raises(
        ArtifactError, match=f"{bad} key 0: a table needs table, seeds, rows; 'seeds' is a required property"
    ):
        compare.read_paper(str(bad))


def test_rollout_table_is_the_last_horizon_with_ratio_and_movers(metrics):
    tex = render_table("rollout", [p for p in metrics if "/rollout/" in str(p)])
    rows = body_rows(tex)
    assert rows[0].startswith("3 & $0.373 \\pm 0.010$ & $1.241 \\pm 0.010$ & $0.277 \\pm 0.000$ & $0.500 \\pm 0.010$")
    assert f"${1.241 / 0.373:.1f}\\times$" in rows[0] and rows[0].endswith("0.61 / 0.58 \\\\")
    assert rows[1].startswith("5 & $0.293 \\pm 0.010$") and "0.71 / 0.68" in rows[1]
    assert "horizon 20" in caption(tex) and "3 seeds" in caption(tex)


def test_rollout_macros(metrics):
    got = macros(numbers_text(sorted(map(str, metrics)), NUMBERS_CFG, {"verb": "numbers"}))
    assert got["SparseDenseRolloutRatioNThree"] == f"{1.241 / 0.373:.1f}\\ensuremath{{\\times}}"
    assert got["SparseDenseRolloutRatioRange"] == f"{1.241 / 0.373:.1f}--{1.097 / 0.293:.1f}\\ensuremath{{\\times}}"
    assert got["SparseRolloutLtwoNFive"] == "0.293" and got["NoopRolloutLtwoNThree"] == "0.277"
    assert got["SparseRolloutMoverNThree"] == "0.610" and got["NoopRolloutMoverNFive"] == "0.680"
    assert got["SparseRolloutLtwoPmNThree"] == "\\ensuremath{0.373 \\pm 0.010}"


def test_transfer_table_and_retention(metrics):
    tex = render_table("transfer", [p for p in metrics if "/transfer/" in str(p)])
    rows = body_rows(tex)
    assert rows[0] == "sparse (invariant) & $N{=}3$ & $0.850 \\pm 0.010$ & $0.800 \\pm 0.010$ \\\\"
    assert rows[2] == "dense & $N{=}3$ & $0.500 \\pm 0.000$ & cannot run \\\\"
    retention = 100 * ((0.80 + 0.82) / 2) / ((0.84 + 0.85) / 2)  # mean off-diagonal over mean diagonal
    assert f"{retention:.1f}\\%" in caption(tex)
    got = macros(numbers_text(sorted(map(str, metrics)), NUMBERS_CFG, {"verb": "numbers"}))
    assert got["TransferRetention"] == f"{retention:.2f}\\%"
    assert got["TransferFoneDiagonal"] == "0.845" and got["TransferFoneOffDiagonal"] == "0.810"


def test_sample_efficiency_share_macros(metrics, tmp_path):
    extra = []
    for n in NS:
        for seed in SEEDS:
            base = ONESTEP[("sparse", n)]
            values = (*base[:3], 0.9 * base[3], *base[4:])  # F1 at 90 % of the full-data model's
            extra.append(
                write(
                    tmp_path,
                    f"onestep/sparse_frac0.25/N{n}/seed{seed}.json",
                    onestep("sparse_frac0.25", n, seed, values),
                )
            )
    paths = sorted(map(str, [*metrics, *extra]))
    got = macros(
        numbers_text(
            paths, {"objects": [3, 5], "fractions": {"sparse_frac0.25": ["sparse", 0.25]}}, {"verb": "numbers"}
        )
    )
    assert got["SparseFoneSharePctTwoFiveNThree"] == "90\\%" and got["SparseFoneSharePctTwoFiveRange"] == "90--90\\%"


def worldmodel_figure(metrics, tmp_path):
    """The world-model figure of the hand-made metrics (with 25% fractions of sparse and dense), and
    the metrics it was drawn from."""
    from swm.render import figures
    from swm.results.load import load

    extra = [
        write(
            tmp_path,
            f"onestep/{model}_frac0.25/N{n}/seed{seed}.json",
            onestep(f"{model}_frac0.25", n, seed, ONESTEP[(model, n)]),
        )
        for model in ("sparse", "dense")
        for n in NS
        for seed in SEEDS
    ]
    fractions = {"sparse_frac0.25": ["sparse", 0.25], "dense_frac0.25": ["dense", 0.25]}
    m = load(sorted(map(str, [*metrics, *extra])), "figure worldmodel")
    return figures.worldmodel(
        m, {"fractions": fractions, "rollout": LISTED["rollout"], "transfer": LISTED["transfer"]}
    ), m


def test_worldmodel_figure_has_three_panels_with_data(metrics, tmp_path):
    fig, _ = worldmodel_figure(metrics, tmp_path)
    panels = [ax for ax in fig.axes if ax.get_title(loc="left")]
    assert [ax.get_title(loc="left")[:3] for ax in panels] == ["(a)", "(b)", "(c)"]
    rollout, transfer, efficiency = panels
    assert len(rollout.lines) == 5 and all(list(line.get_xdata()) == HORIZONS for line in rollout.lines)
    inset = [ax for ax in rollout.child_axes if ax.get_title() == "movers only"]
    assert len(inset) == 1 and len(inset[0].lines) == 5
    grid = transfer.images[0].get_array()
    assert grid.shape == (4, 2) and grid[0, 1] == pytest.approx(0.80) and bool(grid.mask[2, 1])  # dense off-count
    assert sum(t.get_text() == "cannot\nrun" for t in transfer.texts) == 2
    assert len(efficiency.lines) == 4 and all(list(line.get_xdata()) == [25.0, 100.0] for line in efficiency.lines)


def test_worldmodel_figure_records_every_series_with_the_files_of_every_seed(metrics, tmp_path):
    _, m = worldmodel_figure(metrics, tmp_path)
    found = m.lineage.numbers
    rollout = [
        f"(a) rollout{movers} N=3 | {model}"
        for movers in ("", " movers")
        for model in ("sparse", "dense", "no-op", "dense-residual", "oc-res")
    ]
    transfer = [f"(b) transfer trained N={n} | {model}" for n in NS for model in ("sparse (invariant)", "dense")]
    efficiency = [f"(c) efficiency N={n} | {model}" for n in NS for model in ("sparse", "dense")]
    assert sorted(found) == sorted(rollout + transfer + efficiency)
    sparse = found["(a) rollout N=3 | sparse"]
    overall = ROLLOUT[("sparse", 3)][0]
    assert sparse["row"] == "(a) rollout N=3" and sparse["col"] == "sparse" and "horizon" in sparse["op"]
    assert sparse["text"] == (
        f"x {' '.join(map(str, HORIZONS))}; mean {' '.join(f'{overall * h / 20:.6g}' for h in HORIZONS)}"
        f"; std {' '.join(['0.01'] * len(HORIZONS))}"
    )  # seeds at -0.01, 0, +0.01
    reads = {(r["file"].split("metrics/")[1], r["field"]) for r in sparse["reads"]}
    assert reads == {("rollout/sparse/N3/seed0.json", "horizon")} | {
        (f"rollout/sparse/N3/seed{seed}.json", "l2.overall") for seed in SEEDS
    }
    assert found["(b) transfer trained N=3 | dense"]["text"] == "x 3 5; mean 0.5 --"  # cannot run at N=5
    assert found["(c) efficiency N=5 | sparse"]["text"].startswith("x 25 100; mean ")


def test_deadband_and_qualitative_series_name_the_fields_they_plot(metrics):
    from swm.render import figures
    from swm.results.load import load

    m = load(sorted(map(str, metrics)), "figure deadband")
    figures.deadband(m, json.loads(DEADBAND_CFG))
    point = m.lineage.numbers["(b) precision-recall N=3 | sparse"]
    assert {(r["file"].split("metrics/")[1], r["field"]) for r in point["reads"]} == {
        (f"onestep/sparse/N3/seed{seed}.json", f"detection.{key}") for seed in SEEDS for key in ("precision", "recall")
    }
    assert point["text"].startswith("recall ") and "; precision_std " in point["text"]
    f1 = m.lineage.numbers["(a) deadband N=5 | f1"]
    assert f1["text"].startswith("x 1 2.15443 4.64159 10 ") and {r["field"] for r in f1["reads"]} == {"taus", "f1"}
    pr = m.lineage.numbers["(b) precision-recall N=5 | dense"]
    assert pr["text"].endswith("; tau 1 2.15443 4.64159 10 21.5443 46.4159 100 215.443 340")

    m = load(sorted(map(str, metrics)), "figure qualitative")
    figures.qualitative(m, json.loads(QUAL_CFG))
    truth = m.lineage.numbers["N=3 seed 0 episode 12 step 7 | ground truth"]
    assert {r["field"] for r in truth["reads"]} == {
        f"scenes.0.{f}" for f in ("current", "truth", "changed", "goal", "pusher")
    }
    assert "; outlined 1 0 0; goal 0.18 0.18; pusher 0 -0.05" in truth["text"]
    dense = m.lineage.numbers["N=3 seed 0 episode 30 step 2 | dense"]  # no gate: nothing outlined, none read
    assert "scenes.1.predictions.dense" in {r["field"] for r in dense["reads"]} and "outlined 0 0 0" in dense["text"]


@pytest.mark.parametrize("name", ["deadband", "worldmodel"])
def test_every_legend_sits_under_its_panels_axis_label_inside_the_page(metrics, tmp_path, name):
    from swm.render import figures, style
    from swm.results.load import load

    if name == "deadband":
        fig = figures.deadband(load(sorted(map(str, metrics)), "figure deadband"), json.loads(DEADBAND_CFG))
    else:
        fig, _ = worldmodel_figure(metrics, tmp_path)
    fig.canvas.draw()
    renderer, page = fig.canvas.get_renderer(), fig.bbox
    legends = [(ax, ax.get_legend()) for ax in fig.axes if ax.get_legend() is not None]
    assert len(legends) == 2
    for ax, legend in legends:
        box, label = legend.get_window_extent(renderer), ax.xaxis.label.get_window_extent(renderer)
        panel = ax.get_title(loc="left")
        assert box.y1 <= label.y0, f"{panel}: the legend overlaps the axis label"
        assert page.x0 <= box.x0 and box.x1 <= page.x1 and page.y0 <= box.y0, f"{panel}: off the page"
    style.close(fig)


def test_deadband_figure_has_a_log_tau_axis_with_the_papers_range_marked(metrics):
    from matplotlib.patches import Rectangle

    from swm.render import figures, style
    from swm.results.load import load

    fig = figures.deadband(load(sorted(map(str, metrics)), "figure deadband"), {"paper_range": [0.002, 0.02]})
    ax_a, ax_b = fig.axes[:2]
    assert ax_a.get_xscale() == "log" and ax_b.get_xscale() == "linear"
    [band] = [p for p in ax_a.patches if p.get_label() == "paper's range"]
    assert isinstance(band, Rectangle)
    assert (band.get_x(), band.get_x() + band.get_width()) == pytest.approx((2.0, 20.0))  # mm, as the axis
    assert [t.get_text() for t in ax_a.texts] == ["paper's range"]
    lo, hi = ax_a.get_xlim()
    assert lo <= 1.0 and hi >= 340.0  # the whole sweep, 1 mm to the table's half-size, is shown
    filled = [line for line in ax_b.lines if line.get_linestyle() == "None" and line.get_marker() == "o"]
    assert [list(line.get_xdata()) for line in filled] == [[pytest.approx(0.99 - 0.09 * k) for k in (1, 2, 3)]] * 2
    style.close(fig)


def test_comparison_reads_rollout_cells_at_the_groups_horizon(metrics, tmp_path):
    from swm.reproduction import compare

    cells, groups, m = compared(
        metrics,
        tmp_path,
        "- table: Table III\n  seeds: all\n  kind: rollout\n  horizon: 20\n  rows:\n"
        "    - {label: sparse L2, model: sparse, field: l2.overall, values: {3: 0.373}}\n"
        "    - {label: sparse movers, model: sparse, field: l2.mover, values: {5: 0.71}}\n",
    )
    assert cells[0].ours == pytest.approx([0.363, 0.373, 0.383]) and cells[1].ours == pytest.approx([0.70, 0.71, 0.72])
    assert cells[0].unwrapped == pytest.approx([0.463, 0.473, 0.483])  # yaw unwrapped, as the released code had it
    assert "held-out trajectories, horizon 20" in compare.comparison_text(
        cells, groups, [0, 1, 2], {"verb": "compare"}, m
    )


def test_comparison_macro_rows_are_numbers_tex_values_from_the_groups_seeds(metrics, tmp_path):
    from swm.reproduction import compare

    (ratio3, ratio8, f1, retention), groups, m = compared(
        metrics,
        tmp_path,
        "- table: Rollout\n  seeds: all\n  kind: rollout\n  horizon: 20\n  rows:\n"
        "    - {label: ratio, macro: SparseDenseRolloutRatio, values: {3: 3.4, 8: 6.4}}\n"
        "- table: Seed 0\n  seeds: [0]\n  rows:\n"
        "    - {label: sparse F1, macro: SparseFone, values: {3: 0.9}}\n"
        "    - {label: retention, macro: TransferRetention, value: 99.4}\n",
        {"seeds": [0, 1, 2], "objects": [3, 5]},
    )
    assert ratio3.ours == pytest.approx([1.241 / 0.373])  # a ratio of seed means
    assert ratio8.ours is None  # no N=8 in these metrics
    assert f1.ours == pytest.approx([0.846])  # seed 0's F1 alone, not the mean over seeds
    assert retention.n is None and retention.ours == pytest.approx(
        [100 * quantities.retention(m.of_seeds([0]), "sparse_invariant", [3, 5])]
    )
    text = compare.comparison_text([ratio3, ratio8, f1, retention], groups, [0, 1, 2], {"verb": "compare"}, m)
    assert (
        f"ratio & 3 & 3.4 & {ratio3.ours[0]:.1f}\\ensuremath{{\\times}} & -- & {ratio3.ours[0] - 3.4:.1f} \\\\" in text
    )
    assert "retention & all & 99.40 &" in text
    # a macro row hands on the reads of numbers.tex's macro, from the group's seeds only
    reads = m.lineage.numbers["Seed 0: retention, N=all | ours"]["reads"]
    assert {r["seed"] for r in reads} == {0} and all("/transfer/" in r["file"] for r in reads)
    reads = m.lineage.numbers["Rollout: ratio, N=3 | ours"]["reads"]
    assert {r["file"] for r in reads} == {
        str(p)
        for p in metrics
        if "/rollout/" in str(p) and "/N3/" in str(p) and ("/sparse/" in str(p) or "/dense/" in str(p))
    }


def test_comparison_rejects_a_row_that_names_neither_a_field_nor_a_macro(tmp_path):
    from swm.errors import ArtifactError
    from swm.reproduction import compare

    bad = tmp_path / "paper.yaml"
    bad.write_text("- table: T\n  seeds: all\n  rows:\n    - {label: x, values: {3: 1}}\n")
    with pytest.raises(ArtifactError, match="key 0.rows.0: a row needs label, model, field, values or label, macro"):
        compare.read_paper(str(bad))


# ---------------------------------------------------------------- planning (Table IV, App. G)


def planning_paths(paths: list[Path], kind: str = "planning") -> list[str]:
    return sorted(str(p) for p in paths if f"/{kind}/" in p.as_posix())


def test_conditions_registry_styles_the_planning_config():
    import yaml

    from swm.results.conditions import CONDITIONS

    conditions = yaml.safe_load((ROOT / "config.yaml").read_text())["planning"]["conditions"]
    assert list(CONDITIONS)[:5] == ["oracle", "scripted", "sparse_contact", "random", "dense_planning"]  # Table IV
    assert set(CONDITIONS) <= set(conditions)  # none stale; a new one needs no entry (its row: by its name)
    round1 = {name for name, c in conditions.items() if c["type"] == "model" and c["data"] != "planning"}
    assert (
        {name for name, c in CONDITIONS.items() if c.round1}
        == round1 & set(CONDITIONS)
        == {"sparse_round1", "dense_round1"}
    )
    assert list(CONDITIONS)[-2:] == ["sparse_round1", "dense_round1"]  # shown last
    from swm.results.conditions import BESIDE

    beside = yaml.safe_load((ROOT / "config.yaml").read_text())["planning"]["beside"]
    assert set(BESIDE) <= set(beside) and not set(BESIDE) & set(CONDITIONS)


def test_planning_table_cells_seed_counts_and_caption(metrics):
    tex = render_table("planning", metrics)
    assert body_rows(tex) == [
        "oracle (true simulator) & 1 & $1.00$ & $0.001$ \\\\",
        "scripted (hand controller) & 1 & $0.95$ & $0.045$ \\\\",
        # App. G's 0.25/0.15/0.30: sample std 0.08 (the paper's population std prints 0.06)
        "sparse (contact features) & 3 & $0.23 \\pm 0.08$ & $0.204 \\pm 0.024$ \\\\",
        "random & 3 & $0.17 \\pm 0.08$ & $0.280 \\pm 0.017$ \\\\",  # a draw of actions per training seed
        "dense (diverse data) & 3 & $0.00 \\pm 0.00$ & $0.318 \\pm 0.018$ \\\\",
        "sparse (prediction-trained) & 3 & $0.02 \\pm 0.03$ & $0.410 \\pm 0.010$ \\\\",
        "dense (prediction-trained) & 3 & $0.00 \\pm 0.00$ & $0.360 \\pm 0.010$ \\\\",
    ]
    assert "round 1: prediction-trained" in tex.split("dense (diverse data)")[1].split("sparse (prediction")[0]
    text = caption(tex)
    assert "within 5\\,cm of the goal" in text and "$N{=}3$" in text
    assert "20 episodes per condition and seed (layout seeds 1000--1019)" in text
    assert "sample std over 1--3 seeds per cell (seeds 0, 1, 2" in text and "population std" in text
    args = {"name": "planning", "metrics": sorted(map(str, metrics))}
    _, lineage = tables.rendered(args, PLAN_CFG["planning"], lambda: {"verb": "table"})
    seeds = lineage.numbers["sparse (contact features) | seeds"]
    assert seeds["text"] == "3" and [r["seed"] for r in seeds["reads"]] == [0, 1, 2]  # the seed count has a lineage too


def test_planning_table_radius_comes_from_config_and_is_required(metrics):
    paths = planning_paths(metrics)
    assert "within 2.5\\,cm" in table_text("planning", paths, {"verb": "table"}, {"success_radius": 0.025})
    with pytest.raises(PipelineError, match="table planning: --config needs success_radius"):
        table_text("planning", paths, {"verb": "table"}, {})


def test_planning_tables_fail_naming_a_missing_condition(metrics):
    kept = [p for p in planning_paths(metrics) if "/sparse_round1/" not in p]
    for name in ("planning", "planseed"):
        with pytest.raises(PipelineError, match=f"table {name}: no planning metrics for model 'sparse_round1' at N=3"):
            table_text(name, kept, {"verb": "table"}, PLAN_CFG.get(name))


def test_planseed_has_a_column_per_training_seed(metrics):
    tex = render_table("planseed", metrics)
    head = tex.split("\\toprule")[1].split("\\midrule")[0]
    assert "condition & seed 0 & seed 1 & seed 2 & mean $\\pm$ std \\\\" in head
    rows = body_rows(tex)
    assert rows[0] == "sparse (contact features) & 0.25 & 0.15 & 0.30 & $0.23 \\pm 0.08$ \\\\"
    assert rows[1] == "random & 0.15 & 0.10 & 0.25 & $0.17 \\pm 0.08$ \\\\"  # random is played per training seed
    assert rows[2] == "dense (diverse data) & 0.00 & 0.00 & 0.00 & $0.00 \\pm 0.00$ \\\\"
    assert rows[5] == "sparse (contact features) & 0.188 & 0.231 & 0.193 & $0.204 \\pm 0.024$ \\\\"
    assert rows[6] == "random & 0.281 & 0.296 & 0.263 & $0.280 \\pm 0.017$ \\\\"
    assert len(rows) == 10  # success and final distance of the four learned conditions and random; no oracle, scripted
    assert not any(r.startswith(("oracle", "scripted")) for r in rows)
    assert "per training seed" in caption(tex) and "population std" in caption(tex)


def test_planseed_seeds_are_the_records_and_a_missing_one_shows_a_dash(tmp_path):
    paths = make_planning(tmp_path, seeds=(4, 7, 9))
    kept = [str(p) for p in paths if not p.as_posix().endswith("planning/dense_planning/N3/seed9.json")]
    tex = table_text("planseed", planning_paths(map(Path, kept)), {"verb": "table"})
    assert "seed 4 & seed 7 & seed 9" in tex
    rows = body_rows(tex)
    assert rows[1] == "random & 0.15 & 0.10 & 0.25 & $0.17 \\pm 0.08$ \\\\"  # random at each of the records' seeds
    assert rows[2] == "dense (diverse data) & 0.00 & 0.00 & -- & $0.00 \\pm 0.00$ \\\\"
    assert rows[7] == "dense (diverse data) & 0.300 & 0.318 & -- & $0.309 \\pm 0.013$ \\\\"  # mean of the two it has


def test_planning_single_seed_cells_have_no_spread(tmp_path):
    paths = make_planning(tmp_path, seeds=(0,))
    rows = body_rows(table_text("planning", planning_paths(paths), {"verb": "table"}, PLAN_CFG["planning"]))
    assert rows[2] == "sparse (contact features) & 1 & $0.25$ & $0.188$ \\\\"
    got = macros(numbers_text(planning_paths(paths), {}, {"verb": "numbers"}))
    assert got["SparseContactSuccessPmNThree"] == "\\ensuremath{0.25}"
    assert got["SparseContactSuccessSeedMinNThree"] == got["SparseContactSuccessSeedMaxNThree"] == "0.25"


def test_a_condition_nobody_styled_gets_its_row_and_macros_by_its_name(tmp_path):
    paths = make_planning(tmp_path)
    for seed, success in enumerate((0.5, 0.6, 0.7)):  # a model condition of config, not of the registry
        paths.append(
            write(
                tmp_path,
                f"planning/dense_more_data/N3/seed{seed}.json",
                planning_record("dense_more_data", seed, success, 0.1),
            )
        )
    rows = body_rows(table_text("planning", planning_paths(paths), {"verb": "table"}, PLAN_CFG["planning"]))
    assert rows[5] == "dense\\_more\\_data & 3 & $0.60 \\pm 0.10$ & $0.100 \\pm 0.000$ \\\\"  # after the registry's ...
    assert rows[6].startswith("sparse (prediction-trained) & ")  # ... before round 1
    seeds = body_rows(table_text("planseed", planning_paths(paths), {"verb": "table"}, None))
    assert seeds[5] == "dense\\_more\\_data & 0.50 & 0.60 & 0.70 & $0.60 \\pm 0.10$ \\\\"
    got = macros(numbers_text(planning_paths(paths), {}, {"verb": "numbers"}))
    assert got["DenseMoreDataSuccessNThree"] == "0.60" and got["DenseMoreDataSuccessSeedMaxNThree"] == "0.70"


def test_planning_macros(metrics):
    text = numbers_text(planning_paths(metrics), {}, {"verb": "numbers"})
    got = macros(text)
    expected = {
        "PlanEpisodesNThree": "20",
        "OracleSuccessNThree": "1.00",
        "OracleFinalDistNThree": "0.001",
        "OracleStepsSuccessNThree": "11.0",
        "ScriptedSuccessNThree": "0.95",
        "RandomSuccessNThree": "0.17",  # mean of its three seeds' 0.15, 0.10, 0.25
        "RandomFinalDistNThree": "0.280",
        "RandomSuccessPmNThree": "\\ensuremath{0.17 \\pm 0.08}",
        "SparseContactSuccessNThree": "0.23",
        "SparseContactSuccessPmNThree": "\\ensuremath{0.23 \\pm 0.08}",
        "SparseContactFinalDistPmNThree": "\\ensuremath{0.204 \\pm 0.024}",
        "SparseContactSuccessSeedMinNThree": "0.15",
        "SparseContactSuccessSeedMaxNThree": "0.30",
        "DensePlanningSuccessSeedMaxNThree": "0.00",
        "DensePlanningFinalDistNThree": "0.318",
        "SparseRoundOneSuccessNThree": "0.02",
        "DenseRoundOneFinalDistPmNThree": "\\ensuremath{0.360 \\pm 0.010}",
        "SparseContactSparseRoundOneSuccessGainNThree": "0.22",  # 0.233 - 0.017
        "SparseContactRandomSuccessGainNThree": "0.07",  # 0.233 - 0.167
        "SparseContactSparseRoundOneFinalDistRatioNThree": "2.0\\ensuremath{\\times}",  # 0.410 / 0.204
    }
    assert {k: got.get(k) for k in expected} == expected
    assert "OracleSuccessPmNThree" not in got and "ScriptedSuccessSeedMinNThree" not in got  # single runs
    assert got["RandomSuccessSeedMinNThree"] == "0.10" and got["RandomSuccessSeedMaxNThree"] == "0.25"  # per seed
    assert re.search(r"^% skipped \\DensePlanningStepsSuccessNThree: no successful episode", text, flags=re.M)
    assert not any("SecondsPerStep" in name for name in got)  # plan time is timing.tex's, never numbers.tex's
    assert all(re.fullmatch("[A-Za-z]+", name) for name in got)


def test_timing_macros_come_from_plantime_files_alone(metrics):
    text = numbers_text(planning_paths(metrics, "plantime"), {}, {"verb": "numbers"})
    body = [line for line in text.splitlines() if not line.startswith("% ") or line.startswith("% skipped")]
    assert body == [
        "\\newcommand{\\OracleSecondsPerStepNThree}{0.050}",
        "\\newcommand{\\SparseContactSecondsPerStepNThree}{0.220}",
        "\\newcommand{\\DensePlanningSecondsPerStepNThree}{0.310}",
        "\\newcommand{\\PlanTimeThreadsNThree}{1}",
    ]  # no prediction or planning sections, and nothing skipped


def test_planning_and_plantime_missing_fields_name_the_file(metrics):
    path = next(p for p in metrics if p.as_posix().endswith("planning/sparse_contact/N3/seed1.json"))
    rec = json.loads(path.read_text())
    del rec["final_distance"], rec["layout_seeds"]
    path.write_text(json.dumps(rec))
    with pytest.raises(
        ArtifactError, match=re.escape(f"{path}: missing field(s) layout_seeds, final_distance of a 'planning' file")
    ):
        render_table("planning", metrics)
    timing = next(p for p in metrics if p.as_posix().endswith("plantime/oracle/N3/seed0.json"))
    rec = json.loads(timing.read_text())
    del rec["seconds_per_step"]
    timing.write_text(json.dumps(rec))
    with pytest.raises(ArtifactError, match=re.escape(f"{timing}: missing field(s) seconds_per_step")):
        numbers_text(planning_paths(metrics, "plantime"), {}, {"verb": "numbers"})


def test_comparison_planning_rows_from_the_papers_file(metrics):
    from swm.reproduction import compare
    from swm.results.load import load as load_metrics

    groups = [g for g in compare.read_paper(str(ROOT / "workflow/reference/paper.yaml")) if g.get("kind") == "planning"]
    assert len(groups) == 1
    m = load_metrics(planning_paths(metrics), "compare")
    cells = {c.label: c for c in compare.comparisons(m, groups, {"seeds": [0, 1, 2], "objects": [3]}, MACROS_FILE)}
    assert cells["oracle success"].ours == [1.0]  # the row's seeds [0]: the group's "all" would find no seeds 1, 2
    assert cells["random success"].ours == pytest.approx([0.15])  # played per seed; the paper's one run was seed 0
    assert cells["sparse (contact) success"].ours == pytest.approx([0.25, 0.15, 0.30])
    assert cells["sparse (contact) success, seed 1"].ours == pytest.approx([0.15])
    assert cells["sparse (contact) final distance, seed 2"].ours == pytest.approx([0.193])
    assert cells["sparse weakest seed's success (text: exactly 0.15)"].ours == pytest.approx([0.15])
    text = compare.comparison_text(list(cells.values()), groups, [0, 1, 2], {"verb": "compare"}, m)
    assert "oracle success & 3 & 1.00 & $1.00$ & 0.00 \\\\" in text
    assert "sparse (contact) success & 3 & 0.23 & $0.23 \\pm 0.08$ & 0.00 \\\\" in text
    assert "dense (diverse data) final distance & 3 & 0.318 & $0.318 \\pm 0.018$ & 0.000 \\\\" in text
    assert "20 planning episodes per condition and seed" in caption(text) and "population std" in caption(text)
    assert "yaw" not in text.split("\\begin{table}")[1] and "or the seeds a row names" in caption(text)


def test_comparison_group_seeds_without_a_row_override_leave_single_runs_unfilled(metrics, tmp_path):
    from swm.reproduction import compare
    from swm.results.load import load as load_metrics

    paper = tmp_path / "paper.yaml"
    paper.write_text(
        "- table: IV\n  seeds: all\n  kind: planning\n  rows:\n"
        "    - {label: oracle, model: oracle, field: success, values: {3: 1.0}}\n"
    )
    m = load_metrics(planning_paths(metrics), "compare")
    (cell,) = compare.comparisons(m, compare.read_paper(str(paper)), {"seeds": [0, 1, 2]}, MACROS_FILE)
    assert cell.ours is None  # oracle ran seed 0 only: "--", never a partial mean
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "- table: IV\n  seeds: all\n  rows:\n    - {label: x, model: oracle, field: success, seeds: 0, "
        "values: {3: 1}}\n"
    )
    with pytest.raises(ArtifactError, match="key 0.rows.0.seeds: seeds are a list of seeds, not 0"):
        compare.read_paper(str(bad))


def test_comparison_shows_a_field_without_a_value_as_not_run(metrics, tmp_path):
    (dense, oracle), _, _ = compared(
        metrics,
        tmp_path,
        "- table: Table IV\n  seeds: all\n  kind: planning\n  rows:\n"
        "    - {label: solved steps, model: dense_planning, field: steps_success, values: {3: 11}}\n"
        "    - {label: solved steps, model: oracle, field: steps_success, seeds: [0], values: {3: 11}}\n",
    )
    assert dense.ours is None  # dense solved no episode: no mean of solved steps, shown as "--"
    assert oracle.ours == pytest.approx([11.0])
