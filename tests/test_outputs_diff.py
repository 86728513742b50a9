"""`outputs-diff`: two builds' outputs compared with their provenance taken out."""

from __future__ import annotations

import json
import re
import shutil

import pyarrow.parquet as pq
import pytest
import torch
from PIL import Image, PngImagePlugin

from conftest import swm_cli
from swm import provenance
from swm.audit import outputs_diff
from swm.results.lineage import sidecar


def copy_outputs(src, dest):
    for name in outputs_diff.ROOTS:
        shutil.copytree(src / name, dest / name)
    return dest


def another_build(record: dict) -> dict:
    """The record as a build of another commit would write it, a field longer."""
    return {**record, "git": {"commit": "f" * 40, "dirty": False}, "rebuilt": "at another commit"}


def rewrite_json(path, record):
    found = json.loads(path.read_text())
    path.write_text(json.dumps({**found, "provenance": record}, indent=2))


def rewrite_latex(path, record):
    old = path.read_text()
    path.write_text(provenance.latex_header(record) + outputs_diff.latex(path))
    lineage = path.with_name(sidecar(path.name))
    if lineage.is_file():  # a real rebuild's cells stand as many lines lower as its header is longer
        shift = path.read_text().count("\n") - old.count("\n")
        found = json.loads(lineage.read_text())
        for cell in found["numbers"].values():
            cell["line"] += shift
        found["sha256"] = provenance.sha256(path)
        lineage.write_text(json.dumps(found))


def rewrite_parquet(path, record):
    table = pq.read_table(path)
    pq.write_table(
        table.replace_schema_metadata({**table.schema.metadata, **provenance.parquet_metadata(record)}), path
    )


def rewrite_checkpoint(path, record):
    found = torch.load(path, map_location="cpu", weights_only=True)
    torch.save({**found, "provenance": provenance.text(record)}, path)


def rewrite_png(path, record):
    with Image.open(path) as image:
        image.load()
        info = PngImagePlugin.PngInfo()
        for key, value in {**image.text, provenance.PNG_KEY: provenance.one_line(record)}.items():
            info.add_text(key, value)
        image.save(path, pnginfo=info)


def rewrite_pdf(path, record):
    escaped = re.sub(rb"([\\()])", rb"\\\1", provenance.one_line(record).encode())
    found = re.sub(rb"/Subject \((?:[^\\()]|\\.)*\)", lambda _: b"/Subject (" + escaped + b")", path.read_bytes())
    path.write_bytes(found)


def rewrite_html(path, record):
    path.write_text(provenance.html_comment(record) + outputs_diff.html(path))


REWRITE = {
    "results/metrics/**/*.json": rewrite_json,
    "tables/headline.tex": rewrite_latex,
    "data/**/*.parquet": rewrite_parquet,
    "results/models/**/*.pt": rewrite_checkpoint,
    "figures/*.png": rewrite_png,
    "figures/*.pdf": rewrite_pdf,
    "reports/*.html": rewrite_html,
}


def test_a_build_against_itself_differs_in_nothing(smoke_project):
    out = swm_cli(smoke_project, "outputs-diff", ".", str(smoke_project)).stdout
    assert "\n0 differ apart from provenance" in out and "only in" not in out
    assert re.search(r"results/models: same +\d+", out) and "timed, differs" not in out


def test_every_kind_of_artifact_rebuilt_with_other_provenance_is_the_same(smoke_project, tmp_path):
    other = copy_outputs(smoke_project, tmp_path / "other")
    rewritten = []
    for pattern, rewrite in REWRITE.items():
        path = next(p for p in sorted(other.glob(pattern)) if not p.name.endswith(".lineage.json"))
        before = path.read_bytes()
        rewrite(path, another_build(provenance.read(path)))
        assert path.read_bytes() != before and provenance.read(path)["git"]["commit"] == "f" * 40
        rewritten.append(str(path.relative_to(other)))

    report = json.loads(swm_cli(smoke_project, "outputs-diff", ".", str(other), "--json").stdout)
    assert report["differ"] == [], f"rewritten: {rewritten}"
    assert report["compared"] == len(outputs_diff.files(smoke_project))


def test_a_changed_number_a_changed_model_and_a_missing_file_are_each_found(smoke_project, tmp_path):
    other = copy_outputs(smoke_project, tmp_path / "other")
    table = other / "tables/headline.tex"
    body = outputs_diff.latex(table)
    numbers = re.findall(r"\d+\.\d+", body)
    table.write_text(table.read_text()[: -len(body)] + body.replace(numbers[-1], "9" * len(numbers[-1]), 1))
    model = other / "results/models/dense/N3/seed0/model.pt"
    found = torch.load(model, map_location="cpu", weights_only=True)
    weight = next(iter(found["state_dict"].values())).view(-1)
    weight[0] = torch.nextafter(weight[0], torch.tensor(float("inf")))  # one weight, one ulp
    torch.save(found, model)
    gone = sorted(other.glob("data/**/*.parquet"))[0]
    gone.unlink()

    done = swm_cli(smoke_project, "outputs-diff", ".", str(other), "--lines", "2", check=False)
    assert done.returncode == 1 and "2 outputs differ, 1 are in one build only" in done.stderr
    listed = done.stdout.split("differ apart from provenance")[1]
    assert "  tables/headline.tex\n      - " in listed and re.search(rf"\n      \+ .*{'9' * len(numbers[-1])}", listed)
    assert f"  {model.relative_to(other)}\n" in listed
    assert f"only in A: 1\n  {gone.relative_to(other)}" in done.stdout


@pytest.mark.parametrize("tree", ["nowhere", "workflow"])
def test_a_folder_that_is_not_a_build_is_named(smoke_project, tree):
    done = swm_cli(smoke_project, "outputs-diff", ".", tree, check=False)
    assert done.returncode == 1 and f"{tree}: not a build" in done.stderr


def test_a_documents_provenance_in_its_pdf_subject_is_provenance_too(tmp_path):
    def document(code: str) -> str:
        record = {"code": {"swm/verb.py": code}}
        hexed = provenance.one_line(record).encode().hex()
        return f"\\newcommand{{\\ReproCommit}}{{abc}}\n\\pdfinfo{{/Title (\\pdfunescapehex{{6869}}) /Subject (\\pdfunescapehex{{{hexed}}})}}\n"

    a, b = tmp_path / "a.tex", tmp_path / "b.tex"
    a.write_text(document("1" * 64))
    b.write_text(document("2" * 64))
    assert outputs_diff.latex(a) == outputs_diff.latex(b)
    b.write_text(document("2" * 64).replace("{abc}", "{abd}"))
    assert outputs_diff.latex(a) != outputs_diff.latex(b)  # the document's own text still counts
