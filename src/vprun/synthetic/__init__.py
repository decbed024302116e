"""Embedded synthetic dataset: physically consistent running trials in the data-contract layout (docs/data-contract.md).

See :mod:`vprun.synthetic.generate` (trials and dataset folder), which draws on
:mod:`vprun.synthetic.steps` (the CoM through the four contacts),
:mod:`vprun.synthetic.recording` (plate channels and markers) and
:mod:`vprun.synthetic.truths` (the contract's quantities on the noise-free samples);
:mod:`vprun.synthetic.dynamics` (CoM dynamics, VP force law, scatter shaping),
:mod:`vprun.synthetic.stick_figure` (marker figure) and :mod:`vprun.synthetic.spec`
(settings, scales, subject truths).
"""

from vprun.synthetic.generate import SyntheticTrial, generate_dataset, generate_trial
from vprun.synthetic.spec import SCALES, SubjectTruth, SyntheticSettings, draw_subjects, trial_list

__all__ = [
    "SCALES",
    "SubjectTruth",
    "SyntheticSettings",
    "SyntheticTrial",
    "draw_subjects",
    "generate_dataset",
    "generate_trial",
    "trial_list",
]
