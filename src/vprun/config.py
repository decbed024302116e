"""Validation of the workflow configuration.

The workflow calls :func:`validate_config` at parse time, before any job is
scheduled. It validates with :func:`snakemake.utils.validate` (JSON Schema
draft 2020-12, defaults filled in) and turns the first violation into one line
that names the offending key and what is allowed.
"""

from __future__ import annotations

from collections.abc import MutableMapping
from typing import Any

__all__ = ["ConfigError", "describe_violation", "validate_config"]


class ConfigError(ValueError):
    """The configuration violates the schema; the message names the key."""


def _key_path(path) -> str:
    parts = [str(p) if not isinstance(p, int) else f"[{p}]" for p in path]
    out = ""
    for part in parts:
        out += part if part.startswith("[") or not out else f".{part}"
    return out or "<top level>"


def describe_violation(error) -> str:
    """One line for a :class:`jsonschema.ValidationError`: key, value, what is allowed."""
    key = _key_path(error.absolute_path)
    schema = error.schema if isinstance(error.schema, dict) else {}
    kind = error.validator
    value = error.instance
    if kind == "additionalProperties":
        allowed = sorted(schema.get("properties", {}))
        extra = sorted(set(value) - set(allowed)) if isinstance(value, dict) else []
        where = "" if key == "<top level>" else f" under '{key}'"
        return (
            f"unknown config key{'s' if len(extra) > 1 else ''} "
            f"{', '.join(repr(e) for e in extra)}{where}; allowed keys: {', '.join(allowed)}"
        )
    if kind == "required":
        return f"config key '{key}': {error.message}"
    if kind == "type":
        want = schema.get("type")
        return f"config key '{key}' has the wrong type: got {value!r} ({type(value).__name__}), allowed: {want}"
    if kind == "enum":
        return f"config key '{key}' = {value!r} is not allowed; allowed values: {schema.get('enum')}"
    if kind in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        bounds = {k: schema[k] for k in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum") if k in schema}
        return f"config key '{key}' = {value!r} is out of range; allowed: {bounds}"
    if kind in ("minItems", "maxItems", "uniqueItems"):
        return f"config key '{key}' = {value!r}: {error.message}"
    return f"config key '{key}' = {value!r}: {error.message}"


def validate_config(config: MutableMapping[str, Any], schema_path: str) -> MutableMapping[str, Any]:
    """Validate ``config`` in place against the schema at ``schema_path``.

    Defaults declared in the schema are filled in.

    Raises
    ------
    ConfigError
        With a message naming the first offending key and what is allowed.
    """
    import jsonschema
    from snakemake.exceptions import WorkflowError
    from snakemake.utils import validate

    try:
        validate(config, schema_path)
    except WorkflowError as exc:
        # snakemake wraps the jsonschema error while handling it: it is the context.
        cause = exc.__context__ if isinstance(exc.__context__, jsonschema.ValidationError) else None
        if cause is None:
            raise
        raise ConfigError("invalid configuration: " + describe_violation(cause)) from None
    return config
