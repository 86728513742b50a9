"""What made an artifact, written by one writer and read back by one reader.

The record: the verb and its arguments, the config slice, sha256 of every input, the
code the job can run (``swm.codegraph``: per module, the definitions it reaches and their
digest, as the workflow keys the job), the versions of the numeric packages that code
imports (``environment``, also in the key), the git commit and whether ``swm/`` was
dirty, and the versions of the main packages. Only facts a rerun reproduces go in: no times, hosts or durations.

Where it lives: Parquet schema metadata, a ``provenance`` field in JSON and checkpoints,
the ``%`` comment header of LaTeX, the PDF Subject and PNG Description metadata. This module
writes each of those formats (``parquet_metadata``, ``text``, ``latex_header``,
``figure_metadata``; a JSON artifact holds the record itself) and reads them all back (``read``).
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import json
import re
import subprocess
import sys
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

from swm import codegraph
from swm.errors import ArtifactError

PACKAGES = ("numpy", "mujoco", "torch", "scipy", "pyarrow", "pandas", "matplotlib")
PARQUET_KEY = b"swm.provenance"  # the schema metadata key
LATEX_MARK = "% "  # each line of the header
PDF_KEY, PNG_KEY = "Subject", "Description"  # the metadata entries of a figure


def sha256(path: str | Path) -> str:
    """The digest of an input; a missing or unreadable one fails naming it (render verbs
    hash their inputs before they read them)."""
    digest = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                digest.update(block)
    except FileNotFoundError:
        raise ArtifactError(f"{path}: file not found") from None
    except OSError as err:
        raise ArtifactError(f"{path}: cannot be read ({err.strerror})") from None
    return digest.hexdigest()


@functools.cache  # one process's records (an evaluation job writes a score of them) share one checkout
def git_state() -> dict:
    def git(*args: str) -> str:
        out = subprocess.run(["git", "-C", str(codegraph.ROOT), *args], capture_output=True, text=True)
        if out.returncode != 0:
            raise OSError(out.stderr)
        return out.stdout.strip()

    try:
        return {"commit": git("rev-parse", "HEAD"), "dirty": bool(git("status", "--porcelain", "--", "swm"))}
    except OSError:
        return {"commit": None, "dirty": None}


@functools.cache
def versions() -> dict[str, str]:
    found = {"python": sys.version.split()[0]}
    for name in PACKAGES:
        try:
            found[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            pass
    return found


@dataclass(frozen=True)
class Job:
    """One verb run: its name and module, parsed arguments and config slice; it writes the provenance."""

    verb: str
    module: str
    args: argparse.Namespace
    config: dict

    def code(self) -> dict[str, str]:
        """The code this run can execute: its verb's reach and what it loaded by name (its own only)."""
        return codegraph.job_code([self.module], sorted(codegraph.LOADED_BY_NAME))

    def provenance(self, inputs: list[str | Path], digests: dict[str, str] | None = None) -> dict:
        """The record (keys: ``FIELDS``); ``digests``: the inputs' sha256, if taken before the job read them."""
        return {
            "verb": self.verb,
            "args": {k: v for k, v in sorted(vars(self.args).items()) if k != "config"},
            "config": self.config,
            "inputs": digests if digests is not None else {str(p): sha256(p) for p in inputs},
            "code": (code := self.code()),
            "environment": codegraph.job_environment(code),
            "git": dict(git_state()),
            "versions": dict(versions()),
        }


FIELDS = (
    "verb",
    "args",
    "config",
    "inputs",
    "code",
    "environment",
    "git",
    "versions",
)  # of every record; the reader checks them


# ---------------------------------------------------------------- the writers


def text(record: dict) -> str:
    """The record as indented JSON, as Parquet metadata, checkpoints and the LaTeX header hold it."""
    return json.dumps(record, indent=1, sort_keys=True, allow_nan=False) + "\n"


def one_line(record: dict) -> str:
    """The record as one line of JSON, as a PDF's and a PNG's metadata hold it."""
    return json.dumps(record, sort_keys=True, separators=(",", ":"))


def parquet_metadata(record: dict) -> dict[bytes, bytes]:
    return {PARQUET_KEY: text(record).encode()}


def latex_header(record: dict) -> str:
    """The record as the LaTeX file's leading comment lines."""
    return "".join(f"{LATEX_MARK}{line}\n" for line in text(record).splitlines())


def figure_metadata(record: dict, title: str) -> dict[str, dict]:
    """The metadata of a figure's PDF and PNG (matplotlib's ``savefig`` keys), without dates."""
    return {
        "pdf": {"Title": title, PDF_KEY: one_line(record), "CreationDate": None},
        "png": {"Title": title, PNG_KEY: one_line(record)},
    }


HTML_MARK = "<!-- swm.provenance"  # an HTML file's first line: this mark, the record as JSON, "-->"


def html_comment(record: dict) -> str:
    """The record as an HTML file's leading comment (JSON's escape keeps "--" out of it)."""
    escaped = text(record).replace("--", "-\\u002d")
    return f"{HTML_MARK}\n{escaped}-->\n"


# ---------------------------------------------------------------- the reader


def read(path: str | Path, fields: tuple[str, ...] = FIELDS) -> dict:
    """The provenance record of any swm artifact, by its file type, with every one of
    ``fields`` (a reader of older builds asks for fewer)."""
    path = Path(path)
    if path.suffix not in READERS:
        raise ArtifactError(f"{path}: no provenance reader for '{path.suffix}' files (have {', '.join(READERS)})")
    if not path.is_file():
        raise ArtifactError(f"{path}: file not found")
    text = READERS[path.suffix](path)
    if text is None:
        raise ArtifactError(f"{path}: carries no swm provenance")
    try:
        record = json.loads(text) if isinstance(text, str) else text
    except json.JSONDecodeError as err:
        raise ArtifactError(f"{path}: provenance is not valid JSON ({err})") from None
    missing = [k for k in fields if k not in record] if isinstance(record, dict) else ["every field"]
    if missing:
        raise ArtifactError(f"{path}: provenance lacks {', '.join(missing)}; rebuild it with its rule")
    return record


def _from_parquet(path: Path):
    import pyarrow.parquet as pq

    try:
        meta = pq.read_schema(path).metadata or {}
    except Exception as err:  # pyarrow raises several types for a foreign or truncated file
        raise ArtifactError(f"{path}: not a readable Parquet file ({err})") from None
    return meta[PARQUET_KEY].decode() if PARQUET_KEY in meta else None


def _from_json(path: Path):
    try:
        return json.loads(path.read_text()).get("provenance")
    except (json.JSONDecodeError, UnicodeDecodeError, AttributeError) as err:
        raise ArtifactError(f"{path}: not a JSON object ({err})") from None


def _from_checkpoint(path: Path):
    import torch  # not through swm.models: every job runs this module, and its code must not grow by the models

    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # torch raises several types for a corrupt or foreign file
        raise ArtifactError(f"{path}: not a readable checkpoint ({type(err).__name__}: {err})") from None
    return payload.get("provenance") if isinstance(payload, dict) else None


def _from_latex(path: Path):
    header = []
    for line in path.read_text().splitlines():
        if not line.startswith(LATEX_MARK):
            break
        header.append(line[len(LATEX_MARK) :])
    return "\n".join(header) or None


def _from_png(path: Path):
    from PIL import Image

    with Image.open(path) as image:
        return image.text.get(PNG_KEY)


def _from_html(path: Path):
    head = path.read_text()
    if not head.startswith(HTML_MARK):
        return None
    return head[len(HTML_MARK) : head.find("-->")]


def _from_pdf(path: Path):
    # matplotlib writes the info dictionary uncompressed, the Subject as a literal string
    found = re.search(rb"/" + PDF_KEY.encode() + rb" \(((?:[^\\()]|\\.)*)\)", path.read_bytes(), re.S)
    return re.sub(rb"\\(.)", rb"\1", found[1]).decode() if found else None


READERS = {  # by file suffix: the artifact types that carry provenance
    ".parquet": _from_parquet,
    ".json": _from_json,
    ".pt": _from_checkpoint,
    ".tex": _from_latex,
    ".pdf": _from_pdf,
    ".html": _from_html,
    ".png": _from_png,
}
