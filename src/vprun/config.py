"""Validation of the workflow configuration.

The workflow calls :func:`validate_config` at parse time, before any job is
scheduled. It validates as :func:`snakemake.utils.validate` does (JSON Schema
draft 2020-12, defaults filled in), with the schema read by libyaml, and turns
the first violation into one line that names the offending key and what is
allowed.

Before that, :func:`check_config_files` refuses config files that could run
code or expand without bound: a file that enables YTE templating
(``__use_yte__``; Snakemake would evaluate its Python expressions), a file
larger than :data:`MAX_CONFIG_BYTES`, or one with more than
:data:`MAX_YAML_ALIASES` aliases; and :func:`check_config_size` bounds what the
loaded configuration expands to (an alias bomb shares nodes in memory but
expands exponentially when printed or hashed). A violation message never
prints a value longer than :data:`MAX_SHOWN_CHARS` characters.
"""

from __future__ import annotations

import os
from collections.abc import MutableMapping
from typing import Any

__all__ = [
    "MAX_CONFIG_BYTES",
    "MAX_CONFIG_VALUES",
    "MAX_YAML_ALIASES",
    "ConfigError",
    "check_config_files",
    "check_config_size",
    "check_config_text",
    "describe_violation",
    "validate_config",
]

#: Largest config file read (bytes); the default config is about 12 kB.
MAX_CONFIG_BYTES = 1_000_000
#: Most YAML aliases (``*name``) in one config file.
MAX_YAML_ALIASES = 100
#: Most values (mappings, lists and scalars, counted as expanded) in the configuration.
MAX_CONFIG_VALUES = 100_000
#: Longest value shown in a message.
MAX_SHOWN_CHARS = 200


class ConfigError(ValueError):
    """The configuration violates the schema; the message names the key."""


def _short(value: Any) -> str:
    text = reprlib_repr(value)
    return text if len(text) <= MAX_SHOWN_CHARS else text[: MAX_SHOWN_CHARS - 3] + "..."


def reprlib_repr(value: Any) -> str:
    """``repr`` bounded in size for nested containers (never expands a huge value)."""
    import reprlib

    r = reprlib.Repr()
    r.maxlevel, r.maxdict, r.maxlist, r.maxstring, r.maxother = (
        3,
        8,
        8,
        MAX_SHOWN_CHARS,
        MAX_SHOWN_CHARS,
    )
    return r.repr(value)


def check_config_text(text: str, name: str = "<config>") -> None:
    """Refuse a config document that enables YTE, is too large or holds too many YAML aliases.

    Walks the YAML events without building the document, so nothing in it is
    evaluated or expanded.

    Raises
    ------
    ConfigError
        One line naming the file and the reason.
    """
    import yaml

    size = len(text.encode("utf-8", errors="replace"))
    if size > MAX_CONFIG_BYTES:
        raise ConfigError(
            f"config file {name!r} is {size} bytes; at most {MAX_CONFIG_BYTES} are read"
        )
    if "__use_yte__" in text:  # any form: block or flow style, JSON, quoted key
        raise ConfigError(
            f"config file {name!r} enables YTE templating (__use_yte__), which runs Python code at load "
            "time; vprun accepts plain YAML config files only"
        )
    aliases = 0
    try:
        # libyaml's parser when PyYAML has it (each config file is walked at every snakemake call)
        for event in yaml.parse(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
            if isinstance(event, yaml.AliasEvent):
                aliases += 1
                if aliases > MAX_YAML_ALIASES:
                    raise ConfigError(
                        f"config file {name!r} uses more than {MAX_YAML_ALIASES} YAML aliases; "
                        "write the values out"
                    )
    except yaml.YAMLError:
        pass  # Snakemake reports a malformed file itself


def check_config_files(paths) -> None:
    """:func:`check_config_text` for each config file in ``paths`` (missing files are left to Snakemake)."""
    for path in paths:
        path = str(path)
        try:
            size = os.path.getsize(path)
        except OSError:
            continue
        if size > MAX_CONFIG_BYTES:
            raise ConfigError(
                f"config file {path!r} is {size} bytes; at most {MAX_CONFIG_BYTES} are read"
            )
        with open(path, "rb") as fh:
            text = fh.read().decode("utf-8", errors="replace")
        check_config_text(text, path)


def check_config_size(config: Any, limit: int = MAX_CONFIG_VALUES) -> None:
    """Refuse a configuration that expands to more than ``limit`` values (shared nodes counted each time)."""
    count = 0
    stack = [(config, 0)]
    while stack:
        node, depth = stack.pop()
        count += 1
        if count > limit or depth > 50:
            raise ConfigError(
                f"invalid configuration: it expands to more than {limit} values or 50 levels "
                "(YAML aliases?); write a plain config file"
            )
        if isinstance(node, dict):
            stack.extend((v, depth + 1) for v in node.values())
            count += len(node)
        elif isinstance(node, list | tuple):
            stack.extend((v, depth + 1) for v in node)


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
    shown = _short(value)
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
        return f"config key '{key}' has the wrong type: got {shown} ({type(value).__name__}), allowed: {want}"
    if kind == "enum":
        return f"config key '{key}' = {shown} is not allowed; allowed values: {schema.get('enum')}"
    if kind in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        bounds = {
            k: schema[k]
            for k in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum")
            if k in schema
        }
        return f"config key '{key}' = {shown} is out of range; allowed: {bounds}"
    message = (
        error.message
        if len(error.message) <= MAX_SHOWN_CHARS
        else error.message[:MAX_SHOWN_CHARS] + "..."
    )
    return f"config key '{key}' = {shown}: {message}"


def _load_schema(path: str) -> dict:
    """The schema document (YAML or JSON), read with libyaml's parser when PyYAML has it."""
    import yaml

    with open(path, encoding="utf-8") as fh:
        # the schema is read whenever the workflow is parsed (every snakemake call): the C parser
        # takes a few ms for it, the pure-Python one tens of ms; the constructors are the same
        return yaml.load(fh, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # noqa: S506


def _default_filling(validator_class):
    """``validator_class`` whose ``properties`` keyword also fills in each property's ``default``."""
    from jsonschema import validators

    validate_properties = validator_class.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        for name, subschema in properties.items():
            if "default" in subschema:
                instance.setdefault(name, subschema["default"])
        yield from validate_properties(validator, properties, instance, schema)

    return validators.extend(validator_class, {"properties": set_defaults})


def validate_config(config: MutableMapping[str, Any], schema_path: str) -> MutableMapping[str, Any]:
    """Validate ``config`` in place against the schema at ``schema_path``.

    Defaults declared in the schema are filled in. The validation is the one
    :func:`snakemake.utils.validate` does for a dict (JSON Schema draft 2020-12, a ``default`` of
    a property filled in where the key is absent, the first violation reported, ``$ref`` to other
    schema files resolved relative to ``schema_path``), with the schema read by libyaml.

    Raises
    ------
    ConfigError
        With a message naming the first offending key and what is allowed.
    """
    from pathlib import Path
    from urllib.parse import urlparse
    from urllib.request import url2pathname

    import jsonschema
    from referencing import Registry, Resource  # jsonschema's reference resolver (its dependency)

    check_config_size(config)
    schema = _load_schema(schema_path)
    # relative $refs resolve against the schema file, never against a remote $id
    schema["$id"] = Path(schema_path).resolve().as_uri()
    registry = Registry(
        retrieve=lambda uri: Resource.from_contents(_load_schema(url2pathname(urlparse(uri).path)))
    ).with_resource(uri=schema["$id"], resource=Resource.from_contents(schema))
    validator = _default_filling(jsonschema.Draft202012Validator)(schema, registry=registry)
    try:
        validator.validate(config)
    except jsonschema.ValidationError as exc:
        raise ConfigError("invalid configuration: " + describe_violation(exc)) from None
    return config
