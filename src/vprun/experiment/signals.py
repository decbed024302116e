"""Zero-lag low-pass filtering and marker gap filling.

scipy's ``butter`` (second-order sections) and ``sosfiltfilt`` do the filtering;
``CubicSpline`` through all valid frames fills gaps (the usual gait-lab spline
fill: on smooth marker paths it is an order of magnitude more accurate than a
shape-preserving PCHIP over gaps of a few frames).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from vprun.experiment.errors import TrialUnusableError

__all__ = ["low_pass", "true_runs", "fill_gaps", "GapFill"]


@lru_cache(maxsize=32)
def _butter_sos(order: int, cutoff_hz: float, sampling_rate_hz: float) -> np.ndarray:
    # scipy.signal on first use (1 CPU-s to import): the analysis and figure jobs import this
    # module through the plausibility checks but filter nothing
    from scipy.signal import butter

    return butter(order, cutoff_hz, btype="low", fs=sampling_rate_hz, output="sos")


def low_pass(
    x, /, *, sampling_rate_hz: float, cutoff_hz: float, order: int, axis: int = -1
) -> np.ndarray:
    """Zero-lag Butterworth low-pass filter (forward-backward, ``sosfiltfilt``).

    Parameters
    ----------
    x : array_like
        Signal, any unit; must be finite.
    sampling_rate_hz : float
        Sampling rate (Hz).
    cutoff_hz : float
        Cut-off frequency of one pass (Hz), below the Nyquist frequency.
    order : int
        Order of one pass; the forward-backward filter has twice the order
        and zero phase lag.
    axis : int
        Time axis.

    Returns
    -------
    numpy.ndarray
        Filtered copy of ``x`` (same shape).
    """
    arr = np.asarray(x, dtype=float)
    if sampling_rate_hz <= 0:
        raise ValueError(f"sampling_rate_hz must be positive, got {sampling_rate_hz}")
    nyquist = sampling_rate_hz / 2.0
    if not 0 < cutoff_hz < nyquist:
        raise ValueError(f"cutoff_hz must lie in (0, {nyquist}) Hz (Nyquist), got {cutoff_hz}")
    if int(order) != order or order < 1:
        raise ValueError(f"order must be a positive integer, got {order}")
    if not np.all(np.isfinite(arr)):
        raise ValueError("low_pass needs a finite signal; fill gaps first")
    # a copy of the cached coefficients: sosfiltfilt needs a writable buffer
    sos = _butter_sos(int(order), float(cutoff_hz), float(sampling_rate_hz)).copy()
    from scipy.signal import sosfiltfilt

    return sosfiltfilt(sos, arr, axis=axis)


def true_runs(mask) -> list[tuple[int, int]]:
    """Runs of True in a 1-D boolean array as ``(start, stop)`` index pairs (stop exclusive)."""
    m = np.asarray(mask, dtype=bool)
    if m.ndim != 1:
        raise ValueError("true_runs needs a 1-D mask")
    padded = np.concatenate([[False], m, [False]])
    edges = np.flatnonzero(np.diff(padded.astype(np.int8)))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)]


@dataclass(frozen=True)
class GapFill:
    """Result of :func:`fill_gaps`: filled data and how many samples were filled."""

    data: np.ndarray
    n_filled: int
    longest_gap: int


def fill_gaps(x, /, *, max_gap: int, names=None) -> GapFill:
    """Fill NaN gaps along the last axis by cubic-spline interpolation.

    Parameters
    ----------
    x : array_like, shape (..., time)
        Signals with NaN gaps (e.g. markers (marker, axis, time), m).
    max_gap : int
        Longest gap (samples) that is filled. A longer gap, or a channel
        with fewer than two valid samples, makes the trial unusable.
        Gaps at the start or end are filled by extrapolating the end piece
        of the interpolant, under the same length limit.
    names : sequence of str, optional
        Name of each channel along the first axis, for the error message.

    Returns
    -------
    GapFill

    Raises
    ------
    TrialUnusableError
        Naming the channel, the first frame and the length of the gap.
    """
    arr = np.array(x, dtype=float)  # copy: inputs are never changed
    if arr.ndim < 1 or arr.shape[-1] < 2:
        raise ValueError("fill_gaps needs at least two samples along the last axis")
    if int(max_gap) != max_gap or max_gap < 0:
        raise ValueError(f"max_gap must be a non-negative integer, got {max_gap}")
    n_t = arr.shape[-1]
    t = np.arange(n_t, dtype=float)
    flat = arr.reshape(-1, n_t)
    lead = arr.shape[0] if arr.ndim > 1 else 1
    per_channel = flat.shape[0] // lead
    n_filled = 0
    longest = 0
    for k, row in enumerate(flat):
        bad = ~np.isfinite(row)
        if not bad.any():
            continue
        label = names[k // per_channel] if names is not None else f"channel {k}"
        runs = true_runs(bad)
        run_max = max(b - a for a, b in runs)
        longest = max(longest, run_max)
        if run_max > max_gap:
            a, b = next((a, b) for a, b in runs if b - a == run_max)
            raise TrialUnusableError(
                f"marker gap too long: {label} missing for {b - a} frames from frame {a} "
                f"(max_gap_frames = {max_gap})"
            )
        good = ~bad
        if good.sum() < 2:
            raise TrialUnusableError(f"marker gap too long: {label} has fewer than 2 valid frames")
        from scipy.interpolate import CubicSpline

        interp = CubicSpline(t[good], row[good], extrapolate=True)
        row[bad] = interp(t[bad])
        n_filled += int(bad.sum())
    return GapFill(data=flat.reshape(arr.shape), n_filled=n_filled, longest_gap=longest)
