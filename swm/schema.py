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


def check(instance, checker, what: str, every: bool = False) -> None:
    """Fail with one line naming ``what`` and the key if ``instance`` does not fit (``checker``
    from ``validator``); ``every``: naming each misfit, not only the most telling one."""
    from jsonschema.exceptions import best_match

    errors = list(checker.iter_errors(instance))
    if not errors:
        return
    said = [_said(err) for err in (errors if every else [best_match(errors)])]
    (where, text), rest = said[0], said[1:]
    first = f"{what}{' key ' + where if where else ''}: {text}"
    raise PipelineError("; ".join([first, *(f"key {where}: {text}" if where else text for where, text in rest)]))


def _said(err) -> tuple[str, str]:
    """The dotted key of ``err`` and what is wrong there."""
    message = err.schema.get("message") if isinstance(err.schema, dict) else None
    text = message.replace("{value}", repr(err.instance)).replace("{error}", err.message) if message else err.message
    return ".".join(map(str, err.absolute_path)), text
