"""Writing contract C3D trial files with ezc3d (docs/data-contract.md), and the plate geometry.

:func:`write_trial` writes a contract file from SI arrays (used by the
synthetic generator and the tests): the 12 landmark markers (``POINT:UNITS``
mm, 250 Hz) and two force plates of ``TYPE`` 2 (channels ``Fx1..Mz1``,
``Fx2..Mz2`` in N and N·mm, 1000 Hz). :class:`PlateGeometry` and
:func:`contract_plates` describe the plates; :func:`plate_channels` converts a
load given in the lab frame (GRF on the subject, CoP, free moment) into the
six channels a plate records (plate frame, moments about the transducer
origin). Reading is :mod:`vprun.io.c3d`; every public name here is also
importable from there.

Plate frame (docs/data-contract.md, AMTI, z down): Xp = +X, Yp = -Y, Zp = -Z.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from vprun.constants import ANALOG_RATE_HZ, LANDMARK_LABELS, POINT_RATE_HZ

__all__ = [
    "ANALOG_LABELS",
    "PLATE_TO_LAB",
    "PlateGeometry",
    "contract_plates",
    "plate_channels",
    "write_trial",
]

#: Analog channel labels: plate 1 then plate 2, each Fx, Fy, Fz, Mx, My, Mz.
ANALOG_LABELS: tuple[str, ...] = tuple(
    f"{name}{plate}" for plate in (1, 2) for name in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
)
#: Rotation lab -> plate frame (and back: it is its own inverse).
PLATE_TO_LAB = np.diag([1.0, -1.0, -1.0])


@dataclass(frozen=True)
class PlateGeometry:
    """Geometry of one force plate (SI, lab frame).

    Attributes
    ----------
    centre_m : tuple of float
        Centre of the top surface (x, y, z), m, lab frame.
    size_m : tuple of float
        Length along X and width along Y, m.
    origin_m : tuple of float
        Vector from the transducer origin to the surface centre in plate
        coordinates (m); its z is negative (the surface is above the transducer).
    """

    centre_m: tuple[float, float, float]
    size_m: tuple[float, float] = (0.9, 0.6)
    origin_m: tuple[float, float, float] = (0.0, 0.0, -0.040)

    def __post_init__(self):
        if self.origin_m[2] >= 0:
            raise ValueError(
                f"origin_m z must be negative (surface above transducer), got {self.origin_m}"
            )
        if min(self.size_m) <= 0:
            raise ValueError(f"size_m must be positive, got {self.size_m}")

    def corners_m(self) -> np.ndarray:
        """CORNERS (3, 4), m, lab frame, order (+Xp,+Yp), (-Xp,+Yp), (-Xp,-Yp), (+Xp,-Yp)."""
        cx, cy, cz = self.centre_m
        hx, hy = self.size_m[0] / 2, self.size_m[1] / 2
        # Yp = -Y, so +Yp is the lab's -Y side.
        return np.array(
            [
                [cx + hx, cy - hy, cz],
                [cx - hx, cy - hy, cz],
                [cx - hx, cy + hy, cz],
                [cx + hx, cy + hy, cz],
            ]
        ).T


def contract_plates(
    plate2_z_m: float, *, origin_m=(0.0, 0.0, -0.040)
) -> tuple[PlateGeometry, PlateGeometry]:
    """The two contract plates: plate 1 at (0, 0, 0), plate 2 at (1.8, 0, ``plate2_z_m``) m."""
    origin = tuple(float(v) for v in origin_m)
    return (
        PlateGeometry(centre_m=(0.0, 0.0, 0.0), origin_m=origin),
        PlateGeometry(centre_m=(1.8, 0.0, float(plate2_z_m)), origin_m=origin),
    )


def plate_channels(grf_on_subject, cop, free_moment_z, /, *, plate: PlateGeometry) -> np.ndarray:
    """Six channels a TYPE-2 plate records for a given load.

    Parameters
    ----------
    grf_on_subject : array_like, shape (3, n)
        Ground reaction force on the subject (N), lab frame.
    cop : array_like, shape (3, n)
        Point of application of the load (m), lab frame. It need not lie on the
        plate surface: a load applied through a rigid block on the plate is
        given at the block's top, and the plate then reports a CoP on its own
        surface along the same line of action.
    free_moment_z : array_like, shape (n,)
        Free moment about the vertical axis on the subject's foot (N·m), lab frame.
    plate : PlateGeometry
        Plate geometry.

    Returns
    -------
    numpy.ndarray, shape (6, n)
        Fx, Fy, Fz (N) and Mx, My, Mz (N·m) of the load ON THE PLATE, plate frame,
        moments about the transducer origin.
    """
    f = np.asarray(grf_on_subject, dtype=float)
    p = np.asarray(cop, dtype=float)
    tz = np.asarray(free_moment_z, dtype=float)
    if f.ndim != 2 or f.shape[0] != 3 or p.shape != f.shape or tz.shape != f.shape[1:]:
        raise ValueError(
            f"grf_on_subject and cop must have shape (3, n) and free_moment_z (n,); got {f.shape}, {p.shape}, {tz.shape}"
        )
    f_plate = PLATE_TO_LAB @ (-f)
    # Position of the point of application relative to the transducer origin, plate frame.
    r = np.asarray(plate.origin_m)[:, None] + PLATE_TO_LAB @ (
        p - np.asarray(plate.centre_m)[:, None]
    )
    moment = np.cross(r, f_plate, axis=0)
    # Free moment on the plate is the reaction of the one on the foot; lab z = -Zp,
    # so the two sign changes cancel.
    moment[2] += tz
    return np.vstack([f_plate, moment])


def _int_parameter(c3d, group: str, name: str, values, description: str = "") -> None:
    """Add an INT parameter (ezc3d's ``add_parameter`` stores int lists as FLOAT)."""
    from ezc3d import ezc3d as swig

    arr = np.asarray(values)
    param = swig.Parameter(name, description)
    param.set(swig.VecInt([int(v) for v in arr.ravel(order="F")]), [int(s) for s in arr.shape])
    c3d["parameters"].add_parameter(group, param)


def write_trial(
    path: str | os.PathLike[str],
    /,
    *,
    markers_m,
    plate_signals,
    plates: Sequence[PlateGeometry],
    condition: str,
    residuals=None,
    marker_labels: Sequence[str] = LANDMARK_LABELS,
) -> None:
    """Write a contract C3D file with ezc3d.

    Parameters
    ----------
    path : path-like
        Output file (written to a temporary sibling, then renamed).
    markers_m : array_like, shape (n_marker, 3, n_frames)
        Marker positions (m), lab frame, at 250 Hz; stored in mm.
    plate_signals : array_like, shape (2, 6, 4 * n_frames)
        Channels of each plate as returned by :func:`plate_channels`
        (N and N·m, plate frame), at 1000 Hz; stored in N and N·mm.
    plates : sequence of two PlateGeometry
        Plate geometry (CORNERS and ORIGIN are stored in mm).
    condition : str
        Stored in ``TRIAL_INFO:CONDITION``.
    residuals : array_like, shape (n_marker, n_frames), optional
        Marker residuals (mm); negative marks a gap. Zeros by default.
    marker_labels : sequence of str
        ``POINT:LABELS``.
    """
    import ezc3d

    from vprun.outputs import atomic_path

    mk = np.asarray(markers_m, dtype=float)
    sig = np.asarray(plate_signals, dtype=float)
    n_marker, n_frames = len(marker_labels), mk.shape[-1]
    if mk.shape != (n_marker, 3, n_frames):
        raise ValueError(f"markers_m must have shape ({n_marker}, 3, n_frames), got {mk.shape}")
    if sig.shape != (2, 6, 4 * n_frames):
        raise ValueError(f"plate_signals must have shape (2, 6, {4 * n_frames}), got {sig.shape}")
    if len(plates) != 2:
        raise ValueError(f"two plates are required, got {len(plates)}")
    res = (
        np.zeros((n_marker, n_frames)) if residuals is None else np.asarray(residuals, dtype=float)
    )
    if res.shape != (n_marker, n_frames):
        raise ValueError(f"residuals must have shape ({n_marker}, {n_frames}), got {res.shape}")

    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = np.array([POINT_RATE_HZ])
    c["parameters"]["POINT"]["LABELS"]["value"] = list(marker_labels)
    c["parameters"]["POINT"]["UNITS"]["value"] = ["mm"]
    points = np.ones((4, n_marker, n_frames))
    points[:3] = np.transpose(mk, (1, 0, 2)) * 1e3
    c["data"]["points"] = points
    c["data"]["meta_points"]["residuals"] = res[None, :, :]

    c["parameters"]["ANALOG"]["RATE"]["value"] = np.array([ANALOG_RATE_HZ])
    c["parameters"]["ANALOG"]["LABELS"]["value"] = list(ANALOG_LABELS)
    c["parameters"]["ANALOG"]["UNITS"]["value"] = (["N"] * 3 + ["Nmm"] * 3) * 2
    c.add_parameter("ANALOG", "SCALE", np.ones(len(ANALOG_LABELS)))
    c.add_parameter("ANALOG", "GEN_SCALE", np.array([1.0]))
    analogs = sig.reshape(12, -1).copy()
    for k in (3, 4, 5, 9, 10, 11):  # N·m -> N·mm
        analogs[k] *= 1e3
    c["data"]["analogs"] = analogs[None, :, :]

    _int_parameter(c, "FORCE_PLATFORM", "USED", [2])
    _int_parameter(c, "FORCE_PLATFORM", "TYPE", [2, 2])
    _int_parameter(c, "FORCE_PLATFORM", "ZERO", [1, 0])
    _int_parameter(c, "FORCE_PLATFORM", "CHANNEL", np.arange(1, 13).reshape(2, 6).T)
    corners = np.stack([p.corners_m() for p in plates], axis=2) * 1e3
    c.add_parameter("FORCE_PLATFORM", "CORNERS", corners)
    c.add_parameter(
        "FORCE_PLATFORM", "ORIGIN", np.stack([np.asarray(p.origin_m) for p in plates], axis=1) * 1e3
    )
    c.add_parameter("TRIAL_INFO", "CONDITION", [str(condition)])

    final = Path(path)
    with atomic_path(final) as tmp:
        # ezc3d decides the format from the suffix; write to a .c3d temporary name.
        tmp_c3d = tmp.with_suffix(".c3d")
        try:
            c.write(str(tmp_c3d))
            os.replace(tmp_c3d, tmp)
        finally:
            tmp_c3d.unlink(missing_ok=True)
