"""JSON-schema checks of the project's own inputs (the study config, the claims ledger, the
paper's numbers, the macro sets), each failing with one line that names the file and key.

A schema part may carry ``message`` (this project's keyword): the line printed when that part
fails, ``{value}`` in it standing for the failing value and ``{error}`` for the validator's
own wording."""

from __future__ import annotations

from swm.errors import PipelineError


def validator(schema: dict, registry=None):
    from jsonschema import Draft202012Validator

    return Draft202012Validator(schema, **({"registry": registry} if registry else {}))


def by_kind(key: str, rules: dict[str, dict]) -> list[dict]:
    """One rule per value of the discriminator ``key`` (``of``, ``kind``), for an allOf."""
    return [{"if": {"properties": {key: {"const": k}}, "required": [key]}, "then": rule} for k, rule in rules.items()]


def exactly(required, optional, message: str, also=()) -> dict:
    """An object of the ``required`` keys and any ``optional`` ones (``also``: keys that are
    checked elsewhere), and no others; ``message`` says what it takes."""
    return {
        "type": "object",
        "required": list(required),
        "properties": {k: {} for k in (*also, *required, *optional)},
        "additionalProperties": False,
        "message": message + "; {error}",
    }


def check(instance, checker, what: str) -> None:
    """Fail with one line naming ``what`` and the key if ``instance`` does not fit (``checker``
    from ``validator``)."""
    from jsonschema.exceptions import best_match

    err = best_match(checker.iter_errors(instance))
    if err is None:
        return
    message = err.schema.get("message") if isinstance(err.schema, dict) else None
    text = message.replace("{value}", repr(err.instance)).replace("{error}", err.message) if message else err.message
    where = ".".join(map(str, err.absolute_path))
    raise PipelineError(f"{what}{' key ' + where if where else ''}: {text}")
