"""Table columns that an issue named, written out here independently of vprun (which must match them).

One list per table, so that every test asserting a table's columns reads the same agreed list
instead of restating it.
"""

from __future__ import annotations

#: results/tables/table1_vp_statistics.csv (issue 3)
TABLE1_COLUMNS = [
    "variable",
    "unit",
    "step",
    "condition",
    "mean",
    "sd",
    "n",
    "p_value",
    "F",
    "eta2_g",
    "superscript",
]

#: results/exp/vp_per_subject.csv (issue 3; ``dataset`` holds the fit window, 100 or 90)
VP_PER_SUBJECT_COLUMNS = [
    "subject",
    "condition",
    "step",
    "dataset",
    "vp_x_m",
    "vp_z_m",
    "r2",
    "n_trials",
]

#: results/exp/excluded_trials.csv (issue 3)
EXCLUDED_TRIALS_COLUMNS = ["subject", "condition", "trial", "file", "reason"]
