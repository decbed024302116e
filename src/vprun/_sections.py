"""Building a frozen settings dataclass from a config section (used by the ``from_config``
constructors of :mod:`vprun.settings`, :mod:`vprun.tslip.settings` and :mod:`vprun.studies.settings`)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import MISSING, fields
from types import MappingProxyType
from typing import Any


def frozen(value: Any) -> Any:
    """Lists to tuples and dicts to read-only mappings, recursively."""
    if isinstance(value, list | tuple):
        return tuple(frozen(v) for v in value)
    if isinstance(value, Mapping):
        return MappingProxyType({k: frozen(v) for k, v in value.items()})
    return value


def section_of(cls, section: Mapping[str, Any], where: str):
    """Build the dataclass ``cls`` from the keys of ``section`` that are its fields.

    Keys the class does not know are left to the stages that own them (the config schema
    has already rejected unknown keys); a field missing from ``section`` is an error that
    names the config key.
    """
    if not isinstance(section, Mapping):
        raise TypeError(f"config {where} must be a mapping, got {type(section).__name__}")
    required = [
        f.name for f in fields(cls) if f.default is MISSING and f.default_factory is MISSING
    ]
    missing = [n for n in required if n not in section]
    if missing:
        raise KeyError(f"config {where} lacks {', '.join(f'{where}.{n}' for n in missing)}")
    return cls(**{f.name: frozen(section[f.name]) for f in fields(cls) if f.name in section})
