"""Compiled stance kernels and the fast fixed-order adaptive integrator (DOP853).

The right-hand side, the GRF/hip-torque geometry and the event functions are written once in
plain Python on scalars and marked ``register_jitable``: called from Python they are ordinary
pure-Python functions (the reference path integrates them with ``scipy.integrate.solve_ivp``);
called from the numba-compiled integrator below they are compiled inline. Kernels and
integrator share this one file on purpose: numba's on-disk cache (``cache=True``) is invalidated
by the modification time of the file that holds the compiled function, so keeping the kernels
here guarantees that an edited kernel is recompiled.

Why an own integrator: ``solve_ivp`` calls a Python right-hand side through Python-level
machinery at every stage (~10-20 us each); the stance needs a few thousand evaluations at
rtol = atol = 1e-12. The integrator below is the Dormand-Prince 8(5,3) method with exactly
scipy's coefficients (``scipy.integrate._ivp.dop853_coefficients``), error norm and step-size
control, run entirely in machine code. Events are located by root-finding on the length of a
single DOP853 step from the last accepted node (each trial step is as accurate as the accepted
step that contains it), which gives event times at integrator precision.

Conventions: see :mod:`vprun.tslip`. Sign conventions of the state: :data:`N_STATE` components
``x, z, theta, xdot, zdot, thetadot, w_hip, w_hip_pos, w_damper, theta_int``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numba.extending import register_jitable
from scipy.integrate._ivp import dop853_coefficients as _dop

__all__ = [
    "N_STATE",
    "STATUS",
    "stance_rhs_into",
    "stance_events_into",
    "integrate_stance_nb",
    "sample_stance_nb",
]

N_STATE = 10

#: Status codes returned by :func:`integrate_stance_nb`.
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

_A = np.ascontiguousarray(_dop.A[:12, :12], dtype=np.float64)
_B = np.ascontiguousarray(_dop.B, dtype=np.float64)
_E3 = np.ascontiguousarray(_dop.E3, dtype=np.float64)
_E5 = np.ascontiguousarray(_dop.E5, dtype=np.float64)
_A_EXTRA = np.ascontiguousarray(_dop.A[13:, :], dtype=np.float64)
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
    rvp, thvp, xf, zf, vp_on = p[7], p[8], p[9], p[10], p[11]
    s = math.sin(th)
    co = math.cos(th)
    hx = x + rhc * s
    hz = z - rhc * co
    hxd = xd + rhc * co * thd
    hzd = zd + rhc * s * thd
    dx = hx - xf
    dz = hz - zf
    l2 = dx * dx + dz * dz
    ll = math.sqrt(l2)
    ux = dx / ll
    uz = dz / ll
    ld = ux * hxd + uz * hzd
    fa = (l0 - ll) * (k - c * ld)
    if vp_on > 0.5:
        # GRF along foot -> VP with the leg-axial component fa (paper eq. tau_VP)
        wx = x - rvp * math.sin(thvp) - xf
        wz = z + rvp * math.cos(thvp) - zf
        uw = ux * wx + uz * wz
        gx = fa * wx / uw
        gz = fa * wz / uw
    else:
        uw = 1.0
        gx = fa * ux
        gz = fa * uz
    tau = -(dx * gz - dz * gx)
    phid = (dx * hzd - dz * hxd) / l2
    return ll, ld, fa, gx, gz, tau, phid, uw


@register_jitable
def stance_rhs_into(y, p, out):
    """Stance right-hand side ``dy/dt`` (paper eq. EoM) written into ``out``.

    Parameters
    ----------
    y : array (10,)
        Stance state (m, rad, m/s, rad/s, J, J, J, rad s).
    p : array (14,)
        Parameter vector of :func:`vprun.tslip.model.stance_param_vector`.
    out : array (10,)
        Receives the derivative.
    """
    m, J, c, l0, g = p[0], p[1], p[3], p[4], p[6]
    xf, zf = p[9], p[10]
    ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(y, p)
    out[0] = y[3]
    out[1] = y[4]
    out[2] = y[5]
    out[3] = gx / m
    out[4] = gz / m - g
    # J thetaddot = (F - C) x G: the GRF acting at the foot, carried by the massless leg
    out[5] = ((xf - y[0]) * gz - (zf - y[1]) * gx) / J
    php = tau * (y[5] - phid)
    out[6] = php
    out[7] = php if php > 0.0 else 0.0
    out[8] = c * (l0 - ll) * ld * ld
    out[9] = y[2]


@register_jitable
def stance_events_into(y, p, out):
    """Stance event functions written into ``out`` (order ``EVENT_NAMES`` of the model).

    ``l - l0`` (take-off, rising), ``G_x`` (braking -> propulsion, rising, not terminal),
    ``z - z_min`` (CoM too low, falling), ``theta - theta_max`` and ``-theta - theta_max``
    (trunk limits, rising).
    """
    ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(y, p)
    out[0] = ll - p[4]
    out[1] = gx
    out[2] = y[1] - p[12]
    out[3] = -y[2] - p[13]
    out[4] = y[2] - p[13]


@njit(cache=True)
def _rk_step(y, h, p, K, y_new, n):
    """One DOP853 step of size ``h`` from ``y`` (``K[0]`` must hold f(y)); fills K[1:13]."""
    tmp = np.empty(n)
    for s in range(1, 12):
        for i in range(n):
            acc = 0.0
            for j in range(s):
                acc += K[j, i] * _A[s, j]
            tmp[i] = y[i] + h * acc
        stance_rhs_into(tmp, p, K[s])
    for i in range(n):
        acc = 0.0
        for j in range(12):
            acc += K[j, i] * _B[j]
        y_new[i] = y[i] + h * acc
    stance_rhs_into(y_new, p, K[12])


@njit(cache=True)
def _error_norm(K, h, y, y_new, rtol, atol, n):
    e5 = 0.0
    e3 = 0.0
    for i in range(n):
        sc = atol + rtol * max(abs(y[i]), abs(y_new[i]))
        a5 = 0.0
        a3 = 0.0
        for j in range(13):
            a5 += K[j, i] * _E5[j]
            a3 += K[j, i] * _E3[j]
        e5 += (a5 / sc) ** 2
        e3 += (a3 / sc) ** 2
    if e5 == 0.0 and e3 == 0.0:
        return 0.0
    return abs(h) * e5 / math.sqrt((e5 + 0.01 * e3) * n)


@njit(cache=True)
def _locate(y, h, p, K, ev_lo, ev_hi, j, n):
    """Root in (0, h] of event ``j`` along a single step from ``y`` (Illinois regula falsi)."""
    y_s = np.empty(n)
    ev = np.empty(5)
    a, b = 0.0, h
    fa_, fb_ = ev_lo, ev_hi
    side = 0
    s = b
    n_eval = 0
    for _ in range(100):
        if b - a <= 1e-15 + 4e-16 * b:
            break
        s = (a * fb_ - b * fa_) / (fb_ - fa_)
        if not (a < s < b):
            s = 0.5 * (a + b)
        _rk_step(y, s, p, K, y_s, n)
        n_eval += 12
        stance_events_into(y_s, p, ev)
        fs = ev[j]
        if fs == 0.0:
            a = s
            b = s
            break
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
    return b, n_eval


@njit(cache=True)
def integrate_stance_nb(y0, p, rtol, atol, t_max, h_init, max_steps, node_t, node_y, node_k):
    """Integrate the stance from touch-down to take-off or a fall.

    Parameters
    ----------
    y0 : array (10,)
        State at touch-down (work integrals zero).
    p : array (14,)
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
        Receive the accepted nodes (for dense output).
    node_k : array (max_steps, 13, 10)
        Receive the stages of the step that starts at each node (for dense output).

    Returns
    -------
    status : int
        Key of :data:`STATUS`.
    t_end : float
        Stance duration or time of the fall (s).
    y_end : array (10,)
        State at ``t_end``.
    n_nodes : int
        Accepted nodes stored (including ``t = 0``).
    t_gx : float
        First rising zero of the horizontal GRF (s), NaN if none.
    y_gx : array (10,)
        State there.
    n_rhs : int
        Right-hand-side evaluations.
    """
    n = y0.size
    K = np.empty((13, n))
    y = y0.copy()
    y_new = np.empty(n)
    ev_old = np.empty(5)
    ev_new = np.empty(5)
    y_gx = np.full(n, np.nan)
    t_gx = np.nan
    stance_rhs_into(y, p, K[0])
    n_rhs = 1
    stance_events_into(y, p, ev_old)
    ev_old[0] = -1.0  # the leg starts at rest length and compresses (checked by the caller)
    t = 0.0
    h = h_init
    node_t[0] = 0.0
    node_y[0, :] = y
    n_nodes = 1
    rejected = False
    K_loc = np.empty((13, n))
    y_tmp = np.empty(n)
    while True:
        if n_nodes >= max_steps:
            return 6, t, y, n_nodes, t_gx, y_gx, n_rhs
        if h < 1e-14:
            return 5, t, y, n_nodes, t_gx, y_gx, n_rhs
        _rk_step(y, h, p, K, y_new, n)
        n_rhs += 12
        err = _error_norm(K, h, y, y_new, rtol, atol, n)
        if not math.isfinite(err):
            h *= 0.2
            rejected = True
            continue
        if err >= 1.0:
            h *= max(0.2, 0.9 * err ** (-0.125))
            rejected = True
            continue
        stance_events_into(y_new, p, ev_new)
        # earliest terminal event inside this step
        best_j = -1
        best_s = 2.0 * h
        for j in (0, 2, 3, 4):
            rising = j != 2
            if rising:
                crossed = ev_old[j] < 0.0 <= ev_new[j]
            else:
                crossed = ev_old[j] > 0.0 >= ev_new[j]
            if crossed:
                K_loc[0, :] = K[0, :]
                s, n_eval = _locate(y, h, p, K_loc, ev_old[j], ev_new[j], j, n)
                n_rhs += n_eval
                if s < best_s:
                    best_s = s
                    best_j = j
        if math.isnan(t_gx) and ev_old[1] < 0.0 <= ev_new[1]:
            K_loc[0, :] = K[0, :]
            s, n_eval = _locate(y, h, p, K_loc, ev_old[1], ev_new[1], 1, n)
            n_rhs += n_eval
            if best_j < 0 or s <= best_s:
                K_loc[0, :] = K[0, :]
                _rk_step(y, s, p, K_loc, y_tmp, n)
                n_rhs += 12
                t_gx = t + s
                y_gx[:] = y_tmp
        if best_j >= 0:
            K_loc[0, :] = K[0, :]
            _rk_step(y, best_s, p, K_loc, y_tmp, n)
            n_rhs += 12
            status = 0
            if best_j == 2:
                status = 1
            elif best_j == 3:
                status = 2
            elif best_j == 4:
                status = 3
            node_k[n_nodes - 1, :, :] = K_loc
            node_t[n_nodes] = t + best_s
            node_y[n_nodes, :] = y_tmp
            n_nodes += 1
            return status, t + best_s, y_tmp, n_nodes, t_gx, y_gx, n_rhs
        node_k[n_nodes - 1, :, :] = K
        t += h
        y[:] = y_new
        K[0, :] = K[12, :]
        for j in range(5):
            ev_old[j] = ev_new[j]
        node_t[n_nodes] = t
        node_y[n_nodes, :] = y
        n_nodes += 1
        if t > t_max:
            return 4, t, y, n_nodes, t_gx, y_gx, n_rhs
        # guard: the GRF direction is undefined once the VP is not ahead of the foot along the leg
        ll, ld, fa, gx, gz, tau, phid, uw = _leg_and_grf(y, p)
        if not uw > 0.0:
            return 7, t, y, n_nodes, t_gx, y_gx, n_rhs
        if err == 0.0:
            factor = 10.0
        else:
            factor = min(10.0, 0.9 * err ** (-0.125))
        if rejected:
            factor = min(1.0, factor)
        rejected = False
        h *= factor


@njit(cache=True)
def sample_stance_nb(node_t, node_y, node_k, n_nodes, p, times, out):
    """States at ``times`` (ascending, within the stance) by DOP853's dense output.

    The 7th-order continuous extension of scipy's DOP853 (three extra stages per step that
    holds a sample, ``scipy.integrate._ivp.rk.Dop853DenseOutput``) on the stored nodes.
    Returns the right-hand-side evaluations spent.
    """
    n = node_y.shape[1]
    K = np.empty((16, n))
    F = np.empty((7, n))
    tmp = np.empty(n)
    idx = -1
    n_rhs = 0
    seg = 0
    for k in range(times.size):
        ts = times[k]
        while seg + 2 < n_nodes and node_t[seg + 1] <= ts:
            seg += 1
        if seg != idx:
            idx = seg
            h = node_t[idx + 1] - node_t[idx]
            K[:13, :] = node_k[idx]
            for s in range(3):
                for i in range(n):
                    acc = 0.0
                    for j in range(13 + s):
                        acc += K[j, i] * _A_EXTRA[s, j]
                    tmp[i] = node_y[idx, i] + h * acc
                stance_rhs_into(tmp, p, K[13 + s])
            n_rhs += 3
            for i in range(n):
                dy = node_y[idx + 1, i] - node_y[idx, i]
                F[0, i] = dy
                F[1, i] = h * K[0, i] - dy
                F[2, i] = 2.0 * dy - h * (K[12, i] + K[0, i])
                for r in range(4):
                    acc = 0.0
                    for j in range(16):
                        acc += _D[r, j] * K[j, i]
                    F[3 + r, i] = h * acc
        h = node_t[idx + 1] - node_t[idx]
        x = (ts - node_t[idx]) / h
        for i in range(n):
            acc = 0.0
            for r in range(7):
                acc += F[6 - r, i]
                if r % 2 == 0:
                    acc *= x
                else:
                    acc *= 1.0 - x
            out[k, i] = acc + node_y[idx, i]
    return n_rhs


@njit(cache=True)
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
