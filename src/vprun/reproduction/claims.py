"""The claims registry (``config/paper_claims.yaml``): every number the paper states, and how to get ours.

A claim is one number (or one bound / interval) printed in the paper, with

* ``id``: unique, stable (``t1.m1.vp_x_100.V0.mean``, ``sim.stepdown.peak_grf_z.step0.lo``, ...);
* ``section``: the paper section it belongs to (one of :data:`SECTIONS`, in the paper's order);
* ``quantity`` and ``unit`` (paper units: cm, %, BW, deg, s, m/s, or ``1`` for dimensionless);
* ``value`` (a point value) or ``low`` / ``high`` (an interval or a one-sided bound such as
  "p < 0.001" = ``high: 0.001``);
* ``tolerance``: what the printed rounding implies (half a unit of the last printed digit), in ``unit``;
* ``source``: ``{where: ..., quote: ...}``, the table / paragraph and the sentence, quoted;
* ``outputs``: the pipeline outputs the expression reads (paths under ``results/``);
* ``expr``: a Python expression over the helpers of :mod:`vprun.reproduction.evaluate`
  (``cell``, ``cells``, ``nc``, ``ncattr``, ``fold``, ``np`` ...) that yields our number in ``unit``;
  ``null`` where the paper's sentence admits no unambiguous computation (status ``not_computed``,
  with ``explanation``);
* ``data``: ``experiment`` (needs the real recordings: not comparable on synthetic data),
  ``simulation`` (comparable on any data source) or ``parameter`` (a model parameter);
* optional ``explanation``: the known cause when ours differs (shown only when it does).
"""

from __future__ import annotations

import ast
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

__all__ = ["SECTIONS", "DATA_KINDS", "Claim", "ClaimsError", "load_claims", "expression_outputs"]

#: The paper's sections, in the paper's order (the report follows it).
SECTIONS: tuple[str, ...] = (
    "2.1 Experimental methods",
    "2.2 Simulation methods",
    "3.1 Experimental results",
    "3.2 Simulation results",
    "4.1 VP quality and location in human gait",
    "4.2 Experiments vs. model",
    "5 Conclusion",
    "A.1 TSLIP model parameters",
    "A.2 Controller",
    "A.4 Simulated GRFs and impulses",
)

DATA_KINDS = ("experiment", "simulation", "parameter")

#: helper names an expression may call (see vprun.reproduction.evaluate)
_READERS = ("cell", "cells", "nc", "ncattr", "ncjson")


class ClaimsError(ValueError):
    """The claims registry is malformed; the message names the claim and the field."""


@dataclass(frozen=True)
class Claim:
    """One number of the paper (see the module docstring for the fields)."""

    id: str
    section: str
    quantity: str
    unit: str
    tolerance: float
    source_where: str
    source_quote: str
    data: str
    outputs: tuple[str, ...]
    expr: str | None
    value: float | None = None
    low: float | None = None
    high: float | None = None
    explanation: str = ""
    figures: tuple[str, ...] = field(default_factory=tuple)

    @property
    def source(self) -> str:
        return f'{self.source_where}: "{self.source_quote}"'

    def paper_text(self) -> str:
        """The paper's number as a short text (value, interval or bound)."""
        if self.value is not None:
            return f"{self.value:g}"
        if self.low is not None and self.high is not None:
            return f"{self.low:g} to {self.high:g}"
        if self.high is not None:
            return f"< {self.high:g}"
        return f"> {self.low:g}"


def _num(x: Any, cid: str, key: str) -> float | None:
    if x is None:
        return None
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise ClaimsError(f"claim {cid}: {key} must be a number, got {x!r}") from None
    if not math.isfinite(v):
        raise ClaimsError(f"claim {cid}: {key} must be finite, got {x!r}")
    return v


def expression_outputs(expr: str) -> list[str]:
    """The output paths an expression reads: first (string) argument of every reader call."""
    tree = ast.parse(expr, mode="eval")
    paths = []
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in _READERS
        ):
            if (
                not node.args
                or not isinstance(node.args[0], ast.Constant)
                or not isinstance(node.args[0].value, str)
            ):
                raise ValueError(
                    f"{node.func.id}() needs the output path as a string literal first"
                )
            paths.append(node.args[0].value)
    return paths


def _claim(raw: Mapping[str, Any]) -> Claim:
    cid = str(raw.get("id", "")).strip()
    if not cid:
        raise ClaimsError(f"a claim has no id: {dict(raw)}")
    for key in ("section", "quantity", "unit", "tolerance", "source", "data", "outputs"):
        if key not in raw:
            raise ClaimsError(f"claim {cid}: missing field {key!r}")
    if raw["section"] not in SECTIONS:
        raise ClaimsError(f"claim {cid}: section {raw['section']!r} is not one of {list(SECTIONS)}")
    if raw["data"] not in DATA_KINDS:
        raise ClaimsError(f"claim {cid}: data {raw['data']!r} is not one of {list(DATA_KINDS)}")
    src = raw["source"]
    if not isinstance(src, Mapping) or not src.get("where") or not src.get("quote"):
        raise ClaimsError(f"claim {cid}: source needs 'where' and 'quote'")
    value, low, high = (_num(raw.get(k), cid, k) for k in ("value", "low", "high"))
    if value is None and low is None and high is None:
        raise ClaimsError(f"claim {cid}: give value, or low and/or high")
    if value is not None and (low is not None or high is not None):
        raise ClaimsError(f"claim {cid}: value and low/high are exclusive")
    if low is not None and high is not None and low > high:
        raise ClaimsError(f"claim {cid}: low {low} > high {high}")
    tol = _num(raw["tolerance"], cid, "tolerance")
    if tol is None or tol < 0:
        raise ClaimsError(f"claim {cid}: tolerance must be >= 0")
    outputs = tuple(str(p) for p in (raw["outputs"] or ()))
    expr = raw.get("expr")
    if expr is not None:
        expr = str(expr).strip()
        try:
            used = expression_outputs(expr)
        except (SyntaxError, ValueError) as exc:
            raise ClaimsError(f"claim {cid}: expr does not parse: {exc}") from None
        missing = sorted(set(used) - set(outputs))
        if missing:
            raise ClaimsError(f"claim {cid}: expr reads {missing}, not listed in outputs")
        if not used:
            raise ClaimsError(f"claim {cid}: expr reads no pipeline output")
    elif not raw.get("explanation"):
        raise ClaimsError(f"claim {cid}: expr is null, so explanation must say why")
    return Claim(
        id=cid,
        section=raw["section"],
        quantity=str(raw["quantity"]),
        unit=str(raw["unit"]),
        tolerance=tol,
        source_where=str(src["where"]),
        source_quote=str(src["quote"]),
        data=raw["data"],
        outputs=outputs,
        expr=expr,
        value=value,
        low=low,
        high=high,
        explanation=str(raw.get("explanation") or "").strip(),
        figures=tuple(raw.get("figures") or ()),
    )


def load_claims(path: str | os.PathLike[str]) -> list[Claim]:
    """Read and check the registry; claims come back in the paper's section order (stable)."""
    with open(Path(path), encoding="utf-8") as fh:
        # libyaml's parser when PyYAML has it (the registry is read whenever the workflow is parsed;
        # the pure-Python parser takes seconds for it), with the same safe constructors
        doc = yaml.load(fh, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # noqa: S506
    if not isinstance(doc, Mapping) or not isinstance(doc.get("claims"), Sequence):
        raise ClaimsError(f"{path}: expected a mapping with a 'claims' list")
    claims = [_claim(c) for c in doc["claims"]]
    seen: set[str] = set()
    for c in claims:
        if c.id in seen:
            raise ClaimsError(f"claim id {c.id!r} appears twice")
        seen.add(c.id)
    order = {s: k for k, s in enumerate(SECTIONS)}
    return sorted(claims, key=lambda c: order[c.section])
