"""Sagittal CoM dynamics of the synthetic runner: stance force law, flight, scatter shaping.

During a stance the vertical GRF follows a prescribed shape plus an impact
transient; the horizontal GRF makes the force point from the CoP to the
virtual point VP = CoM + (vp_x, vp_z) (gravity-aligned frame), rotated by a
smooth scatter angle delta(s). The CoM obeys m a = GRF + m g, integrated with
DOP853 (rtol 1e-9, atol 1e-11) with that (state-dependent) force, segment by segment between
the points where the force is not smooth (:func:`stance_nodes`): a compiled right-hand side
through a compiled integrator (:func:`simulate_stance`; the integrator is
:mod:`vprun.synthetic.dop853`), which takes the steps of the plain-Python right-hand side
through :func:`scipy.integrate.solve_ivp` (kept as the reference). Flight is ballistic
(closed form).

The scatter is shaped so that the least-squares VP of the scattered lines of
the 90 % fit window is exactly the model VP (:func:`shape_scatter`): random
angular scatter alone moves the least-squares point by centimetres.

Frames: lab x forward, z up; the lines are expressed relative to the CoM.
Units: SI.

Why this size (about 510 lines): one job, the stance dynamics, and its force law is written
twice on purpose: compiled (:func:`_stance_rhs`, numba) and in plain Python
(:func:`stance_rhs_python`, the reference); the two must give the same bits, so they stay side
by side with the :class:`StanceSpec` they read. The integrator lives in
:mod:`vprun.synthetic.dop853`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numba import njit
from scipy.integrate import OdeSolution, solve_ivp

from vprun import constants

__all__ = [
    "G",
    "StanceSpec",
    "ballistic",
    "flight_time_to_height",
    "line_normals",
    "scatter_basis",
    "shape_scatter",
    "simulate_stance",
    "stance_force",
    "vertical_amplitude",
]

#: Gravitational acceleration (m/s^2), docs/data-contract.md §2.
G = constants.GRAVITY_M_PER_S2


@dataclass(frozen=True)
class StanceSpec:
    """Parameters of one stance (SI; times absolute, in the trial's clock).

    Attributes
    ----------
    t_td : float
        Start of the model contact (s).
    duration : float
        Duration of the vertical force shape (s).
    amplitude_n : float
        Amplitude A of the vertical shape A sin(pi s) (1 + 2 kappa cos(pi s)) (N).
    skew : float
        kappa in [0, 0.5) (peak earlier for kappa > 0; the impulse does not depend on it).
    cop_x_td, cop_travel, cop_y, cop_z : float
        CoP at the start (m), forward travel over the contact (m), lateral
        position (m) and height (m) of the surface the foot stands on.
    vp_x, vp_z : float
        Model VP relative to the CoM (m).
    impact_n : float
        Peak of the impact transient I sin^2(pi t'/tau), 0 <= t' <= tau (N).
    impact_s : float
        tau (s).
    impact_angle : float
        Mean direction of the impact force, atan2(Fx, Fz) (rad).
    impact_swing : float
        The impact force's direction swings once about ``impact_angle``:
        direction = impact_angle + impact_swing sin(2 pi t'/tau) (rad).
    scatter_notch : float
        Stance fraction around which the scatter is switched off (the expected
        Fx zero crossing); negative for no notch.
    scatter : tuple of float
        Coefficients b_k of delta(s) = sum_k b_k sin((k + 2) pi s) (rad).
    mass_kg : float
        Body mass (kg).
    """

    t_td: float
    duration: float
    amplitude_n: float
    skew: float
    cop_x_td: float
    cop_travel: float
    cop_y: float
    cop_z: float
    vp_x: float
    vp_z: float
    impact_n: float
    impact_s: float
    impact_angle: float
    impact_swing: float
    scatter: tuple[float, ...]
    mass_kg: float
    scatter_notch: float = -1.0

    def __post_init__(self):
        if self.duration <= 0 or self.mass_kg <= 0 or self.amplitude_n < 0 or self.impact_n < 0:
            raise ValueError("duration, mass_kg must be > 0 and amplitude_n, impact_n >= 0")
        if not 0 <= self.skew < 0.5:
            raise ValueError(
                f"skew must be in [0, 0.5) so that the vertical force stays >= 0, got {self.skew}"
            )
        if not 0 < self.impact_s <= self.duration:
            raise ValueError("impact_s must be in (0, duration]")

    @property
    def t_to(self) -> float:
        return self.t_td + self.duration


#: The scatter fades in between these stance fractions, so that lines near the start of
#: the 90 % fit window (whose first sample depends on the touch-down detection) lie on the VP.
SCATTER_TAPER = (0.12, 0.22)


#: No scatter within +-0.05 of the braking-to-propulsion crossing, full scatter beyond +-0.20, so that Fx
#: changes sign once there and the end of net braking is well defined.
SCATTER_NOTCH = (0.05, 0.20)


def _smoothstep(u):
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)


def scatter_taper(s, notch: float | None = None) -> np.ndarray:
    """Envelope of the scatter: 0 for s <= 0.12 rising to 1 at s >= 0.22, times the notch at ``notch``."""
    s = np.asarray(s, dtype=float)
    env = _smoothstep((s - SCATTER_TAPER[0]) / (SCATTER_TAPER[1] - SCATTER_TAPER[0]))
    if notch is not None and notch >= 0:
        env = env * _smoothstep(
            (np.abs(s - notch) - SCATTER_NOTCH[0]) / (SCATTER_NOTCH[1] - SCATTER_NOTCH[0])
        )
    return env


def scatter_basis(s, n_terms: int, notch: float | None = None) -> np.ndarray:
    """Basis envelope(s) sin((k + 2) pi s), k = 0 .. n_terms-1, shape (n_terms, len(s)).

    Zero for s <= 0.12, at s = 1 and, with ``notch``, near the stance fraction ``notch``.
    """
    s = np.atleast_1d(np.asarray(s, dtype=float))
    k = np.arange(n_terms)[:, None] + 2
    return np.sin(k * np.pi * s[None, :]) * scatter_taper(s, notch)[None, :]


def _scatter_angle(s, coeffs, notch) -> np.ndarray:
    c = np.asarray(coeffs, dtype=float)
    if c.size == 0:
        return np.zeros_like(np.asarray(s, dtype=float))
    basis = scatter_basis(s, c.size, notch)
    return c @ basis if np.ndim(s) else float((c @ basis)[0])


def vertical_amplitude(
    *, mass_kg: float, duration: float, dvz: float, impact_n: float, impact_s: float
) -> float:
    """Amplitude A (N) of the vertical shape that changes the vertical CoM velocity by ``dvz`` (m/s)."""
    impulse = mass_kg * (dvz + G * duration) - impact_n * impact_s / 2.0
    return impulse * np.pi / (2.0 * duration)


def stance_force(t, com_x, com_z, /, *, stance: StanceSpec):
    """GRF on the subject (Fx, Fz) in N at times ``t`` (s) for CoM positions (m).

    Zero outside [t_td, t_to]. Vectorised over equal-shaped arrays.
    """
    t = np.asarray(t, dtype=float)
    s = (t - stance.t_td) / stance.duration
    inside = (s >= 0.0) & (s <= 1.0)
    sc = np.clip(s, 0.0, 1.0)
    ps = np.pi * sc
    fz_base = stance.amplitude_n * np.sin(ps) * (1.0 + 2.0 * stance.skew * np.cos(ps))
    tp = t - stance.t_td
    in_impact = (tp >= 0.0) & (tp <= stance.impact_s)
    tpc = np.clip(tp, 0, stance.impact_s) / stance.impact_s
    f_imp = np.where(in_impact, stance.impact_n * np.sin(np.pi * tpc) ** 2, 0.0)
    imp_dir = stance.impact_angle + stance.impact_swing * np.sin(2 * np.pi * tpc)
    cop_x = stance.cop_x_td + stance.cop_travel * sc
    theta = np.arctan2(com_x + stance.vp_x - cop_x, com_z + stance.vp_z - stance.cop_z)
    theta = theta + _scatter_angle(sc, stance.scatter, stance.scatter_notch)
    fx = fz_base * np.tan(theta) + f_imp * np.sin(imp_dir)
    fz = fz_base + f_imp * np.cos(imp_dir)
    return np.where(inside, fx, 0.0), np.where(inside, fz, 0.0)


def stance_cop_x(t, /, *, stance: StanceSpec):
    """Foot CoP x (m) at times ``t`` (clamped to the contact)."""
    s = np.clip((np.asarray(t, dtype=float) - stance.t_td) / stance.duration, 0.0, 1.0)
    return stance.cop_x_td + stance.cop_travel * s


def _stance_parameters(stance: StanceSpec) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The stance's constants as arrays for :func:`_stance_rhs` (SI).

    Returns ``(p, b, w)``: ``p`` the scalars (see :data:`_P_NAMES`), ``b`` the scatter
    coefficients (rad) and ``w = (k + 2) pi`` their angular frequencies in stance phase.
    """
    p = np.array(
        [
            stance.t_td,
            stance.duration,
            stance.amplitude_n,
            stance.skew,
            stance.cop_x_td,
            stance.cop_travel,
            stance.cop_z,
            stance.vp_x,
            stance.vp_z,
            stance.impact_n,
            stance.impact_s,
            stance.impact_angle,
            stance.impact_swing,
            stance.scatter_notch,
            stance.mass_kg,
        ],
        dtype=float,
    )
    b = np.array([float(v) for v in stance.scatter], dtype=float)
    w = np.array([(k + 2) * math.pi for k in range(b.size)], dtype=float)
    return p, b, w


#: Order of the scalars in the ``p`` array of :func:`_stance_rhs`.
_P_NAMES = (
    "t_td",
    "duration",
    "amplitude_n",
    "skew",
    "cop_x_td",
    "cop_travel",
    "cop_z",
    "vp_x",
    "vp_z",
    "impact_n",
    "impact_s",
    "impact_angle",
    "impact_swing",
    "scatter_notch",
    "mass_kg",
)


def stance_rhs_python(stance: StanceSpec):
    """Right-hand side ``f(t, y) -> [vx, vz, ax, az]`` of one stance, in plain Python (reference).

    A scalar copy of :func:`stance_force` (numpy overhead per call would dominate); the compiled
    :func:`_stance_rhs` repeats it operation by operation, and tests check that the two give the
    same bits and that both agree with :func:`stance_force`.
    """
    m = stance.mass_kg
    t_td, dur, amp, kappa = stance.t_td, stance.duration, stance.amplitude_n, stance.skew
    cx0, travel, cz, vpx, vpz = (
        stance.cop_x_td,
        stance.cop_travel,
        stance.cop_z,
        stance.vp_x,
        stance.vp_z,
    )
    imp, tau = stance.impact_n, stance.impact_s
    imp_angle, imp_swing = stance.impact_angle, stance.impact_swing
    coeffs = [(float(b), (k + 2) * math.pi) for k, b in enumerate(stance.scatter)]
    taper0, taper1 = SCATTER_TAPER
    notch, notch0, notch1 = stance.scatter_notch, SCATTER_NOTCH[0], SCATTER_NOTCH[1]

    def rhs(t, y):
        s = min(max((t - t_td) / dur, 0.0), 1.0)
        ps = math.pi * s
        fz = amp * math.sin(ps) * (1.0 + 2.0 * kappa * math.cos(ps))
        delta = 0.0
        if coeffs and s > taper0:
            for b, w in coeffs:
                delta += b * math.sin(w * s)
            u = min((s - taper0) / (taper1 - taper0), 1.0)
            delta *= u * u * (3.0 - 2.0 * u)
            if notch >= 0:
                u = min(max((abs(s - notch) - notch0) / (notch1 - notch0), 0.0), 1.0)
                delta *= u * u * (3.0 - 2.0 * u)
        theta = math.atan2(y[0] + vpx - (cx0 + travel * s), y[1] + vpz - cz) + delta
        fx = fz * math.tan(theta)
        tp = t - t_td
        if 0.0 <= tp <= tau:
            bump = imp * math.sin(math.pi * tp / tau) ** 2
            direction = imp_angle + imp_swing * math.sin(2.0 * math.pi * tp / tau)
            fx += bump * math.sin(direction)
            fz += bump * math.cos(direction)
        return [y[2], y[3], fx / m, fz / m - G]

    return rhs


_PI = math.pi
_TAPER0, _TAPER1 = SCATTER_TAPER
_NOTCH0, _NOTCH1 = SCATTER_NOTCH
#: The exponent of the impact bump sin^2, passed to the compiled function at run time: Python's
#: ``x ** 2`` calls the C library's pow(x, 2.0), which differs from x * x in the last bit for about
#: one x in a thousand; with a literal 2.0 LLVM would replace the pow call by x * x.
_SQUARE = 2.0


@njit(cache=True)
def _stance_rhs(t, y, p, b, w, square):
    """Compiled :func:`stance_rhs_python`: ``(vx, vz, ax, az)`` at time ``t`` (s), state ``y``.

    ``p, b, w`` from :func:`_stance_parameters`, ``square`` = :data:`_SQUARE`. Tests check that it
    gives the bits of the reference.
    """
    t_td, dur, amp, kappa = p[0], p[1], p[2], p[3]
    cx0, travel, cz, vpx, vpz = p[4], p[5], p[6], p[7], p[8]
    imp, tau, imp_angle, imp_swing, notch, m = p[9], p[10], p[11], p[12], p[13], p[14]
    s = min(max((t - t_td) / dur, 0.0), 1.0)
    ps = _PI * s
    fz = amp * math.sin(ps) * (1.0 + 2.0 * kappa * math.cos(ps))
    delta = 0.0
    if b.size > 0 and s > _TAPER0:
        for k in range(b.size):
            delta += b[k] * math.sin(w[k] * s)
        u = min((s - _TAPER0) / (_TAPER1 - _TAPER0), 1.0)
        delta *= u * u * (3.0 - 2.0 * u)
        if notch >= 0:
            u = min(max((abs(s - notch) - _NOTCH0) / (_NOTCH1 - _NOTCH0), 0.0), 1.0)
            delta *= u * u * (3.0 - 2.0 * u)
    theta = math.atan2(y[0] + vpx - (cx0 + travel * s), y[1] + vpz - cz) + delta
    fx = fz * math.tan(theta)
    tp = t - t_td
    if 0.0 <= tp <= tau:
        bump = imp * math.pow(math.sin(_PI * tp / tau), square)
        direction = imp_angle + imp_swing * math.sin(2.0 * _PI * tp / tau)
        fx += bump * math.sin(direction)
        fz += bump * math.cos(direction)
    # a tuple, not an array: no allocation per evaluation
    return y[2], y[3], fx / m, fz / m - G


def simulate_stance(
    state_td,
    /,
    *,
    stance: StanceSpec,
    rtol: float = 1e-9,
    atol: float = 1e-11,
    compiled: bool = True,
):
    """Integrate m a = GRF + m g over one stance (DOP853, dense output).

    Parameters
    ----------
    state_td : array_like, shape (4,)
        (x, z, vx, vz) of the CoM at ``stance.t_td`` (m, m/s).
    rtol, atol : float
        Tolerances of DOP853's error norm (relative; absolute in m and m/s).
    compiled : bool
        True: the compiled right-hand side :func:`_stance_rhs` through the compiled DOP853 of
        :mod:`vprun.synthetic.dop853`; False: the reference, :func:`stance_rhs_python` through
        ``scipy.integrate.solve_ivp(method="DOP853")``. Both take the same steps; they differ
        by the rounding of the stage sums only.

    Returns
    -------
    StanceSolution or scipy OdeSolution
        Dense solution on [t_td, t_to]: ``sol(t)`` gives (4,) for a scalar ``t``, (4, n) for an
        array; ``sol.ts`` are the step nodes (s).
    """
    t_nodes = stance_nodes(stance)
    if compiled:
        # imported here: the integrator module compiles against this module's _stance_rhs
        from vprun.synthetic.dop853 import stance_dop853

        return stance_dop853(
            t_nodes,
            state_td,
            rtol=rtol,
            atol=atol,
            args=(*_stance_parameters(stance), _SQUARE),
        )
    rhs = stance_rhs_python(stance)
    y = np.asarray(state_td, dtype=float)
    ts, interpolants = [t_nodes[0]], []
    for t0, t1 in zip(t_nodes[:-1], t_nodes[1:], strict=True):
        res = solve_ivp(rhs, (t0, t1), y, method="DOP853", rtol=rtol, atol=atol, dense_output=True)
        if not res.success:  # pragma: no cover - smooth problem
            raise RuntimeError(f"stance integration failed: {res.message}")
        ts.extend(res.sol.ts[1:])
        interpolants.extend(res.sol.interpolants)
        y = res.y[:, -1]
    return OdeSolution(np.array(ts), interpolants)


def stance_nodes(stance: StanceSpec) -> np.ndarray:
    """Start, non-smooth points and end of the stance's right-hand side (s), increasing.

    The force is smooth on each segment between them: it has a kink in a higher derivative
    where the impact transient ends (t_td + impact_s) and, with scatter, where the taper
    (:data:`SCATTER_TAPER`) and the notch (:data:`SCATTER_NOTCH` around ``scatter_notch``)
    start and end. Integrating segment by segment keeps these points out of the steps,
    whose error estimate assumes a smooth solution.
    """
    fractions = []
    if stance.scatter:
        fractions += list(SCATTER_TAPER)
        if stance.scatter_notch >= 0:
            fractions += [
                stance.scatter_notch + sign * d for d in SCATTER_NOTCH for sign in (-1, 1)
            ]
    inner = [stance.t_td + f * stance.duration for f in fractions if 0.0 < f < 1.0]
    if stance.impact_n > 0 and stance.impact_s < stance.duration:
        inner.append(stance.t_td + stance.impact_s)
    return np.array([stance.t_td, *sorted(set(inner)), stance.t_to])


def ballistic(state0, t0: float, t, /):
    """CoM state (4, n) in flight from ``state0`` = (x, z, vx, vz) at ``t0``."""
    t = np.asarray(t, dtype=float) - t0
    x, z, vx, vz = (float(v) for v in state0)
    return np.vstack([x + vx * t, z + vz * t - 0.5 * G * t**2, vx + 0 * t, vz - G * t])


def flight_time_to_height(state0, z_target: float) -> float:
    """Time (s) until the CoM, in flight from ``state0``, descends to ``z_target`` (m)."""
    _, z, _, vz = (float(v) for v in state0)
    disc = vz**2 + 2 * G * (z - z_target)
    if disc < 0:
        raise ValueError(
            f"the CoM never reaches z = {z_target:.3f} m in flight from z = {z:.3f} m, vz = {vz:.3f} m/s"
        )
    return (vz + np.sqrt(disc)) / G


def line_normals(theta) -> np.ndarray:
    """Unit normals (2, n) of lines with direction (sin theta, cos theta) in (x, z)."""
    theta = np.asarray(theta, dtype=float)
    return np.vstack([np.cos(theta), -np.sin(theta)])


def shape_scatter(
    coeffs,
    /,
    *,
    points,
    theta_line,
    s,
    vp,
    notch: float | None = None,
    tol: float = 1e-13,
    max_iter: int = 30,
    basis=None,
):
    """Minimal change of the scatter coefficients so that the LS VP of the scattered lines is ``vp``.

    The scattered line j passes through ``points[:, j]`` with angle
    theta_line_j + delta(s_j); p = vp is the least-squares point iff
    G(b) = sum_j n_j (n_j . (vp - c_j)) = -sum_j r_j sin(delta_j) n_j = 0
    (two equations). Newton steps with the minimum-norm correction in
    coefficient space solve it to machine precision.

    Parameters
    ----------
    coeffs : array_like, shape (K,)
        Initial coefficients of delta(s) (rad).
    points : array_like, shape (2, n)
        c_j = CoP_j - CoM_j (m).
    theta_line : array_like, shape (n,)
        Angle of the line from c_j to ``vp`` (rad).
    s : array_like, shape (n,)
        Stance phase (0..1) of each line.
    vp : array_like, shape (2,)
        Target VP (m).
    notch : float, optional
        Notch of the scatter envelope (see :func:`scatter_basis`).
    basis : array_like, shape (K, n), optional
        ``scatter_basis(s, K, notch)``, if the caller has it already.

    Returns
    -------
    numpy.ndarray, shape (K,)
        Shaped coefficients.
    """
    b = np.asarray(coeffs, dtype=float).copy()
    c = np.asarray(points, dtype=float)
    th0 = np.asarray(theta_line, dtype=float)
    r = np.hypot(vp[0] - c[0], vp[1] - c[1])
    basis = scatter_basis(s, b.size, notch) if basis is None else np.asarray(basis, dtype=float)
    for _ in range(max_iter):
        delta = b @ basis
        th = th0 + delta
        n = line_normals(th)
        g = -(n * (r * np.sin(delta))).sum(axis=1)
        if np.max(np.abs(g)) < tol * r.size:
            return b
        # d g / d delta_j = -r_j [cos(delta) n_j + sin(delta) dn_j/dtheta]
        dn = np.vstack([-np.sin(th), -np.cos(th)])
        dg = -(r * np.cos(delta)) * n - (r * np.sin(delta)) * dn  # (2, n)
        jac = dg @ basis.T  # (2, K)
        b = b - jac.T @ np.linalg.solve(jac @ jac.T, g)
    raise RuntimeError("scatter shaping did not converge")


def with_scatter(stance: StanceSpec, coeffs) -> StanceSpec:
    """Copy of ``stance`` with new scatter coefficients."""
    return replace(stance, scatter=tuple(float(v) for v in coeffs))
