"""Lab profiles: how one lab's C3D exports map onto the data contract (docs/data-contract.md).

A profile says

- which of the lab's marker labels give each of the twelve contract landmarks
  (a landmark may be the mean of several markers, and may have alternatives,
  e.g. the PSIS midpoint or a sacrum marker);
- the lab's axes: which file axis points forward (the running direction) and
  which points up; the reader rotates everything into the contract frame
  (X forward, Y left, Z up);
- the lab's condition names and how they map onto V0, V10, C0 and C10;
- the file-name pattern of the lab's trials;
- optionally, the units of the plate channels when the file's ``ANALOG:UNITS``
  do not name them (some Vicon Workstation exports label calibrated N and
  N·mm channels "V").

Profiles are YAML files, shipped under ``config/labs/`` (``contract.yaml``,
``plug-in-gait.yaml``); :func:`load_lab_profile` loads one by name or path.
Which plates carry steps -1 and 0 and the plate-level tolerance come from the
``lab:`` section of the workflow config (:func:`lab_profile_for`, from
:class:`vprun.settings.LabSettings`).
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING

import numpy as np

from vprun.constants import CONDITIONS, LANDMARK_LABELS

if TYPE_CHECKING:
    from vprun.settings import LabSettings

__all__ = [
    "CONTRACT_PROFILE",
    "LabProfile",
    "LabProfileError",
    "available_profiles",
    "lab_profile_for",
    "lab_profile_path",
    "lab_profiles_dir",
    "load_lab_profile",
]

_AXES = {"x": 0, "y": 1, "z": 2}
_PROFILE_KEYS = {
    "name",
    "description",
    "landmarks",
    "axes",
    "conditions",
    "file_pattern",
    "plate_units",
}


class LabProfileError(ValueError):
    """A lab profile is malformed or cannot be found; the message says which and why."""


def _axis_vector(spec: str, what: str) -> np.ndarray:
    m = re.fullmatch(r"\s*([+-]?)\s*([xyzXYZ])\s*", str(spec))
    if not m:
        raise LabProfileError(f"axes.{what} must be one of +x, -x, +y, -y, +z, -z; got {spec!r}")
    v = np.zeros(3)
    v[_AXES[m.group(2).lower()]] = -1.0 if m.group(1) == "-" else 1.0
    return v


@dataclass(frozen=True)
class LabProfile:
    """How a lab's C3D files map onto the data contract.

    Attributes
    ----------
    name : str
        Profile name (e.g. ``contract``, ``plug-in-gait``).
    landmarks : mapping of str to tuple of tuple of str
        Contract landmark -> alternatives; each alternative is a tuple of the
        lab's marker labels whose mean gives the landmark. The first
        alternative whose labels are all in the file is used.
    forward_axis, up_axis : str
        File axis of the running direction and of "up", e.g. ``"+x"``,
        ``"+y"`` (BTS labs are Y-up).
    conditions : mapping of str to str
        Lab condition name (``TRIAL_INFO:CONDITION``, file names) -> contract
        condition.
    file_pattern : str or None
        Regular expression with named groups ``subject``, ``condition`` and
        ``trial`` matched against a trial's file name.
    plate_units : mapping or None
        ``{"force": ..., "moment": ...}``: units of the plate channels, used
        only where ``ANALOG:UNITS`` does not name a force/moment unit.
    plates : "auto" or tuple of two int
        1-based file plate indices of step -1 and step 0, or ``"auto"`` (the
        plates in the order the runner loads them).
    plate_level_tolerance_m : float
        Largest height difference between a plate's four corners (m) that is
        accepted; the surface height is then their mean.
    description : str
    """

    name: str
    landmarks: Mapping[str, tuple[tuple[str, ...], ...]]
    forward_axis: str = "+x"
    up_axis: str = "+z"
    conditions: Mapping[str, str] = field(
        default_factory=lambda: MappingProxyType({c: c for c in CONDITIONS})
    )
    file_pattern: str | None = None
    plate_units: Mapping[str, str] | None = None
    plates: str | tuple[int, int] = "auto"
    plate_level_tolerance_m: float = 0.005
    description: str = ""

    def __post_init__(self):
        missing = [m for m in LANDMARK_LABELS if m not in self.landmarks]
        extra = [m for m in self.landmarks if m not in LANDMARK_LABELS]
        if missing or extra:
            raise LabProfileError(
                f"lab profile {self.name!r}: landmarks must be exactly the twelve contract landmarks; "
                f"missing {missing}, unknown {extra}"
            )
        for mark, alts in self.landmarks.items():
            if not alts or any(
                not alt or any(not isinstance(s, str) or not s for s in alt) for alt in alts
            ):
                raise LabProfileError(
                    f"lab profile {self.name!r}: landmark {mark} has an empty marker list"
                )
        self.rotation()  # validates the axes
        bad = {k: v for k, v in self.conditions.items() if v not in CONDITIONS}
        if bad:
            raise LabProfileError(
                f"lab profile {self.name!r}: conditions map onto unknown contract conditions "
                f"{bad}; allowed: {', '.join(CONDITIONS)}"
            )
        if self.file_pattern is not None:
            try:
                rx = re.compile(self.file_pattern)
            except re.error as exc:
                raise LabProfileError(
                    f"lab profile {self.name!r}: file_pattern is not a regular expression: {exc}"
                ) from None
            if not {"subject", "condition", "trial"} <= set(rx.groupindex):
                raise LabProfileError(
                    f"lab profile {self.name!r}: file_pattern needs the named groups "
                    "subject, condition and trial"
                )
        if self.plate_units is not None and set(self.plate_units) - {"force", "moment"}:
            raise LabProfileError(
                f"lab profile {self.name!r}: plate_units takes keys force and moment"
            )
        if self.plates != "auto":
            pl = tuple(self.plates)
            if len(pl) != 2 or any(int(k) != k or k < 1 for k in pl) or pl[0] == pl[1]:
                raise LabProfileError(
                    f"lab.plates must be 'auto' or two different 1-based plate indices, got "
                    f"{self.plates!r}"
                )
        if not 0 <= float(self.plate_level_tolerance_m) <= 0.1:
            raise LabProfileError(
                f"lab.plate_level_tolerance_m must be in [0, 0.1] m, got "
                f"{self.plate_level_tolerance_m!r}"
            )

    def rotation(self) -> np.ndarray:
        """Rotation (3, 3) from file axes to the contract frame: ``v_contract = R @ v_file``."""
        fwd = _axis_vector(self.forward_axis, "forward")
        up = _axis_vector(self.up_axis, "up")
        if abs(fwd @ up) > 0:
            raise LabProfileError(
                f"lab profile {self.name!r}: forward axis {self.forward_axis} and up axis "
                f"{self.up_axis} must be different axes"
            )
        left = np.cross(up, fwd)
        return np.vstack([fwd, left, up])

    def resolve_landmarks(
        self, labels: Sequence[str]
    ) -> tuple[dict[str, tuple[int, ...]], dict[str, str]]:
        """Indices into ``labels`` of the markers that give each landmark.

        Returns
        -------
        found : dict
            Landmark -> indices (their mean is the landmark).
        missing : dict
            Landmark -> what the profile looked for (e.g. ``"RASI+RPSI or SACR"``).
        """
        where: dict[str, int] = {}
        for k, lab in enumerate(labels):
            where.setdefault(lab, k)
        found, missing = {}, {}
        for mark in LANDMARK_LABELS:
            for alt in self.landmarks[mark]:
                if all(s in where for s in alt):
                    found[mark] = tuple(where[s] for s in alt)
                    break
            else:
                missing[mark] = " or ".join("+".join(alt) for alt in self.landmarks[mark])
        return found, missing

    def contract_condition(self, lab_condition: str) -> str:
        """The contract condition of a lab condition name (unchanged when the profile does not map it)."""
        return self.conditions.get(lab_condition, lab_condition)

    def parse_file_name(self, file_name: str | os.PathLike[str]) -> dict[str, str] | None:
        """``{"subject", "condition" (contract name), "trial"}`` from a file name, or None if it does not match."""
        if self.file_pattern is None:
            return None
        m = re.fullmatch(self.file_pattern, Path(file_name).name)
        if m is None:
            return None
        out = {k: m.group(k) for k in ("subject", "condition", "trial")}
        out["condition"] = self.contract_condition(out["condition"])
        return out

    def with_plates(
        self, plates="auto", plate_level_tolerance_m: float | None = None
    ) -> LabProfile:
        """A copy with the plate assignment (and tolerance) from the config."""
        pl = plates if plates == "auto" else tuple(int(k) for k in plates)
        tol = (
            self.plate_level_tolerance_m
            if plate_level_tolerance_m is None
            else float(plate_level_tolerance_m)
        )
        return replace(self, plates=pl, plate_level_tolerance_m=tol)


CONTRACT_PROFILE = LabProfile(
    name="contract",
    landmarks=MappingProxyType({m: ((m,),) for m in LANDMARK_LABELS}),
    description="The data contract itself: the twelve landmark labels, X forward, Z up.",
)


def lab_profiles_dir() -> Path:
    """Directory of the shipped profiles (``config/labs`` of the project).

    ``VPRUN_LABS_DIR`` overrides it; otherwise ``config/labs`` under the
    current directory, then the one of the source tree this package lives in.
    """
    env = os.environ.get("VPRUN_LABS_DIR")
    if env:
        return Path(env)
    cwd = Path("config") / "labs"  # relative, so that workflow inputs stay relative paths
    if cwd.is_dir():
        return cwd
    return Path(__file__).resolve().parents[3] / "config" / "labs"


def available_profiles() -> list[str]:
    """Names of the profiles in :func:`lab_profiles_dir`."""
    d = lab_profiles_dir()
    return sorted(p.stem for p in d.glob("*.yaml")) if d.is_dir() else []


def _alternatives(mark: str, value, source) -> tuple[tuple[str, ...], ...]:
    """YAML landmark value -> alternatives: "M", [M1, M2] (mean) or {any_of: [...]}."""
    if isinstance(value, Mapping):
        if set(value) != {"any_of"} or not isinstance(value["any_of"], list):
            raise LabProfileError(f"{source}: landmark {mark}: a mapping must be {{any_of: [...]}}")
        alts = value["any_of"]
    else:
        alts = [value]
    out = []
    for alt in alts:
        if isinstance(alt, str):
            out.append((alt.strip(),))
        elif isinstance(alt, list) and all(isinstance(s, str) for s in alt):
            out.append(tuple(s.strip() for s in alt))
        else:
            raise LabProfileError(
                f"{source}: landmark {mark}: expected a label or a list of labels, got {alt!r}"
            )
    return tuple(out)


def lab_profile_path(name_or_path: str | os.PathLike[str]) -> Path:
    """The YAML file of a profile name (``config/labs/<name>.yaml``) or path.

    Raises
    ------
    LabProfileError
        Unknown name (the message lists the available ones) or missing file.
    """
    text = str(name_or_path)
    path = Path(text)
    if not (text.endswith((".yaml", ".yml")) or os.sep in text or "/" in text):
        path = lab_profiles_dir() / f"{text}.yaml"
        if not path.is_file():
            raise LabProfileError(
                f"unknown lab profile {text!r}; available: {', '.join(available_profiles()) or 'none'}"
                f" (in {lab_profiles_dir()}), or give the path of a profile YAML file"
            )
    if not path.is_file():
        raise LabProfileError(f"lab profile file not found: {path}")
    return path


def load_lab_profile(name_or_path: str | os.PathLike[str] | LabProfile) -> LabProfile:
    """Load a lab profile by name (``config/labs/<name>.yaml``) or from a YAML path.

    Raises
    ------
    LabProfileError
        Unknown name (the message lists the available ones), unreadable or
        malformed file.
    """
    import yaml

    if isinstance(name_or_path, LabProfile):
        return name_or_path
    path = lab_profile_path(name_or_path)
    try:
        raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise LabProfileError(f"lab profile {path}: cannot read YAML: {exc}") from None
    if not isinstance(raw, Mapping):
        raise LabProfileError(f"lab profile {path}: expected a mapping at the top level")
    unknown = set(raw) - _PROFILE_KEYS
    if unknown:
        raise LabProfileError(
            f"lab profile {path}: unknown key(s) {sorted(unknown)}; allowed: {sorted(_PROFILE_KEYS)}"
        )
    marks = raw.get("landmarks")
    if not isinstance(marks, Mapping):
        raise LabProfileError(
            f"lab profile {path}: 'landmarks' must map each contract landmark to marker labels"
        )
    axes = raw.get("axes") or {}
    if not isinstance(axes, Mapping) or set(axes) - {"forward", "up"}:
        raise LabProfileError(f"lab profile {path}: 'axes' takes the keys forward and up")
    conditions = raw.get("conditions") or {c: c for c in CONDITIONS}
    if not isinstance(conditions, Mapping):
        raise LabProfileError(
            f"lab profile {path}: 'conditions' must map lab condition names to contract ones"
        )
    units = raw.get("plate_units")
    if units is not None and not isinstance(units, Mapping):
        raise LabProfileError(
            f"lab profile {path}: 'plate_units' must be a mapping {{force: ..., moment: ...}}"
        )
    return LabProfile(
        name=str(raw.get("name") or path.stem),
        landmarks=MappingProxyType(
            {str(k): _alternatives(str(k), v, path) for k, v in marks.items()}
        ),
        forward_axis=str(axes.get("forward", "+x")),
        up_axis=str(axes.get("up", "+z")),
        conditions=MappingProxyType({str(k): str(v) for k, v in conditions.items()}),
        file_pattern=raw.get("file_pattern"),
        plate_units=None
        if units is None
        else MappingProxyType({str(k): str(v) for k, v in units.items()}),
        description=str(raw.get("description") or ""),
    )


def lab_profile_for(lab: LabSettings) -> LabProfile:
    """The profile named by ``lab`` (the config's ``lab`` section), with its plates and tolerance."""
    return load_lab_profile(lab.profile).with_plates(lab.plates, lab.plate_level_tolerance_m)
