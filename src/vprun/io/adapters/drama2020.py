"""Adapter ``drama2020``: the paper's figshare data, in the one layout we can state.

The figshare files of Drama et al. (2020) could not be inspected offline, so
this adapter does not guess. It converts exactly this layout (folders and
``.zip`` archives may nest it anywhere):

* one C3D file per running trial, named ``S<nn>_<condition>_<trial>.c3d`` —
  ``S01_V0_01.c3d``, ``S10_C10_8.c3d`` — with ``condition`` one of ``V0``,
  ``V10``, ``C0``, ``C10``; each file holds the 12 contract markers
  (docs/data-contract.md §3) and two force plates (``FORCE_PLATFORM:USED = 2``);
* one subject table ``subjects.csv`` with the columns ``subject, mass_kg,
  height_m, leg_length_m`` (SI units), ``subject`` as in the file names;
* anything else must be documentation (``.pdf``, ``.txt``, ``.md``, ``.rst``,
  ``.html``, ``README*``, ``LICENSE*``), which is ignored.

Conversion copies each C3D to ``c3d/<subject>_<condition>_<trial:02d>.c3d``,
adding the parameter ``TRIAL_INFO:CONDITION`` from the file name (a file that
already carries a different condition is an error), and writes ``subjects.csv``
and, last, ``trials.csv``. Units, marker gaps and plate parameters are checked
later by the trial reader (``vprun.io.c3d``), like for any contract folder.
Any other layout ends in ``figshare layout not recognised: found …``; the
mapping for it must then be written, not guessed.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

import numpy as np
import pandas as pd

from vprun import constants
from vprun.outputs import write_csv

__all__ = ["ADAPTER", "CONTRACT_MARKERS", "Drama2020Adapter", "parse_trial_name"]

#: Marker labels every contract C3D holds (docs/data-contract.md §3).
CONTRACT_MARKERS = constants.LANDMARK_LABELS
CONDITIONS = constants.CONDITIONS
SUBJECT_COLUMNS = ("subject", "mass_kg", "height_m", "leg_length_m")
TRIAL_COLUMNS = ("subject", "condition", "trial", "file")

# \Z, not $: "$" also matches before a final newline, and "S01_V0_01.c3d\n" is no trial.
_TRIAL_RE = re.compile(
    rf"^(S\d{{2}})_({'|'.join(map(re.escape, CONDITIONS))})_(\d{{1,3}})\.c3d\Z", re.IGNORECASE
)
_DOC_SUFFIXES = frozenset({".pdf", ".txt", ".md", ".rst", ".html", ".htm"})
_DOC_STEMS = ("readme", "license", "licence")


def parse_trial_name(path: str) -> tuple[str, str, int] | None:
    """``(subject, condition, trial)`` from a trial file name, or ``None`` if it does not fit."""
    match = _TRIAL_RE.match(PurePosixPath(path).name)
    if match is None:
        return None
    subject, condition, trial = match.groups()
    if int(trial) < 1:
        return None
    return subject.upper(), condition.upper(), int(trial)


def _is_documentation(path: str) -> bool:
    p = PurePosixPath(path)
    return p.suffix.lower() in _DOC_SUFFIXES or p.name.lower().startswith(_DOC_STEMS)


def _parameter(c3d, group: str, name: str):
    try:
        return c3d["parameters"][group][name]["value"]
    except KeyError:
        return None


@dataclass(frozen=True)
class Drama2020Adapter:
    """The layout described in the module docstring."""

    name: str = "drama2020"
    expected: str = (
        "one C3D file per trial named S<nn>_<condition>_<trial>.c3d (condition V0, V10, C0 "
        "or C10, e.g. S01_V0_01.c3d) holding the 12 contract markers and 2 force plates, plus "
        "one subjects.csv with columns subject, mass_kg, height_m, leg_length_m; otherwise "
        "only documentation (.pdf, .txt, .md, README)"
    )

    def problems(self, files: Sequence[str]) -> list[str]:
        """What in ``files`` does not fit the expected layout (empty list: it fits)."""
        issues = []
        trials = [f for f in files if parse_trial_name(f) is not None]
        c3d_other = [f for f in files if f.lower().endswith(".c3d") and f not in trials]
        tables = [f for f in files if PurePosixPath(f).name.lower() == "subjects.csv"]
        other = [
            f
            for f in files
            if f not in trials
            and f not in c3d_other
            and f not in tables
            and not _is_documentation(f)
        ]
        if not trials:
            issues.append("no trial C3D file named S<nn>_<condition>_<trial>.c3d")
        if c3d_other:
            issues.append(
                "C3D files not named S<nn>_<condition>_<trial>.c3d: "
                + ", ".join(sorted(c3d_other)[:10])
            )
        if len(tables) != 1:
            issues.append(
                "no subjects.csv"
                if not tables
                else "several subjects.csv: " + ", ".join(sorted(tables))
            )
        if other:
            issues.append("files of no expected kind: " + ", ".join(sorted(other)[:10]))
        keys = [parse_trial_name(f) for f in trials]
        twice = sorted({f"{s}_{c}_{t}" for s, c, t in keys if keys.count((s, c, t)) > 1})
        if twice:
            issues.append("trials present more than once: " + ", ".join(twice))
        return issues

    def detect(self, files: Sequence[str]) -> bool:
        """True when ``files`` has exactly the expected layout."""
        return not self.problems(files)

    def convert(self, raw_dir: Path, out_dir: Path) -> None:
        """Write the contract folder ``out_dir`` from the files under ``raw_dir``.

        Raises
        ------
        AdapterError
            Naming the file and the problem: a bad subject table, a trial of an unknown
            subject, an unreadable C3D, missing marker labels, a plate count other than 2,
            or a stored condition that contradicts the file name.
        """
        import ezc3d

        from vprun.io.adapters.errors import AdapterError

        raw_dir, out_dir = Path(raw_dir), Path(out_dir)
        files = sorted(p.relative_to(raw_dir).as_posix() for p in raw_dir.rglob("*") if p.is_file())
        table_path = next(
            raw_dir / f for f in files if PurePosixPath(f).name.lower() == "subjects.csv"
        )
        subjects = _read_subjects(table_path, AdapterError)
        rows = []
        (out_dir / "c3d").mkdir(parents=True, exist_ok=True)
        for rel in files:
            key = parse_trial_name(rel)
            if key is None:
                continue
            subject, condition, trial = key
            src = raw_dir / rel
            if subject not in set(subjects["subject"]):
                raise AdapterError(f"{rel}: subject {subject} is not in {table_path.name}")
            try:
                c3d = ezc3d.c3d(str(src))
            except (OSError, RuntimeError, ValueError) as exc:
                raise AdapterError(f"{rel}: not a readable C3D file ({exc})") from None
            labels = [str(label).strip() for label in (_parameter(c3d, "POINT", "LABELS") or [])]
            missing = [m for m in CONTRACT_MARKERS if m not in labels]
            if missing:
                raise AdapterError(
                    f"{rel}: marker labels {', '.join(missing)} are missing "
                    f"(the file has {', '.join(labels) or 'none'})"
                )
            used = _parameter(c3d, "FORCE_PLATFORM", "USED")
            if used is None or len(used) != 1 or int(np.asarray(used)[0]) != 2:
                raise AdapterError(f"{rel}: FORCE_PLATFORM:USED must be 2, found {used}")
            stored = _parameter(c3d, "TRIAL_INFO", "CONDITION")
            if stored is not None and len(stored) and str(stored[0]).strip() != condition:
                raise AdapterError(
                    f"{rel}: TRIAL_INFO:CONDITION is {str(stored[0]).strip()!r} but the file "
                    f"name says {condition!r}"
                )
            if stored is None or not len(stored):
                c3d.add_parameter("TRIAL_INFO", "CONDITION", [condition])
            target = f"c3d/{subject}_{condition}_{trial:02d}.c3d"
            c3d.write(
                str(out_dir / target)
            )  # ezc3d needs the .c3d suffix; out_dir is a scratch folder
            rows.append(
                {"subject": subject, "condition": condition, "trial": trial, "file": target}
            )
        trials = pd.DataFrame(rows, columns=list(TRIAL_COLUMNS))
        trials["condition"] = pd.Categorical(
            trials["condition"], categories=list(CONDITIONS), ordered=True
        )
        trials = trials.sort_values(["subject", "condition", "trial"]).reset_index(drop=True)
        trials["condition"] = trials["condition"].astype(str)
        write_csv(subjects, out_dir / "subjects.csv")
        write_csv(trials, out_dir / "trials.csv")


def _read_subjects(path: Path, error: type[Exception]) -> pd.DataFrame:
    """The subject table, checked: contract columns, unique ids, positive SI values."""
    try:
        table = pd.read_csv(path, dtype={"subject": str})
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise error(f"{path.name}: not a readable CSV table ({exc})") from None
    missing = [c for c in SUBJECT_COLUMNS if c not in table.columns]
    if missing:
        raise error(
            f"{path.name}: columns {', '.join(missing)} are missing "
            f"(expected {', '.join(SUBJECT_COLUMNS)}; found {', '.join(map(str, table.columns))})"
        )
    table = table[list(SUBJECT_COLUMNS)].copy()
    if table["subject"].isna().any() or table["subject"].duplicated().any():
        raise error(f"{path.name}: subject ids must be present and unique")
    for column in SUBJECT_COLUMNS[1:]:
        values = pd.to_numeric(table[column], errors="coerce")
        if values.isna().any() or (values <= 0).any():
            raise error(f"{path.name}: column {column} must hold positive numbers (SI units)")
        table[column] = values.astype(float)
    return table.sort_values("subject").reset_index(drop=True)


ADAPTER = Drama2020Adapter()
