"""Compiled stance kernels and the fast fixed-order adaptive integrator (DOP853).

Why this size (about 1,350 lines, over the house's ~400): it holds every numba-compiled
function of the model -- the right-hand side, the GRF and hip-torque geometry, the event
functions, the DOP853 integrator with its dense output and root finding, the compiled step
(apex -> touch-down -> stance -> next apex) and the per-sample post-processing -- because
numba's cache is keyed to this one file (see below): split across modules, an edited kernel in
one file would leave stale compiled code cached for the functions of another that inline it.

Speed notes (measured, ``docs/benchmarks.md``): the kernels use ``error_model="numpy"`` (no
zero-division checks; every division here has a non-zero divisor or is guarded after it), and
the hot loops make no array views (a row ``K[s]``, a slice copy): each view costs two atomic
reference-count updates, which were most of the integrator's time. The right-hand side is
therefore a tuple of scalars (:func:`_rhs_terms`) written into a stage row, and copies are
element loops.

The right-hand side, the GRF/hip-torque geometry and the event functions are written once in
plain Python on scalars and marked ``register_jitable``: called from Python they are ordinary
pure-Python functions (the reference path integrates them with ``scipy.integrate.solve_ivp``);
called from the numba-compiled integrator below they are compiled inline. Kernels and
integrator share this one file on purpose: numba's on-disk cache (``cache=True``) is invalidated
by the modification time of the file that holds the compiled function, so keeping the kernels
here guarantees that an edited kernel is recompiled.

Why an own integrator: ``solve_ivp`` calls a Python right-hand side through Python-level
machinery at every stage (~10-20 us each); the stance needs a few hundred evaluations at
rtol = atol = 1e-12. The integrator below is the Dormand-Prince 8(5,3) method with exactly
scipy's coefficients (``scipy.integrate._ivp.dop853_coefficients``), error norm and step-size
control (the constants of ``scipy.integrate._ivp.rk``, named below), run in machine code.

Two things differ from integrating the right-hand side as it stands, both for speed at the
same accuracy:

* **Positive hip work without a kink.** The reference right-hand side integrates
  ``max(P_hip, 0)``; its kink at every root of the hip power forces many rejected steps. The
  fast integrator leaves that component out of the step (and out of the error norm) and takes
  it from the smooth net hip work instead: ``W_pos`` grows by ``Delta w_hip`` over each
  interval where ``P_hip > 0``, the interval ends being roots of ``P_hip`` located on the
  dense output. ``W_pos`` at any time follows from the located roots (:func:`positive_work_at`).
* **Events on the dense interpolant.** Sign changes of the event functions (table
  :data:`EVENTS`) and of the hip power between accepted nodes are located on DOP853's
  7th-order continuous extension (3 extra stages for a step that holds a root, as
  ``solve_ivp`` does), not by re-stepping. Only the state at the terminal event is then
  taken by one DOP853 step from the last node to the root, with a Newton correction of the
  time (:func:`_polish_event`), so that it is at integrator precision, not interpolant
  precision.

Conventions: see :mod:`vprun.tslip`. Sign conventions of the state: :data:`N_STATE` components
``x, z, theta, xdot, zdot, thetadot, w_hip, w_hip_pos, w_damper, theta_int``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numba.extending import register_jitable
from scipy.integrate._ivp import dop853_coefficients as _dop

from vprun.dop853_control import (
    E3_WEIGHT,
    ERROR_EXPONENT,
    INTERPOLATOR_POWER,
    MAX_FACTOR,
    MIN_FACTOR,
    N_STAGES,
    N_STAGES_EXTENDED,
    SAFETY,
)

__all__ = [
    "N_STATE",
    "PARAM_NAMES",
    "W_HIP",
    "W_HIP_POS",
    "EVENTS",
    "EVENT_NAMES",
    "EVENT_DIRECTION",
    "EVENT_TERMINAL",
    "STATUS",
    "SAFETY",
    "MIN_FACTOR",
    "MAX_FACTOR",
    "ERROR_EXPONENT",
    "MIN_STEP_S",
    "stance_rhs_into",
    "stance_events_into",
    "integrate_stance_nb",
    "sample_stance_nb",
    "positive_work_at",
    "stance_outputs_nb",
    "stance_outputs_stacked_nb",
    "stance_nb",
    "touchdown_root_nb",
    "leg_checks_nb",
    "STEP_REASONS",
    "MODEL_NAMES",
    "N_REC",
    "touchdown_time_nb",
    "step_prepare_nb",
    "step_finish_nb",
    "step_nb",
]

N_STATE = 10

#: Layout of the parameter vector the kernels take (:func:`vprun.tslip.model.stance_param_vector`):
#: mass (kg), trunk inertia (kg m2), leg stiffness (N/m), damper c (N s m-2), rest length (m),
#: hip-to-CoM distance (m), gravity (m s-2), VP radius (m) and angle (rad), foot x, z (m), VP on
#: (1/0), lowest CoM height (m), largest trunk angle (rad), and the VP's offset from the CoM,
#: ``-r_vp sin(theta_vp)`` and ``r_vp cos(theta_vp)`` (m; precomputed, the kernels need no trig
#: of the constant VP angle).
PARAM_NAMES = (
    "m",
    "J",
    "k",
    "c",
    "l0",
    "r_hc",
    "g",
    "r_vp",
    "theta_vp",
    "x_foot",
    "z_foot",
    "vp_on",
    "z_min",
    "theta_max",
    "vp_dx",
    "vp_dz",
)
N_PARAM = len(PARAM_NAMES)
#: State index of the net hip work (J) and of its positive part (J).
W_HIP = 6
W_HIP_POS = 7

# ----------------------------------------------------------------------------- event table
#: The stance events, in the order of :func:`stance_events_into` -- the one table that the
#: fast integrator, the ``solve_ivp`` reference (:mod:`vprun.tslip.engine`) and the model's
#: ``EVENT_NAMES`` read. Columns: name (= the status of a terminal event; the take-off ends the
#: stance with status ``"ok"``), direction of the zero crossing (+1 rising, -1 falling),
#: terminal, and what the function is.
EVENTS = (
    ("takeoff", +1, True, "l - l0"),
    ("grf_x_zero", +1, False, "G_x (braking -> propulsion)"),
    ("com_too_low", -1, True, "z - z_min"),
    ("trunk_forward_limit", +1, True, "-theta - theta_max"),
    ("trunk_backward_limit", +1, True, "theta - theta_max"),
)
N_EVENTS = len(EVENTS)
EVENT_NAMES = tuple(e[0] for e in EVENTS)
EVENT_DIRECTION = np.array([e[1] for e in EVENTS], dtype=np.int64)
EVENT_TERMINAL = np.array([e[2] for e in EVENTS], dtype=np.bool_)
EVENT_TAKEOFF = EVENT_NAMES.index("takeoff")
EVENT_GRF_X_ZERO = EVENT_NAMES.index("grf_x_zero")

#: Status codes returned by :func:`integrate_stance_nb` (code -> name). Codes 1-3 are the
#: terminal fall events of :data:`EVENTS`; the take-off returns 0, ``"ok"``.
STATUS = {
    0: "ok",
    1: "com_too_low",
    2: "trunk_forward_limit",
    3: "trunk_backward_limit",
    4: "no_takeoff",
    5: "step_size_underflow",
    6: "too_many_steps",
    7: "grf_undefined",
}
_STATUS_CODE = {name: code for code, name in STATUS.items()}
#: status code of each terminal event (-1: not terminal)
EVENT_STATUS = np.array(
    [
        (0 if name == "takeoff" else _STATUS_CODE[name]) if term else -1
        for name, _, term, _ in EVENTS
    ],
    dtype=np.int64,
)
_ST_NO_TAKEOFF = _STATUS_CODE["no_takeoff"]
_ST_UNDERFLOW = _STATUS_CODE["step_size_underflow"]
_ST_TOO_MANY = _STATUS_CODE["too_many_steps"]
_ST_GRF_UNDEFINED = _STATUS_CODE["grf_undefined"]

# ----------------------------------------------------------------------------- step-size control
#: Step-size control as in ``scipy.integrate._ivp.rk`` (SAFETY, MIN_FACTOR, MAX_FACTOR,
#: ERROR_EXPONENT, E3_WEIGHT, the stage counts): :mod:`vprun.dop853_control`, imported above.
#: The fast integrator steps at this fraction of the configured tolerances. Without the kinked
#: ``max(P_hip, 0)`` in the error norm it would take longer steps than the engine that
#: integrated the kink; at half the tolerances its take-off states are as accurate as before
#: (``benchmarks/bench_tslip.py`` records the error against a 1e-14 reference).
TOL_SCALE = 0.5
#: Factor on the step after a non-finite error estimate (the trial left the valid state space).
NONFINITE_FACTOR = 0.2
#: Smallest step (s) before the status ``step_size_underflow``.
MIN_STEP_S = 1e-14
#: Root location on the dense output: stop when the bracket in the normalised step time
#: ``x = (t - t_node) / h`` is below this (about 4 ulp of 1), at most ``ROOT_MAX_ITER`` steps.
ROOT_XTOL = 1e-15
ROOT_MAX_ITER = 100
#: Polish of a terminal event's state (:func:`_polish_event`): forward-difference step (s) of
#: the event's time derivative, and the largest Newton correction, as a fraction of the step.
POLISH_FD_STEP_S = 1e-7
POLISH_MAX_FRACTION = 1e-3

_A = np.ascontiguousarray(_dop.A[:N_STAGES, :N_STAGES], dtype=np.float64)
_B = np.ascontiguousarray(_dop.B, dtype=np.float64)
_E3 = np.ascontiguousarray(_dop.E3, dtype=np.float64)
_E5 = np.ascontiguousarray(_dop.E5, dtype=np.float64)
_A_EXTRA = np.ascontiguousarray(_dop.A[N_STAGES + 1 :, :], dtype=np.float64)
_D = np.ascontiguousarray(_dop.D, dtype=np.float64)


@register_jitable
def _leg_and_grf(y, p):
    """Leg geometry, GRF and hip torque at a stance state (scalars).

    Returns ``(l, ldot, F_a, G_x, G_z, tau_h, phidot, u.w)``: leg length (m) and speed (m/s),
    axial push (N), GRF on the foot (N), hip torque on the trunk (N m), ccw rate of the
    foot-to-hip vector (rad/s), and the projection of foot->VP on the leg direction (m).
    """
    x, z, th, xd, zd, thd = y[0], y[1], y[2], y[3], y[4], y[5]
    k, c, l0, rhc = p[2], p[3], p[4], p[5]
    xf, zf, vp_on = p[9], p[10], p[11]
    s = math.sin(th)
    co = math.cos(th)
    hx = x + rhc * s
    hz = z - rhc * co
    rw = rhc * thd
    hxd = xd + rw * co
    hzd = zd + rw * s
    dx = hx - xf
    dz = hz - zf
    l2 = dx * dx + dz * dz
    ll = math.sqrt(l2)
    inv_l = 1.0 / ll
    ux = dx * inv_l
    uz = dz * inv_l
    ld = ux * hxd + uz * hzd
    fa = (l0 - ll) * (k - c * ld)
    if vp_on > 0.5:
        # GRF along foot -> VP with the leg-axial component fa (paper eq. tau_VP); the VP sits
        # at the constant offset (p[14], p[15]) from the CoM
        wx = x + p[14] - xf
        wz = z + p[15] - zf
        uw = ux * wx + uz * wz
        f_per_w = fa / uw
        gx = f_per_w * wx
        gz = f_per_w * wz
    else:
        uw = 1.0
        gx = fa * ux
        gz = fa * uz
    tau = dz * gx - dx * gz
    phid = (dx * hzd - dz * hxd) * (inv_l * inv_l)
    return ll, ld, fa, gx, gz, tau, phid, uw


@register_jitable
def _hip_power(y, p):
    """Hip power ``P_hip = tau_h (thetadot - phidot)`` (W) at a stance state."""
    ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(y, p)
    return tau * (y[5] - phid)


@register_jitable(inline="always")
def _rhs_terms(y, p):
    """Stance right-hand side ``dy/dt`` (paper eq. EoM) as a tuple of its 10 components.

    A tuple of scalars, not an array: the compiled integrator writes it into a row of its
    stage array without making an array view per stage (each view costs two atomic
    reference-count operations, which were most of the integrator's time).
    """
    m, J, c, l0, g = p[0], p[1], p[3], p[4], p[6]
    xf, zf = p[9], p[10]
    ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(y, p)
    php = tau * (y[5] - phid)
    return (
        y[3],
        y[4],
        y[5],
        gx / m,
        gz / m - g,
        # J thetaddot = (F - C) x G: the GRF acting at the foot, carried by the massless leg
        ((xf - y[0]) * gz - (zf - y[1]) * gx) / J,
        php,
        php if php > 0.0 else 0.0,
        c * (l0 - ll) * ld * ld,
        y[2],
    )


@register_jitable
def stance_rhs_into(y, p, out):
    """Stance right-hand side ``dy/dt`` (paper eq. EoM) written into ``out``.

    Parameters
    ----------
    y : array (10,)
        Stance state (m, rad, m/s, rad/s, J, J, J, rad s).
    p : array (16,)
        Parameter vector (:data:`PARAM_NAMES`, :func:`vprun.tslip.model.stance_param_vector`).
    out : array (10,)
        Receives the derivative.
    """
    (out[0], out[1], out[2], out[3], out[4], out[5], out[6], out[7], out[8], out[9]) = _rhs_terms(
        y, p
    )


@register_jitable
def stance_events_into(y, p, out):
    """Stance event functions written into ``out`` (order and meaning: table :data:`EVENTS`)."""
    ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(y, p)
    out[0] = ll - p[4]
    out[1] = gx
    out[2] = y[1] - p[12]
    out[3] = -y[2] - p[13]
    out[4] = y[2] - p[13]


@register_jitable(inline="always")
def _smooth_rhs_into(y, p, K, row):
    """The right-hand side the fast integrator steps, into row ``row`` of the stage array ``K``:
    the kinked ``max(P_hip, 0)`` left out."""
    d0, d1, d2, d3, d4, d5, d6, d7, d8, d9 = _rhs_terms(y, p)
    K[row, 0] = d0
    K[row, 1] = d1
    K[row, 2] = d2
    K[row, 3] = d3
    K[row, 4] = d4
    K[row, 5] = d5
    K[row, 6] = d6
    K[row, W_HIP_POS] = 0.0
    K[row, 8] = d8
    K[row, 9] = d9


@njit(cache=True, error_model="numpy")
def _rk_step(y, h, p, K, y_new, tmp):
    """One DOP853 step of size ``h`` from ``y`` (``K[0]`` must hold f(y)); fills K[1:13]."""
    for s in range(1, N_STAGES):
        for i in range(N_STATE):
            tmp[i] = 0.0
        for j in range(s):
            a = _A[s, j]
            if a == 0.0:
                continue
            for i in range(N_STATE):
                tmp[i] += K[j, i] * a
        for i in range(N_STATE):
            tmp[i] = y[i] + h * tmp[i]
        _smooth_rhs_into(tmp, p, K, s)
    for i in range(N_STATE):
        tmp[i] = 0.0
    for j in range(N_STAGES):
        b = _B[j]
        if b == 0.0:
            continue
        for i in range(N_STATE):
            tmp[i] += K[j, i] * b
    for i in range(N_STATE):
        y_new[i] = y[i] + h * tmp[i]
    _smooth_rhs_into(y_new, p, K, N_STAGES)


@njit(cache=True, error_model="numpy")
def _error_norm(K, h, y, y_new, rtol, atol):
    """scipy's DOP853 error norm over the stepped components (all but ``W_HIP_POS``)."""
    e5 = 0.0
    e3 = 0.0
    for i in range(N_STATE):
        if i == W_HIP_POS:
            continue
        sc = TOL_SCALE * (atol + rtol * max(abs(y[i]), abs(y_new[i])))
        a5 = 0.0
        a3 = 0.0
        for j in range(N_STAGES + 1):
            a5 += K[j, i] * _E5[j]
            a3 += K[j, i] * _E3[j]
        e5 += (a5 / sc) ** 2
        e3 += (a3 / sc) ** 2
    if e5 == 0.0 and e3 == 0.0:
        return 0.0
    return abs(h) * e5 / math.sqrt((e5 + E3_WEIGHT * e3) * (N_STATE - 1))


@njit(cache=True, error_model="numpy")
def _dense_coefficients(y, y_new, h, p, K, F, tmp):
    """DOP853's continuous extension of one step (``scipy ... rk.Dop853DenseOutput``).

    ``K[:13]`` holds the step's stages; fills the 3 extra stages ``K[13:16]`` and the
    coefficients ``F`` (7, n). Costs 3 right-hand-side evaluations.
    """
    for s in range(3):
        for i in range(N_STATE):
            tmp[i] = 0.0
        for j in range(N_STAGES + 1 + s):
            a = _A_EXTRA[s, j]
            if a == 0.0:
                continue
            for i in range(N_STATE):
                tmp[i] += K[j, i] * a
        for i in range(N_STATE):
            tmp[i] = y[i] + h * tmp[i]
        _smooth_rhs_into(tmp, p, K, N_STAGES + 1 + s)
    for i in range(N_STATE):
        dy = y_new[i] - y[i]
        F[0, i] = dy
        F[1, i] = h * K[0, i] - dy
        F[2, i] = 2.0 * dy - h * (K[N_STAGES, i] + K[0, i])
    for r in range(4):
        for i in range(N_STATE):
            F[3 + r, i] = 0.0
        for j in range(N_STAGES_EXTENDED):
            d = _D[r, j]
            if d == 0.0:
                continue
            for i in range(N_STATE):
                F[3 + r, i] += d * K[j, i]
        for i in range(N_STATE):
            F[3 + r, i] *= h


@njit(cache=True, error_model="numpy")
def _dense_eval(F, y_old, x, out):
    """State at the normalised time ``x`` in [0, 1] of a step (coefficients ``F``)."""
    for i in range(N_STATE):
        acc = 0.0
        for r in range(INTERPOLATOR_POWER):
            acc += F[INTERPOLATOR_POWER - 1 - r, i]
            if r % 2 == 0:
                acc *= x
            else:
                acc *= 1.0 - x
        out[i] = acc + y_old[i]


@njit(cache=True, error_model="numpy")
def _event_value(j, y, p, ev):
    """Event function ``j`` (``-1``: the hip power) at ``y``."""
    if j < 0:
        return _hip_power(y, p)
    stance_events_into(y, p, ev)
    return ev[j]


@njit(cache=True, error_model="numpy")
def _locate_dense(F, y_old, p, j, x_lo, x_hi, f_lo, f_hi, ys, ev):
    """Root of event ``j`` in ``(x_lo, x_hi]`` on the dense output (Illinois regula falsi).

    ``f_lo`` and ``f_hi`` are the (opposite-signed) values at the bracket ends; returns the
    upper end of the final bracket, so the event has happened at the returned time.
    """
    a, b = x_lo, x_hi
    fa_, fb_ = f_lo, f_hi
    side = 0
    for _ in range(ROOT_MAX_ITER):
        if b - a <= ROOT_XTOL:
            break
        s = (a * fb_ - b * fa_) / (fb_ - fa_)
        if not (a < s < b):
            s = 0.5 * (a + b)
        _dense_eval(F, y_old, s, ys)
        fs = _event_value(j, ys, p, ev)
        if fs == 0.0:
            return s
        if (fs > 0.0) == (fb_ > 0.0):
            b, fb_ = s, fs
            if side == -1:
                fa_ *= 0.5
            side = -1
        else:
            a, fa_ = s, fs
            if side == 1:
                fb_ *= 0.5
            side = 1
    return b


@njit(cache=True, error_model="numpy")
def _polish_event(y, h_root, p, K, j, y_out, tmp, ev):
    """State at an event located on the dense output, at integrator precision.

    One DOP853 step of length ``h_root`` from the node ``y`` (``K[0]`` = f(y)) to the root
    found on the dense output, then one Newton correction of the time along the flow,
    ``dt = -e / (de/dt)`` with ``de/dt`` by a forward difference along ``f`` (its error
    enters only the tiny correction). Returns ``dt`` (s); costs 12 right-hand-side evaluations.
    """
    _rk_step(y, h_root, p, K, y_out, tmp)
    e0 = _event_value(j, y_out, p, ev)
    f = K[N_STAGES]
    eps = POLISH_FD_STEP_S
    for i in range(y.size):
        tmp[i] = y_out[i] + eps * f[i]
    de = (_event_value(j, tmp, p, ev) - e0) / eps
    dt = 0.0
    if de != 0.0 and math.isfinite(de):
        dt = -e0 / de
        if abs(dt) > POLISH_MAX_FRACTION * max(h_root, MIN_STEP_S):
            dt = 0.0  # not in Newton's range: keep the re-stepped state at the dense root
    for i in range(y.size):
        y_out[i] += dt * f[i]
    return dt


@njit(cache=True, error_model="numpy")
def _hermite_dip(p0, p1, w0, w1, h):
    """Where the hip power may dip through zero and back inside one step (or -1).

    The cubic Hermite interpolant of the net hip work (values ``w0``, ``w1`` and slopes ``P``
    at the step ends) has a quadratic slope; if both end powers have one sign and that
    quadratic has its extremum inside the step with the other sign, the extremum's normalised
    time is returned so that the dense output can be checked there.
    """
    # slope of the Hermite cubic in x: s(x) = h * (a x^2 + b x + c)
    dw = (w1 - w0) / h
    a = 3.0 * (p0 + p1) - 6.0 * dw
    b = 6.0 * dw - 4.0 * p0 - 2.0 * p1
    if a == 0.0:
        return -1.0
    xm = -b / (2.0 * a)
    if not 0.0 < xm < 1.0:
        return -1.0
    sm = a * xm * xm + b * xm + p0
    if (sm > 0.0) != (p0 > 0.0) or sm == 0.0:
        return xm
    return -1.0


@njit(cache=True, error_model="numpy")
def integrate_stance_nb(
    y0, p, rtol, atol, t_max, h_init, max_steps, node_t, node_y, node_k, root_t, root_w
):
    """Integrate the stance from touch-down to take-off or a fall.

    Parameters
    ----------
    y0 : array (10,)
        State at touch-down (work integrals zero).
    p : array (16,)
        Parameter vector.
    rtol, atol : float
        Tolerances (scipy's DOP853 error norm).
    t_max : float
        Longest stance (s); beyond it the status is ``no_takeoff``.
    h_init : float
        First trial step (s).
    max_steps : int
        Capacity of ``node_t``/``node_y``.
    node_t : array (max_steps,), node_y : array (max_steps, 10)
        Receive the accepted nodes (for dense output); the last node may lie past ``t_end``.
    node_k : array (max_steps, 13, 10)
        Receive the stages of the step that starts at each node (for dense output).
    root_t, root_w : array (max_roots,)
        Receive the roots of the hip power (s) and the net hip work there (J), in time order.

    Returns
    -------
    status : int
        Key of :data:`STATUS`.
    t_end : float
        Stance duration or time of the fall (s).
    y_end : array (10,)
        State at ``t_end`` (with the positive hip work).
    n_nodes : int
        Accepted nodes stored (including ``t = 0``).
    t_gx : float
        First rising zero of the horizontal GRF (s), NaN if none.
    y_gx : array (10,)
        State there.
    n_rhs : int
        Right-hand-side evaluations.
    n_roots : int
        Hip-power roots stored in ``root_t``/``root_w``.
    positive_first : bool
        Whether the hip power is positive right after touch-down.
    """
    n = y0.size
    max_roots = root_t.size
    K = np.empty((N_STAGES_EXTENDED, n))
    K_loc = np.empty((N_STAGES + 1, n))
    F = np.empty((INTERPOLATOR_POWER, n))
    y = y0.copy()
    y[W_HIP_POS] = 0.0
    y_new = np.empty(n)
    y_end = np.empty(n)
    ys = np.empty(n)
    tmp = np.empty(n)
    ev = np.empty(N_EVENTS)
    ev_old = np.empty(N_EVENTS)
    ev_new = np.empty(N_EVENTS)
    crossed = np.zeros(N_EVENTS, dtype=np.bool_)
    y_gx = np.full(n, np.nan)
    t_gx = np.nan
    _smooth_rhs_into(y, p, K, 0)
    n_rhs = 1
    stance_events_into(y, p, ev_old)
    ev_old[
        EVENT_TAKEOFF
    ] = -1.0  # the leg starts at rest length and compresses (checked by the caller)
    t = 0.0
    h = h_init
    node_t[0] = 0.0
    node_y[0, :] = y
    n_nodes = 1
    rejected = False
    # positive hip work: W_pos = w_pos_done + (w_hip - w_switch if positive else 0)
    positive = False
    positive_first = False
    sign_known = False
    w_pos_done = 0.0
    w_switch = 0.0
    n_roots = 0
    while True:
        if n_nodes >= max_steps:
            return _ST_TOO_MANY, t, y, n_nodes, t_gx, y_gx, n_rhs, n_roots, positive_first
        if h < MIN_STEP_S:
            return _ST_UNDERFLOW, t, y, n_nodes, t_gx, y_gx, n_rhs, n_roots, positive_first
        _rk_step(y, h, p, K, y_new, tmp)
        n_rhs += N_STAGES
        err = _error_norm(K, h, y, y_new, rtol, atol)
        if not math.isfinite(err):
            h *= NONFINITE_FACTOR
            rejected = True
            continue
        if err >= 1.0:
            h *= max(MIN_FACTOR, SAFETY * err**ERROR_EXPONENT)
            rejected = True
            continue
        # ---- accepted step [t, t + h]: events and hip-power roots on the dense output
        stance_events_into(y_new, p, ev_new)
        p_old = K[0, W_HIP]
        p_new = K[N_STAGES, W_HIP]
        any_cross = False
        for j in range(N_EVENTS):
            crossed[j] = False
            if j == EVENT_GRF_X_ZERO and not math.isnan(t_gx):
                continue
            if EVENT_DIRECTION[j] > 0:
                c = ev_old[j] < 0.0 <= ev_new[j]
            else:
                c = ev_old[j] > 0.0 >= ev_new[j]
            crossed[j] = c
            any_cross = any_cross or c
        # hip-power sign changes: one root between opposite end signs, or a dip (two roots)
        p_cross = False
        x_dip = -1.0
        if not sign_known:
            if p_new != 0.0:
                sign_known = True
                positive = p_new > 0.0
                positive_first = positive
        else:
            if p_new != 0.0 and (p_new > 0.0) != positive:
                p_cross = True
            elif p_old != 0.0:
                x_dip = _hermite_dip(p_old, p_new, y[W_HIP], y_new[W_HIP], h)
        dense = False
        if any_cross or p_cross or x_dip >= 0.0:
            _dense_coefficients(y, y_new, h, p, K, F, tmp)
            n_rhs += 3
            dense = True
        # earliest terminal event inside this step
        x_end = 2.0
        best_j = -1
        if any_cross:
            for j in range(N_EVENTS):
                if crossed[j] and EVENT_TERMINAL[j]:
                    x = _locate_dense(F, y, p, j, 0.0, 1.0, ev_old[j], ev_new[j], ys, ev)
                    if x < x_end:
                        x_end = x
                        best_j = j
            if crossed[EVENT_GRF_X_ZERO]:
                x = _locate_dense(
                    F,
                    y,
                    p,
                    EVENT_GRF_X_ZERO,
                    0.0,
                    1.0,
                    ev_old[EVENT_GRF_X_ZERO],
                    ev_new[EVENT_GRF_X_ZERO],
                    ys,
                    ev,
                )
                if best_j < 0 or x <= x_end:
                    t_gx = t + x * h
                    _dense_eval(F, y, x, y_gx)
        # hip-power roots before the end of the stance
        if dense:
            n_r = 0
            xr0 = -1.0
            xr1 = -1.0
            if p_cross:
                xr0 = _locate_dense(F, y, p, -1, 0.0, 1.0, p_old, p_new, ys, ev)
                n_r = 1
            elif x_dip >= 0.0:
                _dense_eval(F, y, x_dip, ys)
                pm = _hip_power(ys, p)
                if pm != 0.0 and (pm > 0.0) != positive:
                    xr0 = _locate_dense(F, y, p, -1, 0.0, x_dip, p_old, pm, ys, ev)
                    xr1 = _locate_dense(F, y, p, -1, x_dip, 1.0, pm, p_new, ys, ev)
                    n_r = 2
            for k in range(n_r):
                xr = xr0 if k == 0 else xr1
                if best_j >= 0 and xr >= x_end:
                    break
                _dense_eval(F, y, xr, ys)
                if positive:
                    w_pos_done += ys[W_HIP] - w_switch
                w_switch = ys[W_HIP]
                positive = not positive
                if n_roots < max_roots:
                    root_t[n_roots] = t + xr * h
                    root_w[n_roots] = ys[W_HIP]
                    n_roots += 1
        for s in range(N_STAGES + 1):  # element loops: a slice copy makes array views
            for i in range(n):
                node_k[n_nodes - 1, s, i] = K[s, i]
        node_t[n_nodes] = t + h
        for i in range(n):
            node_y[n_nodes, i] = y_new[i]
        if best_j >= 0:
            node_y[n_nodes, W_HIP_POS] = math.nan  # past the end of the stance
            n_nodes += 1
            for i in range(n):
                K_loc[0, i] = K[0, i]
            dt = _polish_event(y, x_end * h, p, K_loc, best_j, y_end, tmp, ev)
            n_rhs += N_STAGES
            y_end[W_HIP_POS] = w_pos_done + (y_end[W_HIP] - w_switch if positive else 0.0)
            return (
                EVENT_STATUS[best_j],
                t + x_end * h + dt,
                y_end,
                n_nodes,
                t_gx,
                y_gx,
                n_rhs,
                n_roots,
                positive_first,
            )
        t += h
        for i in range(n):
            y[i] = y_new[i]
        y[W_HIP_POS] = w_pos_done + (y[W_HIP] - w_switch if positive else 0.0)
        node_y[n_nodes, W_HIP_POS] = y[W_HIP_POS]
        n_nodes += 1
        for i in range(n):
            K[0, i] = K[N_STAGES, i]
        for j in range(N_EVENTS):
            ev_old[j] = ev_new[j]
        if t > t_max:
            return _ST_NO_TAKEOFF, t, y, n_nodes, t_gx, y_gx, n_rhs, n_roots, positive_first
        # guard: the GRF direction is undefined once the VP is not ahead of the foot along the leg
        ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(y, p)
        if not uw > 0.0:
            return _ST_GRF_UNDEFINED, t, y, n_nodes, t_gx, y_gx, n_rhs, n_roots, positive_first
        if err == 0.0:
            factor = MAX_FACTOR
        else:
            factor = min(MAX_FACTOR, SAFETY * err**ERROR_EXPONENT)
        if rejected:
            factor = min(1.0, factor)
        rejected = False
        h *= factor


@njit(cache=True, error_model="numpy")
def positive_work_at(times, w_hip, root_t, root_w, n_roots, positive_first, out):
    """Positive hip work (J) at ``times`` (ascending) from the net hip work ``w_hip`` there.

    ``root_t``/``root_w`` are the hip-power roots and the net work at them
    (:func:`integrate_stance_nb`); the hip power is positive right after touch-down if
    ``positive_first``. Between roots the positive work grows with the net work where the
    power is positive and stays constant elsewhere.
    """
    k = 0
    done = 0.0
    w_switch = 0.0
    positive = positive_first
    for i in range(times.size):
        while k < n_roots and root_t[k] <= times[i]:
            if positive:
                done += root_w[k] - w_switch
            w_switch = root_w[k]
            positive = not positive
            k += 1
        out[i] = done + (w_hip[i] - w_switch if positive else 0.0)


@njit(cache=True, error_model="numpy")
def sample_stance_nb(node_t, node_y, node_k, n_nodes, p, times, out):
    """States at ``times`` (ascending, within the stance) by DOP853's dense output.

    The 7th-order continuous extension of scipy's DOP853 (three extra stages per step that
    holds a sample, ``scipy.integrate._ivp.rk.Dop853DenseOutput``) on the stored nodes. The
    positive hip work (``W_HIP_POS``) is not stepped; fill it with :func:`positive_work_at`.
    Returns the right-hand-side evaluations spent.
    """
    n = node_y.shape[1]
    K = np.empty((N_STAGES_EXTENDED, n))
    F = np.empty((INTERPOLATOR_POWER, n))
    tmp = np.empty(n)
    y_a = np.empty(n)
    y_b = np.empty(n)
    ys = np.empty(n)
    idx = -1
    n_rhs = 0
    seg = 0
    # element loops, not row views: each array view costs two atomic reference-count updates
    for k in range(times.size):
        ts = times[k]
        while seg + 2 < n_nodes and node_t[seg + 1] <= ts:
            seg += 1
        if seg != idx:
            idx = seg
            for s in range(N_STAGES + 1):
                for i in range(n):
                    K[s, i] = node_k[idx, s, i]
            for i in range(n):
                y_a[i] = node_y[idx, i]
                y_b[i] = node_y[idx + 1, i]
            _dense_coefficients(y_a, y_b, node_t[idx + 1] - node_t[idx], p, K, F, tmp)
            n_rhs += 3
        x = (ts - node_t[idx]) / (node_t[idx + 1] - node_t[idx])
        _dense_eval(F, y_a, x, ys)
        for i in range(n):
            out[k, i] = ys[i]
    return n_rhs


@njit(cache=True, error_model="numpy")
def stance_outputs_nb(y, p, out):
    """Per-row ``_leg_and_grf`` of stance states ``y`` (n, 10) into ``out`` (n, 8)."""
    for i in range(y.shape[0]):
        ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(y[i], p)
        out[i, 0] = ll
        out[i, 1] = ld
        out[i, 2] = fa
        out[i, 3] = gx
        out[i, 4] = gz
        out[i, 5] = tau
        out[i, 6] = phid
        out[i, 7] = uw


@njit(cache=True, error_model="numpy")
def stance_outputs_stacked_nb(y, p, out):
    """:func:`stance_outputs_nb` for stacked steps: ``y`` (k, n, 10), ``p`` (k, 16), ``out`` (k, n, 8)."""
    for s in range(y.shape[0]):
        stance_outputs_nb(y[s], p[s], out[s])


@njit(cache=True, error_model="numpy")
def leg_checks_nb(y, p):
    """Leg speed (m/s) and the projection of foot -> VP on the leg (m) at a stance state.

    The two touch-down checks of a step (leg compressing, GRF direction defined), compiled:
    :func:`_leg_and_grf` run from Python costs several microseconds per step.
    """
    ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(y, p)
    return ld, uw


# ----------------------------------------------------------------------------- flight
@register_jitable
def _foot_height(t, z0, zd0, g, rhc, th0, thd, offset):
    """Foot height above the ground (m) at time ``t`` of a flight from apex (see model)."""
    return z0 + zd0 * t - 0.5 * g * t * t - rhc * math.cos(th0 + thd * t) - offset


@njit(cache=True, error_model="numpy")
def touchdown_root_nb(lo, hi, z0, zd0, g, rhc, th0, thd, offset, xtol, rtol, maxiter):
    """Root of :func:`_foot_height` in ``[lo, hi]`` by Brent's method.

    A line-by-line port of scipy's ``brentq`` (``scipy/optimize/Zeros/brentq.c``), so that it
    returns the same root as ``scipy.optimize.brentq`` with the same tolerances, without
    calling back into Python. Returns NaN if the bracket holds no sign change.
    """
    xpre = lo
    xcur = hi
    xblk = 0.0
    fblk = 0.0
    spre = 0.0
    scur = 0.0
    fpre = _foot_height(xpre, z0, zd0, g, rhc, th0, thd, offset)
    fcur = _foot_height(xcur, z0, zd0, g, rhc, th0, thd, offset)
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    if (fpre < 0.0) == (fcur < 0.0):
        return math.nan
    for _ in range(maxiter):
        if fpre != 0.0 and fcur != 0.0 and ((fpre < 0.0) != (fcur < 0.0)):
            xblk = xpre
            fblk = fpre
            spre = xcur - xpre
            scur = spre
        if abs(fblk) < abs(fcur):
            xpre = xcur
            xcur = xblk
            xblk = xpre
            fpre = fcur
            fcur = fblk
            fblk = fpre
        delta = (xtol + rtol * abs(xcur)) / 2.0
        sbis = (xblk - xcur) / 2.0
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)  # interpolate
            else:  # extrapolate
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre = scur
                scur = stry  # good short step
            else:
                spre = sbis
                scur = sbis  # bisect
        else:
            spre = sbis
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0.0 else -delta
        fcur = _foot_height(xcur, z0, zd0, g, rhc, th0, thd, offset)
    return xcur


# ----------------------------------------------------------------------------- one call per stance
@njit(cache=True, error_model="numpy")
def stance_nb(
    y0,
    p,
    rtol,
    atol,
    t_max,
    h_init,
    max_steps,
    node_t,
    node_y,
    node_k,
    root_t,
    root_w,
    times,
    samples,
):
    """:func:`integrate_stance_nb`, then ``times.size`` equally spaced samples, in one call.

    Fills ``times`` (s, from touch-down to the end) and ``samples`` (with the positive hip work);
    returns ``status, t_end, y_end, t_gx, y_gx, n_rhs, n_roots``.
    """
    status, t_end, y_end, n_nodes, t_gx, y_gx, n_rhs, n_roots, positive_first = integrate_stance_nb(
        y0, p, rtol, atol, t_max, h_init, max_steps, node_t, node_y, node_k, root_t, root_w
    )
    m = times.size
    if m > 0:
        dt = t_end / (m - 1) if m > 1 else 0.0
        for k in range(m):
            times[k] = k * dt  # as numpy.linspace(0, t_end, m)
        times[m - 1] = t_end
        n_rhs += sample_stance_nb(node_t, node_y, node_k, n_nodes, p, times, samples)
        samples[0, :] = y0
        samples[m - 1, :] = y_end
        positive_work_at(
            times, samples[:, W_HIP], root_t, root_w, n_roots, positive_first, samples[:, W_HIP_POS]
        )
        samples[m - 1, W_HIP_POS] = y_end[W_HIP_POS]
    return status, t_end, y_end, t_gx, y_gx, n_rhs, n_roots


# ----------------------------------------------------------------------------- one call per step
#: Why a step ends before its next apex (``""``: it reached it), by code: the checks at apex and
#: at touch-down and the take-off check of :func:`vprun.tslip.gait.step`, in the order it makes
#: them. A stance that ends without take-off reports the stance status (:data:`STATUS`) instead.
STEP_REASONS = (
    "",
    "non_finite_state",
    "com_too_low",
    "trunk_forward_limit",
    "trunk_backward_limit",
    "impossible_leg_angle",
    "leg_below_ground_at_apex",
    "leg_not_compressing_at_touchdown",
    "grf_undefined",
    "no_apex_after_takeoff",
)
_SR = {name: code for code, name in enumerate(STEP_REASONS)}
_SR_NON_FINITE_STATE = _SR["non_finite_state"]
_SR_COM_TOO_LOW = _SR["com_too_low"]
_SR_TRUNK_FORWARD_LIMIT = _SR["trunk_forward_limit"]
_SR_TRUNK_BACKWARD_LIMIT = _SR["trunk_backward_limit"]
_SR_IMPOSSIBLE_LEG_ANGLE = _SR["impossible_leg_angle"]
_SR_LEG_BELOW_GROUND_AT_APEX = _SR["leg_below_ground_at_apex"]
_SR_LEG_NOT_COMPRESSING_AT_TOUCHDOWN = _SR["leg_not_compressing_at_touchdown"]
_SR_GRF_UNDEFINED = _SR["grf_undefined"]
_SR_NO_APEX_AFTER_TAKEOFF = _SR["no_apex_after_takeoff"]
#: How far a step got: at apex, at touch-down (flight down and leg placed), after the stance
#: integration, at take-off, at the next apex.
STAGE_APEX, STAGE_TOUCHDOWN, STAGE_STANCE, STAGE_TAKEOFF, STAGE_APEX_NEXT = 0, 1, 2, 3, 4
#: Layout of the model vector of :func:`step_prepare_nb` (:func:`vprun.tslip.gait.model_vector`):
#: the first seven entries of :data:`PARAM_NAMES`, the VP radius (m), the lowest CoM height
#: above the ground (m), the largest trunk angle (rad) and the longest stance (s).
MODEL_NAMES = PARAM_NAMES[:7] + ("r_vp", "min_com_height", "theta_max", "t_max")
#: Layout of a step's record (:func:`step_nb`; times in s from the step's start apex, states
#: ``x, z, theta, xdot, zdot, thetadot``): slices and positions.
REC_T_DOWN = 0
REC_TOUCHDOWN = slice(1, 7)
REC_FOOT = slice(7, 9)
REC_STANCE = 9
REC_TAKEOFF = slice(10, 16)
REC_T_UP = 16
REC_NEXT_APEX = slice(17, 23)
REC_W_HIP, REC_W_HIP_POS, REC_W_DAMPER, REC_THETA_MEAN, REC_T_GX = 23, 24, 25, 26, 27
REC_GX_STATE = slice(28, 34)
N_REC = 34
_EPS = float(np.finfo(np.float64).eps)


@register_jitable
def _apex_foot_height(t, z0, zd0, g, rhc, th0, thd, l0_sl, z_ground):
    """Foot height above ``z_ground`` (m) at time ``t`` of a flight from apex, leg held at rest
    length (``l0_sl = l0 sin(theta_L)``); the association of :func:`touchdown_time_nb`'s checks."""
    return z0 + zd0 * t - 0.5 * g * t * t - rhc * math.cos(th0 + thd * t) - l0_sl - z_ground


@njit(cache=True, error_model="numpy")
def touchdown_time_nb(z0, th0, zd0, thd, theta_l, g, rhc, l0, z_ground):
    """Time (s) from apex to touch-down, NaN if the foot is not above the ground at apex.

    The first root of the foot height after apex by Brent's method (:func:`touchdown_root_nb`)
    on a bracket that provably holds it: the foot height is concave in ``t`` while
    ``r_hc thetadot^2 < g``; otherwise the bracket is searched on a grid of 2049 points for
    the first sign change (see :func:`vprun.tslip.model.touchdown_time`).
    """
    sl = math.sin(theta_l)
    l0_sl = l0 * sl
    f0 = _apex_foot_height(0.0, z0, zd0, g, rhc, th0, thd, l0_sl, z_ground)
    if not f0 > 0.0:
        return math.nan
    # beyond t_hi the CoM bound z(t) + r_hc - l0 sin(theta_L) is below the ground
    reach = z0 + rhc - l0_sl - z_ground
    t_hi = (zd0 + math.sqrt(zd0 * zd0 + 2.0 * g * max(reach, 0.0))) / g * (1 + 1e-12) + 1e-12
    lo, hi = 0.0, t_hi
    if not rhc * thd * thd < g:  # a trunk spinning faster than ~10 rad/s
        n = 2049
        step = t_hi / (n - 1)
        prev = 0.0
        for i in range(n):
            t = i * step if i < n - 1 else t_hi  # as numpy.linspace(0, t_hi, n)
            if _apex_foot_height(t, z0, zd0, g, rhc, th0, thd, l0_sl, z_ground) <= 0.0:
                lo, hi = (prev, t) if i > 0 else (t, t)
                break
            prev = t
    return touchdown_root_nb(
        lo, hi, z0, zd0, g, rhc, th0, thd, l0_sl + z_ground, 1e-16, 4 * _EPS, 200
    )


@register_jitable
def flight_into(state, t, g, out):
    """Closed-form flight: ``out`` = state ``(x, z, theta, xdot, zdot, thetadot)`` after ``t`` (s)."""
    x, z, th, xd, zd, thd = state[0], state[1], state[2], state[3], state[4], state[5]
    out[0] = x + xd * t
    out[1] = z + zd * t - 0.5 * g * t * t
    out[2] = th + thd * t
    out[3] = xd
    out[4] = zd - g * t
    out[5] = thd


@register_jitable
def _theta_integral(state, t):
    """``int_0^t theta dt`` (rad s) over a flight of duration ``t`` from ``state``."""
    return state[2] * t + 0.5 * state[5] * t * t


@njit(cache=True, error_model="numpy")
def step_prepare_nb(apex, theta_l, theta_vp, z_ground, model, p, rec):
    """A step from apex to touch-down: the checks at apex, the flight down and the leg placed.

    Parameters
    ----------
    apex : array (6,)
        Start apex ``(x, z, theta, xdot, zdot, thetadot)`` (m, rad, m/s, rad/s).
    theta_l, theta_vp, z_ground : float
        Leg angle at touch-down (rad), VP angle (rad), ground height of the contact (m).
    model : array (11,)
        :data:`MODEL_NAMES`.
    p : array (16,)
        Receives the stance parameter vector (:data:`PARAM_NAMES`).
    rec : array (N_REC,)
        Receives the touch-down part of the step's record (time, state, foot).

    Returns
    -------
    stage, reason : int
        :data:`STAGE_TOUCHDOWN` and 0 if the stance can start, else the stage reached and the
        code in :data:`STEP_REASONS`.
    """
    finite = math.isfinite(theta_l) and math.isfinite(theta_vp)
    for i in range(6):
        finite = finite and math.isfinite(apex[i])
    if not finite:
        return STAGE_APEX, _SR_NON_FINITE_STATE
    g, rhc, l0 = model[6], model[5], model[4]
    if apex[1] - z_ground < model[8]:
        return STAGE_APEX, _SR_COM_TOO_LOW
    if abs(apex[2]) > model[9]:
        if apex[2] < 0:
            return STAGE_APEX, _SR_TRUNK_FORWARD_LIMIT
        return STAGE_APEX, _SR_TRUNK_BACKWARD_LIMIT
    if not 0.0 < theta_l < math.pi:
        return STAGE_APEX, _SR_IMPOSSIBLE_LEG_ANGLE
    t_td = touchdown_time_nb(apex[1], apex[2], apex[4], apex[5], theta_l, g, rhc, l0, z_ground)
    if math.isnan(t_td):
        return STAGE_APEX, _SR_LEG_BELOW_GROUND_AT_APEX
    rec[REC_T_DOWN] = t_td
    td = rec[REC_TOUCHDOWN]
    flight_into(apex, t_td, g, td)
    xf = td[0] + rhc * math.sin(td[2]) + l0 * math.cos(theta_l)
    zf = td[1] - rhc * math.cos(td[2]) - l0 * math.sin(theta_l)
    rec[7] = xf
    rec[8] = zf
    r_vp = model[7]
    for i in range(7):
        p[i] = model[i]
    p[7] = r_vp
    p[8] = theta_vp
    p[9] = xf
    p[10] = zf
    p[11] = 1.0
    p[12] = zf + model[8]
    p[13] = model[9]
    p[14] = -r_vp * math.sin(theta_vp)
    p[15] = r_vp * math.cos(theta_vp)
    y0 = np.zeros(N_STATE)
    y0[:6] = td
    ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(y0, p)
    if not ld < 0.0:
        return STAGE_TOUCHDOWN, _SR_LEG_NOT_COMPRESSING_AT_TOUCHDOWN
    if not uw > 0.0:
        return STAGE_TOUCHDOWN, _SR_GRF_UNDEFINED
    return STAGE_TOUCHDOWN, 0


@njit(cache=True, error_model="numpy")
def step_finish_nb(apex, model, rec, t_end, y_end, t_gx, y_gx):
    """A step from take-off to the next apex, after a stance that ended with take-off.

    Fills the take-off state, the stance's work integrals and the zero of the horizontal GRF,
    then (if the runner rises) the flight up, the next apex (``zdot = 0`` exactly) and the
    time-mean trunk angle over the step into ``rec``. Returns the stage and reason code
    (:data:`STAGE_APEX_NEXT` and 0, or :data:`STAGE_TAKEOFF` and ``no_apex_after_takeoff``).
    """
    g = model[6]
    rec[REC_STANCE] = t_end
    to = rec[REC_TAKEOFF]
    for i in range(6):
        to[i] = y_end[i]
        rec[REC_GX_STATE.start + i] = y_gx[i]
    rec[REC_W_HIP] = y_end[W_HIP]
    rec[REC_W_HIP_POS] = y_end[W_HIP_POS]
    rec[REC_W_DAMPER] = y_end[8]
    rec[REC_T_GX] = t_gx
    if not to[4] > 0.0:
        return STAGE_TAKEOFF, _SR_NO_APEX_AFTER_TAKEOFF
    t_up = to[4] / g
    rec[REC_T_UP] = t_up
    nxt = rec[REC_NEXT_APEX]
    flight_into(to, t_up, g, nxt)
    nxt[4] = 0.0  # exactly at apex
    t_td = rec[REC_T_DOWN]
    total = t_td + t_end + t_up
    rec[REC_THETA_MEAN] = (
        _theta_integral(apex, t_td) + y_end[9] + _theta_integral(to, t_up)
    ) / total
    return STAGE_APEX_NEXT, 0


@njit(cache=True, error_model="numpy")
def step_nb(
    apex,
    theta_l,
    theta_vp,
    z_ground,
    model,
    rtol,
    atol,
    h_init,
    max_steps,
    node_t,
    node_y,
    node_k,
    root_t,
    root_w,
    times,
    samples,
    p,
    rec,
):
    """One step of the fast engine in one call: :func:`step_prepare_nb`, the stance
    (:func:`stance_nb`, with ``times.size`` samples) and :func:`step_finish_nb`.

    Returns ``stage, reason, stance_status, n_rhs, n_roots`` (``stance_status``: key of
    :data:`STATUS`, -1 if no stance was integrated).
    """
    rec[:] = np.nan
    stage, reason = step_prepare_nb(apex, theta_l, theta_vp, z_ground, model, p, rec)
    if reason != 0:
        return stage, reason, -1, 0, 0
    y0 = np.zeros(N_STATE)
    y0[:6] = rec[REC_TOUCHDOWN]
    status, t_end, y_end, t_gx, y_gx, n_rhs, n_roots = stance_nb(
        y0,
        p,
        rtol,
        atol,
        model[10],
        h_init,
        max_steps,
        node_t,
        node_y,
        node_k,
        root_t,
        root_w,
        times,
        samples,
    )
    rec[REC_STANCE] = t_end
    if status != 0:
        return STAGE_STANCE, 0, status, n_rhs, n_roots
    stage, reason = step_finish_nb(apex, model, rec, t_end, y_end, t_gx, y_gx)
    return stage, reason, status, n_rhs, n_roots


# ----------------------------------------------------------------------------- post-processing
#: Rows of the series array of :func:`stance_series_nb`, in the order of
#: ``vprun.tslip.quantities.SERIES_VARIABLES``.
SERIES_NAMES = (
    "com_x_m",
    "com_z_m",
    "com_xdot_m_per_s",
    "com_zdot_m_per_s",
    "trunk_angle_deg",
    "grf_x_bw",
    "grf_z_bw",
    "hip_torque_nm",
    "leg_length_m",
    "kinetic_energy_j",
    "potential_energy_j",
    "spring_energy_j",
    "hip_work_cum_j",
    "damper_work_cum_j",
)
#: Columns of the peak array of :func:`stance_series_nb`: refined maxima of the vertical GRF
#: and of the horizontal GRF's magnitude (N), of the trunk angle and of its negative (rad), of
#: the leg compression ``l0 - l`` (m).
PEAK_NAMES = ("grf_z", "abs_grf_x", "theta", "minus_theta", "deflection")
_RAD_TO_DEG = 180.0 / math.pi  # numpy.degrees multiplies by this


@register_jitable
def _refined_row_max(v):
    """Maximum of ``v`` (first one), refined by the parabola through it and its neighbours
    when it is interior (``b - (a - c)^2 / (8 (a - 2 b + c))``)."""
    n = v.size
    i = 0
    for j in range(1, n):
        if v[j] > v[i]:
            i = j
    b = v[i]
    if 0 < i < n - 1:
        a = v[i - 1]
        c = v[i + 1]
        den = a - 2 * b + c
        if den != 0.0:
            d = a - c
            return b - 0.125 * (d * d) / den
    return b


@njit(cache=True, error_model="numpy")
def stance_series_nb(y, p, rows, zg, bw, r_hc, series, peaks, hip_x, hip_z, grf):
    """Stance series and sample-based peaks of stacked steps, one pass over the samples.

    Parameters
    ----------
    y : array (k, n, 10)
        Stance samples of ``k`` steps.
    p : array (k, 16)
        Their parameter vectors (:data:`PARAM_NAMES`).
    rows : int array (k,)
        Row of each step in ``series`` and ``peaks``.
    zg : array (k,)
        Ground height of each step's contact (m).
    bw, r_hc : float
        Body weight (N) and hip-to-CoM distance (m).
    series : array (14, n_rows, n)
        Receives :data:`SERIES_NAMES` (the units of ``vprun.tslip.quantities.SERIES_VARIABLES``).
    peaks : array (n_rows, 5)
        Receives :data:`PEAK_NAMES`.
    hip_x, hip_z : array (k, n)
        Receive the foot's position relative to the hip (m), for the VP.
    grf : array (k, n, 2)
        Receives the GRF (N).
    """
    k_steps, n = y.shape[0], y.shape[1]
    work = np.empty((5, n))
    for s in range(k_steps):
        r = rows[s]
        m, J, k_leg, l0 = p[s, 0], p[s, 1], p[s, 2], p[s, 4]
        g, xf, zf = p[s, 6], p[s, 9], p[s, 10]
        z0 = zg[s]
        for i in range(n):
            ys = y[s, i]
            ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(ys, p[s])
            xd, zd, thd = ys[3], ys[4], ys[5]
            series[0, r, i] = ys[0] - xf
            series[1, r, i] = ys[1] - z0
            series[2, r, i] = xd
            series[3, r, i] = zd
            series[4, r, i] = ys[2] * _RAD_TO_DEG
            series[5, r, i] = gx / bw
            series[6, r, i] = gz / bw
            series[7, r, i] = tau
            series[8, r, i] = ll
            series[9, r, i] = 0.5 * m * (xd * xd + zd * zd) + 0.5 * J * (thd * thd)
            series[10, r, i] = m * g * (ys[1] - z0)
            dl = l0 - ll
            series[11, r, i] = 0.5 * k_leg * (dl * dl)
            series[12, r, i] = ys[6]
            series[13, r, i] = ys[8]
            work[0, i] = gz
            work[1, i] = abs(gx)
            work[2, i] = ys[2]
            work[3, i] = -ys[2]
            work[4, i] = dl
            hip_x[s, i] = xf - (ys[0] + r_hc * math.sin(ys[2]))
            hip_z[s, i] = zf - (ys[1] - r_hc * math.cos(ys[2]))
            grf[s, i, 0] = gx
            grf[s, i, 1] = gz
        for j in range(5):
            peaks[r, j] = _refined_row_max(work[j])
