"""Experimental half: preprocessing and per-stance analysis of running trials.

Modules
-------
signals
    Zero-lag Butterworth low-pass filtering and marker gap filling.
stance
    Stance detection on a force plate and plate-channel sanity checks.
kinematics
    Winter (2009) segment-method CoM, trunk angle, stance-leg length.
virtual_point
    Least-squares virtual point, GRF angles, R^2.
impulses
    Braking and propulsion impulses.
trial
    Preprocessing of one trial (reader dataset -> stance series).
stance_analysis
    Per-stance VP of the 100 % / 90 % fit windows, impulses, timing.
subject
    Per-subject preprocessing (NetCDF) and per-stance / per-condition analysis.
aggregate
    Joining subjects: tidy tables, trial counts, mean GRF curves.
plausibility
    Plausibility checks of one trial (sign, units, direction, plates, gait, filter limits).
plots
    The experiment figures.
errors
    ``TrialUnusableError`` (a recorded exclusion), ``DegenerateLinesError``.

All functions work in SI units in the lab frame of the data contract (docs/data-contract.md)
(X forward, Y left, Z up); paper units appear only in tables and figures.
"""

from vprun.experiment.errors import TrialUnusableError

__all__ = ["TrialUnusableError", "open_preprocessed"]


def __getattr__(name: str):
    # open_preprocessed on first use: vprun.experiment.subject imports scipy (1.4 CPU-s), which
    # jobs that only join tables (e.g. Table 1's) do not need
    if name == "open_preprocessed":
        from vprun.experiment.subject import open_preprocessed

        return open_preprocessed
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
