"""The virtual point (VP) by least squares: the one estimator every part of vprun uses.

The experiment (GRF lines of a measured stance), the synthetic generator (the VP its analysis
will find) and the TSLIP model (the VP of a simulated stance) all call
:func:`vp_least_squares`, with one array layout: one row per line, columns (x, z);
:func:`vp_least_squares_batch` is the same estimator over a stack of line sets (one call for
all steps of a simulated gait), with the same numerical result.
It lives at the top of the package because the experimental and the simulation halves never
import each other.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "DegenerateLinesError",
    "unit_directions",
    "vp_least_squares",
    "vp_least_squares_batch",
]


class DegenerateLinesError(ValueError):
    """The force lines do not define a unique virtual point (too few, parallel, or zero)."""


#: Smallest eigenvalue of sum_j (I - u_j u_j^T), relative to the number of lines,
#: below which the lines count as parallel (a spread of directions of ~0.1 deg).
_MIN_RELATIVE_EIGENVALUE = 1e-6


def unit_directions(directions: np.ndarray) -> np.ndarray:
    """Unit vectors (n, 2) of line directions (n, 2); zero or non-finite ones are an error."""
    norm = np.linalg.norm(directions, axis=1)
    if np.any(~np.isfinite(norm)) or np.any(norm == 0):
        raise DegenerateLinesError("force lines need finite, non-zero directions")
    return directions / norm[:, None]


def vp_least_squares(points, directions, /) -> np.ndarray:
    """Point minimising the sum of squared perpendicular distances to 2-D lines.

    Line j passes through ``points[j]`` with direction ``directions[j]``. With
    unit directions u_j and projectors P_j = I - u_j u_j^T the minimiser v
    solves (sum_j P_j) v = sum_j P_j p_j (a 2 x 2 system; solved directly
    because scipy/numpy ``lstsq`` would minimise a different, algebraic
    residual unless the lines are written in this projector form anyway).

    Parameters
    ----------
    points : array_like, shape (n, 2)
        A point on each line (m), e.g. CoP relative to the CoM, (x, z).
    directions : array_like, shape (n, 2)
        Direction of each line, any length (e.g. GRF (Fx, Fz) in N).

    Returns
    -------
    numpy.ndarray, shape (2,)
        The VP (x, z), same frame and unit as ``points``.

    Raises
    ------
    DegenerateLinesError
        Fewer than two lines, non-finite input, zero directions, or lines
        (nearly) parallel so that no unique point exists.
    """
    p = np.asarray(points, dtype=float)
    d = np.asarray(directions, dtype=float)
    if p.ndim != 2 or p.shape[1] != 2 or d.shape != p.shape:
        raise ValueError(
            f"points and directions must both have shape (n, 2), got {p.shape} and {d.shape}"
        )
    if p.shape[0] < 2:
        raise DegenerateLinesError(f"a virtual point needs at least 2 lines, got {p.shape[0]}")
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(d))):
        raise DegenerateLinesError("force lines contain non-finite values")
    u = unit_directions(d)
    # Centre the points first: same solution, better conditioning far from the origin.
    centre = p.mean(axis=0)
    q = p - centre
    proj = np.eye(2)[None, :, :] - u[:, :, None] * u[:, None, :]
    a = proj.sum(axis=0)
    b = np.einsum("nij,nj->i", proj, q)
    eig = np.linalg.eigvalsh(a)
    if eig[0] < _MIN_RELATIVE_EIGENVALUE * p.shape[0]:
        raise DegenerateLinesError(
            "force lines are (nearly) parallel: no unique virtual point "
            f"(smallest eigenvalue {eig[0]:.3g} for {p.shape[0]} lines)"
        )
    return np.linalg.solve(a, b) + centre


def vp_least_squares_batch(points, directions, /) -> np.ndarray:
    """:func:`vp_least_squares` of a stack of line sets, in one vectorised call.

    Item ``k`` is the line set ``points[k]``, ``directions[k]`` (all items with the same number
    of lines). Each item goes through the same operations as :func:`vp_least_squares`, in the
    same order (the reductions run over the line axis of each item), so the result equals the
    item-by-item one; ``tests/test_exp_virtual_point.py`` checks that.

    Parameters
    ----------
    points : array_like, shape (k, n, 2)
        A point on each line of each item (m), (x, z).
    directions : array_like, shape (k, n, 2)
        Direction of each line, any length.

    Returns
    -------
    numpy.ndarray, shape (k, 2)
        The VP (x, z) of each item, same frame and unit as ``points``.

    Raises
    ------
    DegenerateLinesError
        As :func:`vp_least_squares`, for the first item whose lines are degenerate (the message
        names the item).
    """
    p = np.asarray(points, dtype=float)
    d = np.asarray(directions, dtype=float)
    if p.ndim != 3 or p.shape[2] != 2 or d.shape != p.shape:
        raise ValueError(
            f"points and directions must both have shape (k, n, 2), got {p.shape} and {d.shape}"
        )
    n = p.shape[1]
    if p.shape[0] == 0:
        return np.empty((0, 2))
    if n < 2:
        raise DegenerateLinesError(f"a virtual point needs at least 2 lines, got {n}")
    finite = np.all(np.isfinite(p), axis=(1, 2)) & np.all(np.isfinite(d), axis=(1, 2))
    if not finite.all():
        k = int(np.argmin(finite))
        raise DegenerateLinesError(f"force lines contain non-finite values (item {k})")
    # line axis first: every sum over the lines is then one sequential pass over contiguous
    # rows, in the order vp_least_squares sums them (numpy adds rows of an axis-0 reduction one
    # after the other), so the results are the same bits, at a fraction of the cost
    p = np.ascontiguousarray(p.transpose(1, 0, 2))
    d = np.ascontiguousarray(d.transpose(1, 0, 2))
    sq = d * d
    norm = np.sqrt(sq[..., 0] + sq[..., 1])  # numpy.linalg.norm(d, axis=1) of one item
    if np.any(norm == 0):
        k = int(np.argmax(np.any(norm == 0, axis=0)))
        raise DegenerateLinesError(f"force lines need finite, non-zero directions (item {k})")
    u = d / norm[..., None]
    centre = p.sum(axis=0) / n  # numpy's mean: the sum, divided by the count
    q = p - centre[None]
    ux, uz = u[..., 0], u[..., 1]
    proj = np.empty((n, p.shape[1], 2, 2))  # I - u u^T
    proj[..., 0, 0] = 1.0 - ux * ux
    proj[..., 0, 1] = 0.0 - ux * uz
    proj[..., 1, 0] = 0.0 - uz * ux
    proj[..., 1, 1] = 1.0 - uz * uz
    a = proj.sum(axis=0)
    # b = sum_n P_n q_n, summed as einsum("nij,nj->i") of vp_least_squares does (each line's
    # two products added, then the lines in order)
    b = (proj[..., 0] * q[..., None, 0] + proj[..., 1] * q[..., None, 1]).sum(axis=0)
    eig = np.linalg.eigvalsh(a)
    bad = eig[:, 0] < _MIN_RELATIVE_EIGENVALUE * n
    if bad.any():
        k = int(np.argmax(bad))
        raise DegenerateLinesError(
            "force lines are (nearly) parallel: no unique virtual point "
            f"(item {k}: smallest eigenvalue {eig[k, 0]:.3g} for {n} lines)"
        )
    return np.linalg.solve(a, b[:, :, None])[:, :, 0] + centre
