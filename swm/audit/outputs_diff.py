"""Verb `outputs-diff`: every output of two builds side by side, their provenance taken out.

`python -m swm outputs-diff A B [--json] [--lines K]`

A and B are build trees (project folders). Every file under data/, results/, tables/,
figures/ and reports/ of either is matched by path and compared by what it holds, not by
its provenance record (``swm.provenance``), which names the commit, code and inputs that
made it and so differs between builds of two commits even where the output does not:

- Parquet: the table and its schema metadata, but the provenance key;
- JSON: the object but its top-level ``provenance``; a lineage sidecar also without its
  artifact's hash, and its cells' lines counted past the artifact's provenance header;
- a checkpoint: every entry but the provenance, tensors bit for bit;
- LaTeX and HTML: the text after the provenance header or comment;
- PDF: the bytes before the cross-reference table, the provenance (the Subject) taken out;
- PNG: the pixels; anything else: the bytes.

It is the check of a change that should change no output (a refactor): what differs is
listed, with the first changed lines of each text (a PDF's by pdftotext), and the exit
status is 1. Timed outputs (``swm.audit.timed``) differ from run to run: they are counted, not
listed. The reproduction PDF prints its commit and sets the timed tables: it differs in those
lines.
"""

from __future__ import annotations

import difflib
import fnmatch
import json
import os
import re
import shutil
import subprocess
from collections import Counter
from pathlib import Path

from swm import provenance
from swm.audit import timed
from swm.audit.chain import ROOTS
from swm.errors import PipelineError
from swm.results.lineage import SUFFIX as LINEAGE
from swm.verb import Argument, Contract


ARGUMENTS = (
    Argument("a", type=Path, help="the first build's project folder"),
    Argument("b", type=Path, help="the second build's project folder"),
    Argument("--json", action="store_true", help="the comparison as one JSON document"),
    Argument("--lines", type=int, default=6, help="changed lines shown of each differing text"),
)


PDF_SUBJECT = re.compile(r"/Subject \(\\pdfunescapehex\{[0-9a-f]*\}\)")  # a document's provenance, for its PDF


def latex(path: Path) -> str:
    """The text after the provenance header (a JSON object, a line of it after each mark), and
    without the provenance a document passes on to its PDF's Subject."""
    lines = path.read_text().splitlines(keepends=True)
    mark = provenance.LATEX_MARK
    if lines and lines[0] == f"{mark}{{\n":
        lines = lines[lines.index(f"{mark}}}\n") + 1 :]
    return PDF_SUBJECT.sub("/Subject (provenance)", "".join(lines))


def html(path: Path) -> str:
    text = path.read_text()
    return text[text.find("-->") + 4 :] if text.startswith(provenance.HTML_MARK) else text


def json_object(path: Path) -> str:
    found = json.loads(path.read_text())
    if isinstance(found, dict):
        found.pop("provenance", None)
        if path.name.endswith(LINEAGE):
            found.pop("sha256", None)
            artifact = path.with_name(path.name[: -len(LINEAGE)])
            if artifact.suffix == ".tex" and artifact.is_file():
                text = artifact.read_text()
                header = text[: len(text) - len(latex(artifact))].count("\n")
                for cell in (found.get("numbers") or {}).values():
                    if isinstance(cell, dict) and isinstance(cell.get("line"), int):
                        cell["line"] -= header
    return json.dumps(found, indent=1, sort_keys=True)


def parquet(path: Path):
    import pyarrow.parquet as pq

    table = pq.read_table(path)
    meta = {k: v for k, v in (table.schema.metadata or {}).items() if k != provenance.PARQUET_KEY}
    return meta, table.replace_schema_metadata(None)


def checkpoint(path: Path):
    import torch

    found = torch.load(path, map_location="cpu", weights_only=True)
    if isinstance(found, dict):
        found.pop("provenance", None)
    return found


def same_value(x, y) -> bool:
    """Equal contents: tensors bit for bit, Arrow tables by ``equals``, containers item by item."""
    import pyarrow as pa
    import torch

    if isinstance(x, pa.Table):
        return isinstance(y, pa.Table) and x.equals(y)
    if isinstance(x, torch.Tensor):
        return isinstance(y, torch.Tensor) and x.dtype == y.dtype and x.shape == y.shape and torch.equal(x, y)
    if isinstance(x, dict):
        return isinstance(y, dict) and x.keys() == y.keys() and all(same_value(x[k], y[k]) for k in x)
    if isinstance(x, (list, tuple)):
        return type(x) is type(y) and len(x) == len(y) and all(map(same_value, x, y))
    return x == y


def pdf(path: Path) -> bytes:
    found = path.read_bytes()
    table = found.rfind(b"\nxref\n")  # the objects' offsets, which the Subject's length moves (pdflatex: a stream)
    found = found[:table] if table >= 0 else found
    return re.sub(rb"/Subject \((?:[^\\()]|\\.)*\)|/Subject <[0-9A-Fa-f]*>", b"", found, flags=re.S)


def pixels(path: Path):
    from PIL import Image

    with Image.open(path) as image:
        return image.mode, image.size, image.tobytes()


def pdf_text(path: Path) -> str:
    if shutil.which("pdftotext") is None:
        return "(no pdftotext on PATH to show the text: install poppler-utils)\n"
    return subprocess.run(["pdftotext", "-layout", str(path), "-"], capture_output=True, text=True).stdout


CONTENT = {  # by suffix: what is compared (any other file: its bytes)
    ".tex": latex,
    ".html": html,
    ".json": json_object,
    ".parquet": parquet,
    ".pt": checkpoint,
    ".pdf": pdf,
    ".png": pixels,
}
SHOWN = {".tex": latex, ".html": html, ".json": json_object, ".pdf": pdf_text}  # the lines of a differing file


def same(a: Path, b: Path) -> bool:
    if a.read_bytes() == b.read_bytes():
        return True
    read = CONTENT.get(a.suffix)
    if read is None:
        return False
    try:
        return same_value(read(a), read(b))
    except Exception:  # a file its kind's reader cannot read: it differs from the other, as its bytes do
        return False


def changed_lines(a: Path, b: Path, limit: int, width: int = 150) -> list[str]:
    """The first ``limit`` changed lines, old ("-") above new ("+"), a long line cut to the
    ``width`` characters from just before where the pair starts to differ."""
    try:
        la, lb = SHOWN[a.suffix](a).splitlines(), SHOWN[a.suffix](b).splitlines()
    except (OSError, ValueError) as err:
        return [f"(not readable: {err})"]
    lines = []
    for tag, i1, i2, j1, j2 in difflib.SequenceMatcher(None, la, lb, autojunk=False).get_opcodes():
        if tag == "equal":
            continue
        old, new = la[i1:i2], lb[j1:j2]
        for k in range(max(len(old), len(new))):
            pair = old[k : k + 1] + new[k : k + 1]
            start = max(0, len(os.path.commonprefix(pair)) - width // 3) if len(pair) == 2 else 0
            lines += [f"- {old[k][start : start + width]}"] if k < len(old) else []
            lines += [f"+ {new[k][start : start + width]}"] if k < len(new) else []
    return lines[:limit] + ([f"... and {len(lines) - limit} more changed lines"] if len(lines) > limit else [])


def files(tree: Path) -> set[str]:
    return {str(p.relative_to(tree)) for f in ROOTS for p in (tree / f).rglob("*") if p.is_file()}


def group(path: str) -> str:
    parts = path.split("/")
    return "/".join(parts[:2]) if parts[0] == "results" and len(parts) > 2 else parts[0]


def compare(a: Path, b: Path, limit: int) -> dict:
    fa, fb = files(a), files(b)
    patterns = timed.patterns()
    counts: Counter = Counter()
    differ = []
    for path in sorted(fa & fb):
        is_timed = any(fnmatch.fnmatch(path, p) for p in patterns)
        verdict = "same" if same(a / path, b / path) else "timed, differs" if is_timed else "differs"
        counts[f"{group(path)}: {verdict}"] += 1
        if verdict == "differs":
            shown = changed_lines(a / path, b / path, limit) if Path(path).suffix in SHOWN else []
            differ.append({"path": path, "lines": shown})
    return {
        "a": str(a),
        "b": str(b),
        "compared": len(fa & fb),
        "differ": differ,
        "only_in_a": sorted(fa - fb),
        "only_in_b": sorted(fb - fa),
        "counts": dict(sorted(counts.items())),
    }


def text(report: dict) -> str:
    out = [f"A: {report['a']}", f"B: {report['b']}", f"{report['compared']} files in both, by folder:"]
    out += [f"  {key:40s} {n}" for key, n in report["counts"].items()]
    out.append(f"\n{len(report['differ'])} differ apart from provenance (timed outputs not counted):")
    for item in report["differ"]:
        out.append(f"  {item['path']}")
        out += [f"      {line}" for line in item["lines"]]
    for side in ("a", "b"):
        only = report[f"only_in_{side}"]
        if only:
            out.append(f"\nonly in {side.upper()}: {len(only)}")
            out += [f"  {path}" for path in only]
    return "\n".join(out)


def main(job) -> None:
    args = job.args
    for tree in (args.a, args.b):
        if not any((tree / f).is_dir() for f in ROOTS):
            raise PipelineError(f"{tree}: not a build (it has none of {', '.join(ROOTS)}); give a project folder")
    report = compare(args.a, args.b, args.lines)
    print(json.dumps(report, indent=1, sort_keys=True) if args.json else text(report))
    if report["differ"] or report["only_in_a"] or report["only_in_b"]:
        raise PipelineError(
            f"outputs-diff: {len(report['differ'])} outputs differ, "
            f"{len(report['only_in_a']) + len(report['only_in_b'])} are in one build only"
        )


CONTRACT = Contract(ARGUMENTS, main)
