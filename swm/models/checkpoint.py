"""Checkpoints: the state_dict, the exact model config and the provenance, loaded weights-only."""

from __future__ import annotations

import io
from pathlib import Path

import torch

from swm.errors import ArtifactError
from swm.io import atomic_path, dumps
from swm.models import FamilyError, model_from_config
from swm.models.base import WorldModel


def save(path: str | Path, model: WorldModel, provenance: dict, **facts) -> None:
    payload = {"state_dict": model.state_dict(), "model_config": model.config, "provenance": dumps(provenance), **facts}
    buffer = io.BytesIO()  # a file object gives the archive a fixed inner name, not the temp file's
    torch.save(payload, buffer)
    with atomic_path(path) as tmp:
        tmp.write_bytes(buffer.getvalue())


def reason(err: Exception) -> str:
    """The error's type and first sentence: torch's messages run to paragraphs."""
    return f"{type(err).__name__}: {str(err).strip().splitlines()[0].split('. ')[0] if str(err).strip() else ''}"


def load_payload(path: str | Path) -> dict:
    """The checkpoint's dict, checked to be an swm checkpoint."""
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise ArtifactError(f"{path}: file not found") from None
    except Exception as err:  # torch raises several types for a corrupt or foreign file
        raise ArtifactError(
            f"{path}: not a readable checkpoint, truncated or another kind of file? ({reason(err)})"
        ) from None
    if not isinstance(payload, dict) or "model_config" not in payload or "state_dict" not in payload:
        raise ArtifactError(f"{path}: not an swm checkpoint (no model_config/state_dict)")
    return payload


def load(path: str | Path) -> tuple[WorldModel, dict]:
    """The model in eval mode, and the checkpoint's other fields."""
    payload = load_payload(path)
    config = payload["model_config"]
    try:
        model = model_from_config(config)
        model.load_state_dict(payload["state_dict"])
    except FamilyError as err:  # retraining would not help: the family's code must change
        raise ArtifactError(f"{path}: cannot rebuild its model from its config: {err}") from None
    except (KeyError, TypeError, ValueError, RuntimeError) as err:  # unknown kind or options; weights of another shape
        raise ArtifactError(
            f"{path}: its model ({config.get('kind')}, N={config.get('n')}) does not fit this code's "
            f"models and state layout; retrain it ({reason(err)})"
        ) from None
    model.eval()
    return model, {k: v for k, v in payload.items() if k != "state_dict"}
