"""Errors of the experimental analysis."""

from __future__ import annotations

__all__ = ["TrialUnusableError", "DegenerateLinesError"]


class TrialUnusableError(ValueError):
    """A trial cannot be analysed; ``reason`` says why (written to excluded_trials.csv)."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


class DegenerateLinesError(ValueError):
    """The force lines do not define a unique virtual point (too few, parallel, or zero)."""
