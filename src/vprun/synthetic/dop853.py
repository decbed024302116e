"""Compiled DOP853 for one stance of the synthetic runner, with its dense output.

:func:`stance_dop853` integrates the compiled stance right-hand side
(:func:`vprun.synthetic.dynamics._stance_rhs`) over one contact in compiled code, without a
Python call per right-hand-side evaluation, and returns a :class:`StanceSolution` whose
``sol(t)`` evaluates DOP853's 7th-order continuous extension, also compiled.

It is scipy's DOP853 (``scipy.integrate._ivp.rk.DOP853``) step by step: the same coefficients
(``scipy.integrate._ivp.dop853_coefficients``), initial step (``common.select_initial_step``),
error norm, step-size control (safety 0.9, factors 0.2-10, no growth right after a rejection)
and continuous extension (three extra stages per step). The reference is
``scipy.integrate.solve_ivp(..., method="DOP853", dense_output=True)`` on the plain-Python
right-hand side (:func:`vprun.synthetic.dynamics.stance_rhs_python`); the two differ only by
the rounding of the stage sums (scipy sums with BLAS), and tests bound that difference.

Units: SI (s, m, m/s); the state is (x, z, vx, vz) of the CoM.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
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
from vprun.synthetic.dynamics import StanceSpec, _stance_rhs, simulate_stance

__all__ = ["StanceSolution", "compile_kernels", "stance_dop853"]

N_STATE = 4

_A = np.ascontiguousarray(_dop.A, dtype=np.float64)  # (16, 16): main rows 0-11, extra 13-15
_C = np.ascontiguousarray(_dop.C, dtype=np.float64)
_E3 = np.ascontiguousarray(_dop.E3, dtype=np.float64)
_E5 = np.ascontiguousarray(_dop.E5, dtype=np.float64)
_D = np.ascontiguousarray(_dop.D, dtype=np.float64)
_COEFFICIENTS = (_A, _C, _E5, _E3, _D)
#: Steps the integrator has room for at first (a stance takes 20-60); doubled when short.
_FIRST_CAPACITY = 256


@njit(cache=True)
def _stage(t, y, p, b, w, square, out):
    """``out[:] = _stance_rhs(t, y, p, b, w, square)`` (element by element)."""
    f = _stance_rhs(t, y, p, b, w, square)
    out[0], out[1], out[2], out[3] = f[0], f[1], f[2], f[3]


@njit(cache=True)
def _stages(s0, s1, t, y, h, K, tmp, A, C, p, b, w, square):
    """Runge-Kutta stages ``s0 .. s1 - 1`` of a step ``h`` from (t, y): fills ``K[s]``.

    ``tmp`` ends as the last stage's state (the step's result for the stage with ``A[s] = B``).
    """
    for s in range(s0, s1):
        for i in range(N_STATE):
            acc = 0.0
            for j in range(s):
                acc += K[j, i] * A[s, j]
            tmp[i] = y[i] + acc * h
        _stage(t + C[s] * h, tmp, p, b, w, square, K[s])


@njit(cache=True)
def _integrate(t_nodes, y0, rtol, atol, p, b, w, square, cap, A, C, E5, E3, D):
    """DOP853 across the segments ``t_nodes``: node times, node states, extension coefficients.

    Each segment [t_nodes[k], t_nodes[k + 1]] is integrated as ``solve_ivp`` integrates an
    interval (a fresh initial step), from the state the previous one ended with. Returns
    ``(ts, ys, F, n_rhs)``: ``ts`` (n + 1,), ``ys`` (n + 1, 4), ``F`` (n, 7, 4) (the
    ``scipy ... Dop853DenseOutput.F`` of each step) and the number of right-hand-side
    evaluations, or ``n_rhs = -1`` if the step size fell below scipy's minimum and ``-2`` if
    more than ``cap`` steps were needed. ``A, C, E5, E3, D``: :data:`_COEFFICIENTS`.
    """
    K = np.empty((N_STAGES_EXTENDED, N_STATE))
    tmp = np.empty(N_STATE)
    y = y0.copy()
    y_new = np.empty(N_STATE)
    ts = np.empty(cap)
    ys = np.empty((cap, N_STATE))
    F = np.empty((cap, INTERPOLATOR_POWER, N_STATE))
    ts[0] = t_nodes[0]
    for i in range(N_STATE):
        ys[0, i] = y[i]
    n_rhs = 0
    n = 0
    for seg in range(t_nodes.size - 1):
        t0 = t_nodes[seg]
        t1 = t_nodes[seg + 1]
        _stage(t0, y, p, b, w, square, K[0])
        n_rhs += 1
        # --- initial step: scipy.integrate._ivp.common.select_initial_step (forward)
        interval = abs(t1 - t0)
        d0 = 0.0
        d1 = 0.0
        for i in range(N_STATE):
            sc = atol + abs(y[i]) * rtol
            q0 = y[i] / sc
            q1 = K[0, i] / sc
            d0 += q0 * q0  # products, not ** 2: numba compiles an integer power routine
            d1 += q1 * q1
        d0 = math.sqrt(d0) / math.sqrt(N_STATE)
        d1 = math.sqrt(d1) / math.sqrt(N_STATE)
        h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
        h0 = min(h0, interval)
        for i in range(N_STATE):
            tmp[i] = y[i] + h0 * K[0, i]
        _stage(t0 + h0, tmp, p, b, w, square, K[1])
        n_rhs += 1
        d2 = 0.0
        for i in range(N_STATE):
            sc = atol + abs(y[i]) * rtol
            q2 = (K[1, i] - K[0, i]) / sc
            d2 += q2 * q2
        d2 = math.sqrt(d2) / math.sqrt(N_STATE) / h0
        if d1 <= 1e-15 and d2 <= 1e-15:
            h1 = max(1e-6, h0 * 1e-3)
        else:
            h1 = (0.01 / max(d1, d2)) ** (1.0 / 8.0)
        h_abs = min(100.0 * h0, h1, interval)
        # --- steps: scipy.integrate._ivp.rk.RungeKutta._step_impl with DOP853's error norm
        t = t0
        while t < t1:
            min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
            if h_abs < min_step:
                h_abs = min_step
            rejected = False
            while True:
                if h_abs < min_step:
                    return ts[:1], ys[:1], F[:0], -1
                t_new = t + h_abs
                if t_new > t1:
                    t_new = t1
                h = t_new - t
                h_abs = abs(h)
                # stages 1-11, then stage 12 = the step's result (A[12, :12] = B, C[12] = 1)
                _stages(1, N_STAGES + 1, t, y, h, K, y_new, A, C, p, b, w, square)
                n_rhs += N_STAGES
                e5 = 0.0
                e3 = 0.0
                for i in range(N_STATE):
                    sc = atol + max(abs(y[i]), abs(y_new[i])) * rtol
                    a5 = 0.0
                    a3 = 0.0
                    for j in range(N_STAGES + 1):
                        a5 += K[j, i] * E5[j]
                        a3 += K[j, i] * E3[j]
                    a5 /= sc
                    a3 /= sc
                    e5 += a5 * a5
                    e3 += a3 * a3
                if e5 == 0.0 and e3 == 0.0:
                    err = 0.0
                else:
                    err = h_abs * e5 / math.sqrt((e5 + E3_WEIGHT * e3) * N_STATE)
                if err < 1.0:
                    if err == 0.0:
                        factor = MAX_FACTOR
                    else:
                        factor = min(MAX_FACTOR, SAFETY * err**ERROR_EXPONENT)
                    if rejected:
                        factor = min(1.0, factor)
                    h_abs *= factor
                    break
                h_abs *= max(MIN_FACTOR, SAFETY * err**ERROR_EXPONENT)
                rejected = True
            # --- continuous extension of the accepted step (Dop853DenseOutput)
            _stages(N_STAGES + 1, N_STAGES_EXTENDED, t, y, h, K, tmp, A, C, p, b, w, square)
            n_rhs += N_STAGES_EXTENDED - N_STAGES - 1
            if n + 1 >= cap:
                return ts[:1], ys[:1], F[:0], -2
            for i in range(N_STATE):
                dy = y_new[i] - y[i]
                F[n, 0, i] = dy
                F[n, 1, i] = h * K[0, i] - dy
                F[n, 2, i] = 2.0 * dy - h * (K[N_STAGES, i] + K[0, i])
                for r in range(4):
                    acc = 0.0
                    for j in range(N_STAGES_EXTENDED):
                        acc += D[r, j] * K[j, i]
                    F[n, 3 + r, i] = h * acc
            n += 1
            t = t_new
            for i in range(N_STATE):
                y[i] = y_new[i]
                K[0, i] = K[N_STAGES, i]  # FSAL: f(t_new, y_new)
            ts[n] = t
            for i in range(N_STATE):
                ys[n, i] = y[i]
    return ts[: n + 1].copy(), ys[: n + 1].copy(), F[:n].copy(), n_rhs


@njit(cache=True)
def _evaluate(ts, ys, F, t_query):
    """States (4, m) at the times ``t_query`` (any order) on the continuous extension.

    The step of a time is found as scipy's ``OdeSolution`` finds it (a node time belongs to
    the step that starts there; times outside [ts[0], ts[-1]] to the first or last step),
    and evaluated as ``Dop853DenseOutput._call_impl`` does.
    """
    n_seg = ts.size - 1
    out = np.empty((N_STATE, t_query.size))
    for q in range(t_query.size):
        tq = t_query[q]
        # the last node <= tq (bisection; numba's searchsorted is slow to compile)
        lo, hi = 0, n_seg
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if ts[mid] <= tq:
                lo = mid
            else:
                hi = mid
        k = lo
        h = ts[k + 1] - ts[k]
        x = (tq - ts[k]) / h
        for i in range(N_STATE):
            acc = 0.0
            for r in range(INTERPOLATOR_POWER):
                acc += F[k, INTERPOLATOR_POWER - 1 - r, i]
                if r % 2 == 0:
                    acc *= x
                else:
                    acc *= 1.0 - x
            out[i, q] = acc + ys[k, i]
    return out


class StanceSolution:
    """Dense DOP853 solution of one stance: ``sol(t)`` gives (4,) for a scalar, (4, m) for an array.

    Attributes
    ----------
    ts : numpy.ndarray, shape (n + 1,)
        Node times (s), ascending.
    ys : numpy.ndarray, shape (n + 1, 4)
        States at the nodes (m, m/s).
    n_rhs : int
        Right-hand-side evaluations the integration took.
    """

    def __init__(self, ts, ys, coefficients, n_rhs):
        self.ts, self.ys, self._coefficients, self.n_rhs = ts, ys, coefficients, int(n_rhs)

    def __call__(self, t):
        t = np.asarray(t, dtype=float)
        out = _evaluate(self.ts, self.ys, self._coefficients, np.ascontiguousarray(t.reshape(-1)))
        return out[:, 0] if t.ndim == 0 else out


def stance_dop853(t_nodes, y0, /, *, rtol: float, atol: float, args) -> StanceSolution:
    """Integrate one stance (compiled DOP853 on :func:`vprun.synthetic.dynamics._stance_rhs`).

    Parameters
    ----------
    t_nodes : array_like, shape (k + 1,)
        Start of the stance, the times where the right-hand side is not smooth, end of the
        stance (s), increasing: each of the k segments is integrated on its own.
    y0 : array_like, shape (4,)
        (x, z, vx, vz) at ``t_nodes[0]`` (m, m/s).
    rtol, atol : float
        Tolerances of scipy's DOP853 error norm.
    args : tuple
        ``(p, b, w, square)`` of the right-hand side.
    """
    t_nodes = np.array(t_nodes, dtype=np.float64)
    y0 = np.array(y0, dtype=np.float64)
    capacity = _FIRST_CAPACITY
    while True:
        ts, ys, coefficients, n_rhs = _integrate(
            t_nodes, y0, float(rtol), float(atol), *args, capacity, *_COEFFICIENTS
        )
        if n_rhs != -2:
            break
        capacity *= 2  # more steps than room for them: again with twice the room
    if n_rhs < 0:  # pragma: no cover - smooth problem
        raise RuntimeError("stance integration failed: step size below scipy's minimum")
    return StanceSolution(ts, ys, coefficients, n_rhs)


def compile_kernels() -> None:
    """Compile (or load from numba's cache) the integrator and its evaluator on a short stance.

    Worker processes forked afterwards inherit the compiled code instead of compiling it again.
    """
    stance = StanceSpec(
        t_td=0.0,
        duration=0.01,
        amplitude_n=1000.0,
        skew=0.0,
        cop_x_td=0.0,
        cop_travel=0.0,
        cop_y=0.0,
        cop_z=0.0,
        vp_x=0.0,
        vp_z=-0.3,
        impact_n=0.0,
        impact_s=0.01,
        impact_angle=0.0,
        impact_swing=0.0,
        scatter=(0.01,),
        mass_kg=70.0,
    )
    simulate_stance([0.0, 1.0, 1.0, 0.0], stance=stance)(0.005)
