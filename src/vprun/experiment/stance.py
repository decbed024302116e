"""Stance detection on one force plate and sanity checks of the plate channels."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vprun.experiment.errors import TrialUnusableError
from vprun.experiment.signals import true_runs

__all__ = ["Stance", "stance_phase", "check_live_channel", "check_plate_channels"]


@dataclass(frozen=True)
class Stance:
    """Stance on a plate as analog sample indices ``start`` (touch-down) .. ``stop`` (take-off), inclusive."""

    start: int
    stop: int

    @property
    def n_samples(self) -> int:
        return self.stop - self.start + 1


def stance_phase(
    fz,
    /,
    *,
    threshold_n: float,
    sampling_rate_hz: float,
    min_contact_s: float,
    plate: int | str = "?",
) -> Stance:
    """The longest run of samples with vertical GRF above a threshold (docs/data-contract.md §6).

    Parameters
    ----------
    fz : array_like, shape (n,)
        Vertical GRF on the subject (N), raw (unfiltered, so that filter
        ringing at the sharp touch-down cannot split or extend the run).
    threshold_n : float
        Threshold (N).
    sampling_rate_hz : float
        Analog rate (Hz).
    min_contact_s : float
        Runs at least this long count as contacts; a second such run on the
        same plate means two contacts on one plate and the trial is unusable.
    plate : int or str
        Plate number for the messages.

    Returns
    -------
    Stance

    Raises
    ------
    TrialUnusableError
        No contact on the plate, or more than one contact on it.
    """
    f = np.asarray(fz, dtype=float)
    if f.ndim != 1 or f.size == 0:
        raise ValueError("fz must be a non-empty 1-D array")
    if threshold_n <= 0 or sampling_rate_hz <= 0 or min_contact_s < 0:
        raise ValueError("threshold_n and sampling_rate_hz must be positive, min_contact_s >= 0")
    runs = true_runs(np.nan_to_num(f, nan=-np.inf) > threshold_n)
    min_len = max(2, int(round(min_contact_s * sampling_rate_hz)))
    contacts = [r for r in runs if r[1] - r[0] >= min_len]
    if not contacts:
        raise TrialUnusableError(
            f"no contact on plate {plate} (vertical GRF never above {threshold_n:g} N "
            f"for {min_contact_s * 1000:g} ms)"
        )
    if len(contacts) > 1:
        raise TrialUnusableError(
            f"{len(contacts)} separate contacts on plate {plate} (both feet on one plate)"
        )
    a, b = contacts[0]
    return Stance(start=a, stop=b - 1)


def check_live_channel(channel, /, *, name: str, plate: int | str = "?") -> None:
    """Reject a force channel whose finite samples never change: it carries no signal.

    Parameters
    ----------
    channel : array_like (n,)
        One force channel (N), in either sign convention.
    name : str
        Channel name for the message (``Fx``, ``Fy``, ``Fz``).
    plate : int or str
        Plate number for the message.

    Raises
    ------
    TrialUnusableError
        ``check="dead_channel"``: "plate k Fz is constant (0 N): dead channel".
    """
    ch = np.asarray(channel, dtype=float)
    if ch.size and np.all(np.isfinite(ch)) and np.ptp(ch) == 0.0:
        raise TrialUnusableError(
            f"plate {plate} {name} is constant ({abs(ch[0]):g} N): dead channel",
            check="dead_channel",
        )


def check_plate_channels(grf, /, *, saturation_run: int, plate: int | str = "?") -> None:
    """Reject dead (constant) or saturated force channels of one plate.

    Parameters
    ----------
    grf : array_like, shape (3, n)
        Raw GRF on the subject (N), lab frame.
    saturation_run : int
        A run of at least this many consecutive, identical samples at a
        channel's extreme (non-zero) value counts as amplifier saturation
        (clipping). Measured signals with noise never repeat exactly.
    plate : int or str
        Plate number for the messages.

    Raises
    ------
    TrialUnusableError
        A constant Fx, Fy or Fz channel (a channel that carries no signal),
        a non-finite sample in any force channel, or a clipped channel. The
        moment channels are checked by
        :func:`vprun.experiment.plausibility.check_moment_channels`.
    """
    g = np.asarray(grf, dtype=float)
    if g.ndim != 2 or g.shape[0] != 3:
        raise ValueError("grf must have shape (3, n)")
    if saturation_run < 2:
        raise ValueError("saturation_run must be at least 2")
    for k, name in enumerate(("Fx", "Fy", "Fz")):
        if not np.all(np.isfinite(g[k])):
            raise TrialUnusableError(f"plate {plate} {name} has non-finite samples")
    for k, name in enumerate(("Fx", "Fy", "Fz")):
        ch = g[k]
        check_live_channel(ch, name=name, plate=plate)
        for extreme in (ch.max(), ch.min()):
            if extreme == 0.0:
                continue
            runs = true_runs(ch == extreme)
            longest = max(b - a for a, b in runs)
            if longest >= saturation_run:
                raise TrialUnusableError(
                    f"plate {plate} {name} saturated: {longest} consecutive samples at {extreme:g} N",
                    check="saturation_run_samples",
                )
