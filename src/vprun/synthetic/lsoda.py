"""A lean dense LSODA solver: what ``solve_ivp(..., method="LSODA", dense_output=True)`` returns.

:func:`lsoda_dense` makes the same calls into scipy's LSODA as
:func:`scipy.integrate.solve_ivp` (one step per call, not past the end) and
builds the same step interpolants, without solve_ivp's per-step Python layers
and building an interpolant only where the solution is evaluated; a compiled
right-hand side is called without a Python wrapper. The synthetic runner's
stance integration (:func:`vprun.synthetic.dynamics.simulate_stance`) uses it;
tests check that the solution equals solve_ivp's bit for bit.

It relies on scipy's private LSODA interface (``scipy.integrate._odepack``,
``scipy.integrate._ivp``), kept here in one place.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.integrate._ivp import common as _ivp_common
from scipy.integrate._ivp.lsoda import LsodaDenseOutput as _LsodaDenseOutput
from scipy.integrate._odepack import lsoda as _lsoda_step

_OdeSolution = _ivp_common.OdeSolution

__all__ = ["lsoda_dense"]


class _LazyInterpolants(Sequence):
    """The LSODA step interpolants of :func:`lsoda_dense`, built when first evaluated.

    Item ``i`` is the ``scipy.integrate._ivp.lsoda.LsodaDenseOutput`` that solve_ivp builds for
    step ``i`` (the same Nordsieck array, rescaled the same way); most steps are never evaluated.
    """

    def __init__(self, n: int):
        self._n = n
        self._steps = []  # (t_old, t, h, h_last, order, next_order, Nordsieck entries)
        self._built = {}

    def append(self, step) -> None:
        self._steps.append(step)

    def pop(self) -> None:
        self._steps.pop()

    def __len__(self) -> int:
        return len(self._steps)

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self[k] for k in range(*i.indices(len(self)))]
        i = range(len(self))[i]
        out = self._built.get(i)
        if out is None:
            t_old, t, h, h_last, order, next_order, entries = self._steps[i]
            yh = np.reshape(entries, (self._n, order + 1), order="F").copy()
            if next_order < order:
                # the last column is not updated when the order decreases: rescale it to h
                yh[:, -1] *= (h / h_last) ** order
            out = self._built[i] = _LsodaDenseOutput(t_old, t, h, order, yh)
        return out

    def evaluate(self, i: int, t: np.ndarray) -> np.ndarray:
        """Interpolant ``i`` at the times ``t`` (1-D): ``LsodaDenseOutput._call_impl``, operation by operation."""
        out = self[i]
        return np.dot(out.yh, ((t - out.t) / out.h) ** out.p[:, None])


class _LsodaSolution(_OdeSolution):
    """``scipy.integrate.OdeSolution`` of LSODA steps, evaluated group by group as scipy does.

    scipy's ``__call__`` groups the sorted times by step with one Python iteration per time;
    this one finds the groups with numpy and then does, per group, scipy's arithmetic on the
    same interpolant, so the values are the same bits.
    """

    def __call__(self, t):
        t = np.asarray(t)
        if t.ndim == 0:
            return self._call_single(t)
        order = np.argsort(t)
        reverse = np.empty_like(order)
        reverse[order] = np.arange(order.shape[0])
        t_sorted = t[order]
        segments = np.searchsorted(self.ts_sorted, t_sorted, side=self.side)
        segments -= 1
        segments[segments < 0] = 0
        segments[segments > self.n_segments - 1] = self.n_segments - 1
        starts = np.flatnonzero(np.r_[True, segments[1:] != segments[:-1]]).tolist()
        ends = [*starts[1:], segments.size]
        evaluate = self.interpolants.evaluate
        segs = segments.tolist()
        ys = [evaluate(segs[a], t_sorted[a:b]) for a, b in zip(starts, ends, strict=True)]
        return np.hstack(ys)[:, reverse]


def lsoda_dense(fun, t0: float, t1: float, y0, *, rtol: float, atol: float, args=()):
    """Dense LSODA solution on [t0, t1]: what ``solve_ivp(..., method="LSODA", dense_output=True)`` returns.

    The same calls into scipy's LSODA (one step per call, not past ``t1``) and the same step
    interpolants, without solve_ivp's per-step Python layers and building an interpolant only
    where the solution is evaluated; ``fun(t, y, *args)`` goes to LSODA as it is (a compiled
    function is called without a Python wrapper). Tests check that the solution equals
    solve_ivp's bit for bit.

    Returns
    -------
    scipy OdeSolution
    """
    t0, t1 = float(t0), float(t1)
    y = np.asarray(y0, dtype=float).copy()
    n = y.size
    rtol, atol = _ivp_common.validate_tol(rtol, atol, n)
    # as scipy.integrate._ode.lsoda.reset for jt = 2 (no Jacobian, full): orders 12 and 5,
    # at most 500 steps a call, first and largest step chosen by LSODA
    rwork = np.zeros(max(20 + (12 + 4) * n, 22 + (5 + 4) * n + n * n))
    iwork = np.zeros(20 + n, dtype=np.int32)
    iwork[5], iwork[7], iwork[8] = 500, 12, 5
    rwork[0] = t1  # itask 5: never step past t1
    state_doubles = np.zeros(240)
    state_ints = np.zeros(48, dtype=np.int32)
    ts, interpolants = [t0], _LazyInterpolants(n)
    t, istate = t0, 1
    while True:
        y, t_new, istate = _lsoda_step(
            fun, y, t, t1, rtol, atol, 5, istate, rwork, iwork,
            _no_jacobian, 2, args, 1, (), state_doubles, state_ints,
        )  # fmt: skip
        if istate < 0:
            raise RuntimeError(f"stance integration failed: LSODA istate {istate}")
        istate = 2
        t_old, t = t, t_new
        # what LSODA._dense_output_impl reads: order and step of the last step, the Nordsieck array
        order = iwork[13]
        interpolants.append(
            (
                t_old,
                t,
                rwork[11],
                rwork[10],
                order,
                iwork[14],
                rwork[20 : 20 + (order + 1) * n].copy(),
            )
        )
        if len(ts) > 1 and ts[-1] == t:
            interpolants.pop()
        else:
            ts.append(t)
        if t - t1 >= 0:
            return _LsodaSolution(np.array(ts), interpolants, alt_segment=True)


def _no_jacobian():  # pragma: no cover - LSODA computes the Jacobian by differences (jt = 2)
    return None
