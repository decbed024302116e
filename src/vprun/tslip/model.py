"""Parameters, stance right-hand side, GRF and hip torque, and closed-form flight.

Sign conventions: see :mod:`vprun.tslip`. The stance kernels are written once in plain Python
on scalars (``math``) so that the very same source serves as the pure-Python reference
right-hand side (for ``scipy.integrate.solve_ivp``) and, compiled by numba, as the fast engine's
right-hand side (:mod:`vprun.tslip.engine`).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from vprun.constants import GRAVITY_M_PER_S2
from vprun.tslip.kernels import (
    EVENT_NAMES,
    N_STATE,
    PARAM_NAMES,
    stance_events_into,
    stance_outputs_nb,
    stance_outputs_stacked_nb,
    stance_rhs_into,
    touchdown_time_nb,
)

__all__ = [
    "STANCE_STATE",
    "PARAM_INDEX",
    "EVENT_NAMES",
    "TSLIPParams",
    "FallLimits",
    "body_parameters",
    "stance_param_vector",
    "stance_rhs_into",
    "stance_events_into",
    "stance_rhs",
    "stance_outputs",
    "stance_outputs_stacked",
    "flight_state",
    "flight_theta_integral",
    "touchdown_time",
    "foot_position",
    "mechanical_energy",
]

#: Names of the stance state components (index = position in the state vector).
#: ``w_hip``, ``w_hip_pos`` and ``w_damper`` are the hip work (net, positive part) and the
#: energy dissipated by the damper since touch-down (J); ``theta_int`` is int theta dt (rad s).
STANCE_STATE = (
    "x",
    "z",
    "theta",
    "xdot",
    "zdot",
    "thetadot",
    "w_hip",
    "w_hip_pos",
    "w_damper",
    "theta_int",
)
assert len(STANCE_STATE) == N_STATE

#: Positions in the parameter vector that the compiled kernels take.
PARAM_INDEX = {name: i for i, name in enumerate(PARAM_NAMES)}

# EVENT_NAMES (re-exported): the stance events, in the order of the table kernels.EVENTS.


@dataclass(frozen=True)
class TSLIPParams:
    """Mechanical parameters of the TSLIP model (paper Table A1), SI units.

    Parameters
    ----------
    mass_kg
        Body mass ``m`` (kg).
    inertia_kgm2
        Trunk moment of inertia about the CoM ``J`` (kg m^2).
    stiffness_n_per_m
        Leg spring stiffness ``k`` (N/m).
    damping_n_s_per_m2
        Bilinear damper coefficient ``c`` in ``F_dp = c * ldot * (l - l0)`` (N s m^-2).
    leg_length_m
        Leg rest length ``l0`` (m).
    hip_to_com_m
        Distance ``r_hc`` from the CoM down the trunk axis to the hip (m).
    gravity_m_per_s2
        Gravitational acceleration ``g`` (m/s^2).
    """

    mass_kg: float = 80.0
    inertia_kgm2: float = 5.0
    stiffness_n_per_m: float = 18000.0
    damping_n_s_per_m2: float = 680.0
    leg_length_m: float = 1.0
    hip_to_com_m: float = 0.1
    gravity_m_per_s2: float = GRAVITY_M_PER_S2

    def __post_init__(self) -> None:
        for name in (
            "mass_kg",
            "inertia_kgm2",
            "stiffness_n_per_m",
            "leg_length_m",
            "gravity_m_per_s2",
        ):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
                raise ValueError(f"TSLIPParams.{name} must be a finite number > 0, got {value!r}")
        for name in ("damping_n_s_per_m2", "hip_to_com_m"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
                raise ValueError(f"TSLIPParams.{name} must be a finite number >= 0, got {value!r}")
        if self.hip_to_com_m >= self.leg_length_m:
            raise ValueError("TSLIPParams.hip_to_com_m must be smaller than leg_length_m")

    @classmethod
    def from_config(cls, model: dict[str, Any]) -> TSLIPParams:
        """Build from the ``simulation.model`` config section (keys = field names)."""
        unknown = set(model) - set(cls.__dataclass_fields__)
        if unknown:
            raise ValueError(f"unknown simulation.model keys: {sorted(unknown)}")
        return cls(**{k: float(v) for k, v in model.items()})

    @property
    def body_weight_n(self) -> float:
        """Body weight ``m g`` (N)."""
        return self.mass_kg * self.gravity_m_per_s2

    @property
    def impulse_unit_n_s(self) -> float:
        """Impulse normalisation ``m g sqrt(l0 / g)`` (N s)."""
        return self.body_weight_n * math.sqrt(self.leg_length_m / self.gravity_m_per_s2)

    def as_dict(self) -> dict[str, float]:
        """Plain dict (for NetCDF attributes)."""
        return asdict(self)


@dataclass(frozen=True)
class FallLimits:
    """When a simulated runner counts as fallen (checked during stance and at apex).

    Parameters
    ----------
    min_com_height_m
        CoM height above the current ground below which the runner has fallen (m).
    max_trunk_angle_rad
        Largest trunk angle magnitude ``|theta|`` before a fall (rad).
    max_stance_time_s
        A stance longer than this has no take-off (s).
    """

    min_com_height_m: float = 0.5
    max_trunk_angle_rad: float = math.radians(60.0)
    max_stance_time_s: float = 1.0

    def __post_init__(self) -> None:
        if not 0 < self.min_com_height_m < 10:
            raise ValueError("FallLimits.min_com_height_m must be in (0, 10) m")
        if not 0 < self.max_trunk_angle_rad <= math.pi:
            raise ValueError("FallLimits.max_trunk_angle_rad must be in (0, pi]")
        if not self.max_stance_time_s > 0:
            raise ValueError("FallLimits.max_stance_time_s must be > 0")


def body_parameters(params: TSLIPParams) -> list[float]:
    """The body's constants, first in both parameter vectors of the compiled kernels.

    Mass (kg), trunk inertia (kg m^2), leg stiffness (N/m) and damping (N s/m^2), leg length (m),
    hip-to-CoM distance (m), gravity (m/s^2): the leading entries of :func:`stance_param_vector`
    and of the compiled step's model vector (:func:`vprun.tslip.gait.model_vector`).
    """
    return [
        params.mass_kg,
        params.inertia_kgm2,
        params.stiffness_n_per_m,
        params.damping_n_s_per_m2,
        params.leg_length_m,
        params.hip_to_com_m,
        params.gravity_m_per_s2,
    ]


def stance_param_vector(
    params: TSLIPParams,
    *,
    r_vp: float,
    theta_vp: float,
    x_foot: float,
    z_foot: float,
    vp_on: bool = True,
    limits: FallLimits | None = None,
) -> np.ndarray:
    """Parameter vector of the compiled stance kernels (order of :data:`PARAM_INDEX`).

    ``vp_on=False`` switches the hip torque off (GRF along the leg), for conservation tests.
    """
    lim = limits or FallLimits()
    return np.array(
        [
            *body_parameters(params),
            float(r_vp),
            float(theta_vp),
            float(x_foot),
            float(z_foot),
            1.0 if vp_on else 0.0,
            z_foot + lim.min_com_height_m,
            lim.max_trunk_angle_rad,
            -float(r_vp) * math.sin(float(theta_vp)),
            float(r_vp) * math.cos(float(theta_vp)),
        ],
        dtype=np.float64,
    )


def stance_rhs(t: float, y: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Pure-Python stance right-hand side for ``solve_ivp`` (``fun(t, y)``; ``t`` unused)."""
    out = np.empty(N_STATE)
    stance_rhs_into(y, p, out)
    return out


def stance_outputs(y: np.ndarray, p: np.ndarray) -> dict[str, np.ndarray]:
    """Leg length and speed, GRF, hip torque, hip and damper power at stance states.

    Parameters
    ----------
    y : array (n, 10)
        Stance states (rows).
    p : array (16,)
        Parameter vector.

    Returns
    -------
    dict of arrays (n,)
        ``leg_length`` (m), ``leg_speed`` (m/s), ``leg_force`` (N, axial push), ``grf_x``,
        ``grf_z`` (N, on the foot), ``hip_torque`` (N m, on the trunk), ``hip_power``,
        ``damper_power`` (W), ``vp_dot_leg`` (m, projection of foot->VP on the leg direction).
    """
    y = np.ascontiguousarray(np.atleast_2d(np.asarray(y, dtype=float)))
    names = (
        "leg_length",
        "leg_speed",
        "leg_force",
        "grf_x",
        "grf_z",
        "hip_torque",
        "phidot",
        "vp_dot_leg",
    )
    rows = np.empty((y.shape[0], len(names)))
    stance_outputs_nb(y, np.ascontiguousarray(p, dtype=float), rows)
    res = {n: rows[:, i] for i, n in enumerate(names)}
    res["hip_power"] = res["hip_torque"] * (y[:, 5] - res.pop("phidot"))
    res["damper_power"] = p[3] * (p[4] - res["leg_length"]) * res["leg_speed"] ** 2
    return res


_OUTPUT_NAMES = (
    "leg_length",
    "leg_speed",
    "leg_force",
    "grf_x",
    "grf_z",
    "hip_torque",
    "phidot",
    "vp_dot_leg",
)


def stance_outputs_stacked(y: np.ndarray, p: np.ndarray) -> dict[str, np.ndarray]:
    """:func:`stance_outputs` of several steps at once (one compiled call).

    ``y`` (k, n, 10): the samples of k steps; ``p`` (k, 16): their parameter vectors. Returns
    the keys of :func:`stance_outputs` as arrays (k, n).
    """
    y = np.ascontiguousarray(y, dtype=float)
    p = np.ascontiguousarray(p, dtype=float)
    rows = np.empty(y.shape[:2] + (len(_OUTPUT_NAMES),))
    stance_outputs_stacked_nb(y, p, rows)
    res = {n: rows[..., i] for i, n in enumerate(_OUTPUT_NAMES)}
    res["hip_power"] = res["hip_torque"] * (y[..., 5] - res.pop("phidot"))
    res["damper_power"] = (
        p[:, 3, None] * (p[:, 4, None] - res["leg_length"]) * res["leg_speed"] ** 2
    )
    return res


def mechanical_energy(
    state: np.ndarray, params: TSLIPParams, *, leg_length: float | None = None
) -> float:
    """Kinetic + potential (z = 0 datum) + spring energy (J) of a state ``(x, z, th, xd, zd, thd)``."""
    x, z, th, xd, zd, thd = (float(v) for v in state[:6])
    e = 0.5 * params.mass_kg * (xd * xd + zd * zd) + 0.5 * params.inertia_kgm2 * thd * thd
    e += params.mass_kg * params.gravity_m_per_s2 * z
    if leg_length is not None:
        e += 0.5 * params.stiffness_n_per_m * (params.leg_length_m - leg_length) ** 2
    return e


# --------------------------------------------------------------------------------------------
# Flight: ballistic CoM, trunk spinning at constant rate, leg held at the commanded angle.


def flight_state(state: np.ndarray, t: float | np.ndarray, *, g: float) -> np.ndarray:
    """Closed-form flight: state ``(x, z, th, xd, zd, thd)`` after time ``t`` (s).

    Vectorised over ``t`` (returns shape ``(len(t), 6)`` for an array).
    """
    x, z, th, xd, zd, thd = np.asarray(state, dtype=float)[:6].tolist()
    if isinstance(t, float | int):  # scalar fast path (called twice per step)
        tt = float(t)
        return np.array(
            [x + xd * tt, z + zd * tt - 0.5 * g * tt * tt, th + thd * tt, xd, zd - g * tt, thd]
        )
    t_arr = np.asarray(t, dtype=float)
    out = np.stack(
        np.broadcast_arrays(
            x + xd * t_arr,
            z + zd * t_arr - 0.5 * g * t_arr**2,
            th + thd * t_arr,
            xd + 0 * t_arr,
            zd - g * t_arr,
            thd + 0 * t_arr,
        ),
        axis=-1,
    )
    return out


def flight_theta_integral(state: np.ndarray, t: float) -> float:
    """``int_0^t theta dt`` (rad s) over a flight of duration ``t`` from ``state``."""
    return float(state[2]) * t + 0.5 * float(state[5]) * t * t


def foot_position(state: np.ndarray, theta_l: float, *, params: TSLIPParams) -> tuple[float, float]:
    """Foot position (m) of a leg at rest length placed at leg angle ``theta_l`` (rad)."""
    x, z, th = float(state[0]), float(state[1]), float(state[2])
    hx = x + params.hip_to_com_m * math.sin(th)
    hz = z - params.hip_to_com_m * math.cos(th)
    return (
        hx + params.leg_length_m * math.cos(theta_l),
        hz - params.leg_length_m * math.sin(theta_l),
    )


def touchdown_time(
    apex: np.ndarray, theta_l: float, *, params: TSLIPParams, z_ground: float
) -> float | None:
    """Time (s) from apex to touch-down of the foot held at leg angle ``theta_l``.

    Solves ``z(t) - r_hc cos(theta(t)) - l0 sin(theta_L) = z_ground`` for the first root after
    apex exactly (to machine precision) with Brent's method on a bracket that provably holds
    the first root: the foot height is concave in ``t`` while ``r_hc thetadot^2 < g``; otherwise
    the bracket is searched on a fine grid for the first sign change.

    Returns
    -------
    float or None
        ``None`` if the foot is at or below the ground already at apex (the leg cannot be placed).
    """
    root = touchdown_time_nb(
        float(apex[1]),
        float(apex[2]),
        float(apex[4]),
        float(apex[5]),
        float(theta_l),
        params.gravity_m_per_s2,
        params.hip_to_com_m,
        params.leg_length_m,
        float(z_ground),
    )
    return None if math.isnan(root) else float(root)
