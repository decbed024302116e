"""The verdict on the paper's recovery claim: ``results/tables/recovery_claims.csv``.

The paper claims that the VP controller brings the model back to its equilibrium after drops of
-10 to -40 cm within about 15 steps, and gives the numbers of step 1 at -10 cm (net vertical
impulse 1.36, braking 0.18, propulsion 0.12, trunk excursion 8.6 deg, speed drop 11.1 %). Per
scanned controller setting the table sets the two side by side:

* ``recovers_all_four``: every drop of the scan recovered (status ``recovered``) by step
  ``simulation.claims.within_steps`` (15);
* ``worst_recovery_step``: the slowest recovery step over the drops (-1 if one never recovers);
* ``step1_residual``: the largest relative error of the five step-1 numbers at -10 cm; a setting
  *fits* when it is at most ``simulation.claims.max_step1_residual``;
* ``max_drop_m``: the largest recoverable drop (:mod:`vprun.studies.controller`).

A setting satisfies the claim when it fits and recovers all four. :func:`claims_verdict` says
which do, or the trade-off (the Pareto front of residual vs worst recovery step) when none does.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from vprun.settings import ClaimsSettings
from vprun.studies.controller import REPRESENTATIVE_MEASURES, SETTING_KEYS, setting_name
from vprun.tslip.control import SPEED_REFERENCES

__all__ = ["CLAIMS_COLUMNS", "recovery_claims_table", "pareto_front", "claims_verdict"]

CLAIMS_COLUMNS = [
    "setting",
    "k_vp",
    "trunk_measure",
    "k_xdot_at_10cm",
    "k_xdot0_ratio_at_10cm",
    "speed_reference",
    "max_drop_m",
    "recovers_all_four",
    "worst_recovery_step",
    "step1_residual",
]


def recovery_claims_table(scan: xr.Dataset, claims: ClaimsSettings) -> pd.DataFrame:
    """One row per scanned setting (columns :data:`CLAIMS_COLUMNS`), sorted by name."""
    within = int(claims.within_steps)
    stacked = scan.stack(setting=list(SETTING_KEYS))
    rows = []
    for i in range(stacked.sizes["setting"]):
        e = stacked.isel(setting=i)
        s = {k: e[k].item() for k in SETTING_KEYS}
        rec = np.asarray(e["recovered_at_step"].values, dtype=int)
        status = [str(v) for v in e["recovery_status"].values]
        all_rec = all(st == "recovered" for st in status)
        rows.append(
            {
                "setting": setting_name(s),
                "k_vp": float(s["k_vp"]),
                "trunk_measure": str(s["trunk_measure"]),
                "k_xdot_at_10cm": float(s["k_xdot_at_10cm"]),
                "k_xdot0_ratio_at_10cm": float(s["k_xdot0_ratio_at_10cm"]),
                "speed_reference": str(s["speed_reference"]),
                "max_drop_m": round(float(e["max_drop_m"]), 6),
                "recovers_all_four": bool(all_rec and np.all((rec >= 0) & (rec <= within))),
                "worst_recovery_step": int(rec.max()) if all_rec else -1,
                "step1_residual": float(e["step1_residual"]),
            }
        )
    # one row per distinct setting: the representative with the paper's speed reference (fixed)
    # and the first trunk measure of REPRESENTATIVE_MEASURES where they do not act
    t = pd.DataFrame(rows, columns=CLAIMS_COLUMNS)
    t["_rank"] = [
        (SPEED_REFERENCES.index(r.speed_reference), REPRESENTATIVE_MEASURES.index(r.trunk_measure))
        for r in t.itertuples()
    ]
    t = t.sort_values(["setting", "_rank"]).drop_duplicates("setting").drop(columns="_rank")
    return t.reset_index(drop=True)


def pareto_front(table: pd.DataFrame) -> pd.DataFrame:
    """Settings not beaten in both step-1 residual and worst recovery step (all drops recovered)."""
    t = (
        table[table["worst_recovery_step"] >= 0]
        .drop_duplicates(subset=["worst_recovery_step", "step1_residual"])
        .sort_values(["step1_residual", "worst_recovery_step"])
    )
    front, best = [], np.inf
    for _, r in t.iterrows():
        if r["worst_recovery_step"] < best:
            front.append(r)
            best = r["worst_recovery_step"]
    return pd.DataFrame(front, columns=table.columns).reset_index(drop=True)


#: the verdict's numbers: counts, residuals and drops, setting names and lists of them
Verdict = dict[str, float | int | str | list[str]]


def claims_verdict(table: pd.DataFrame, claims: ClaimsSettings) -> Verdict:
    """Numbers of the verdict: the settings that satisfy both, else the best of each side."""
    fit_max = float(claims.max_step1_residual)
    fits = table["step1_residual"] <= fit_max
    both = table[fits & table["recovers_all_four"]]
    rec = table[table["recovers_all_four"]]
    out: Verdict = {
        "n_settings": int(len(table)),
        "max_step1_residual": fit_max,
        "within_steps": int(claims.within_steps),
        "n_fit": int(fits.sum()),
        "n_recover_all_four": int(table["recovers_all_four"].sum()),
        "n_both": int(len(both)),
        "settings_both": list(both["setting"]),
        "best_fit_setting": str(table.loc[table["step1_residual"].idxmin(), "setting"]),
        "best_fit_residual": float(table["step1_residual"].min()),
        "best_fit_worst_recovery_step": int(
            table.loc[table["step1_residual"].idxmin(), "worst_recovery_step"]
        ),
        "best_fit_max_drop_m": float(table.loc[table["step1_residual"].idxmin(), "max_drop_m"]),
    }
    if len(rec):
        j = rec["step1_residual"].idxmin()
        out.update(
            best_recovering_setting=str(rec.loc[j, "setting"]),
            best_recovering_residual=float(rec.loc[j, "step1_residual"]),
            best_recovering_worst_step=int(rec.loc[j, "worst_recovery_step"]),
        )
    out["largest_max_drop_m"] = float(table["max_drop_m"].max())
    out["largest_max_drop_setting"] = str(table.loc[table["max_drop_m"].idxmax(), "setting"])
    return out


def verdict_sentences(verdict: Verdict) -> str:
    """The verdict in two sentences with the numbers."""
    v = verdict
    w = v["within_steps"]
    if v["n_both"]:
        first = (
            f"{v['n_both']} of {v['n_settings']} scanned controller settings both fit the "
            f"paper's step-1 numbers at -10 cm within {100 * v['max_step1_residual']:.0f} % "
            f"and recover all four drops within {w} steps, e.g. {v['settings_both'][0]}."
        )
    else:
        first = (
            f"None of the {v['n_settings']} scanned controller settings both fits the paper's "
            f"step-1 numbers at -10 cm within {100 * v['max_step1_residual']:.0f} % and "
            f"recovers all four drops (-10 to -40 cm) within {w} steps: "
            f"{v['n_fit']} fit and {v['n_recover_all_four']} recover all four."
        )
    second = (
        f"The best fit ({v['best_fit_setting']}, residual {v['best_fit_residual']:.3f}) "
        f"recovers drops up to {v['best_fit_max_drop_m']:.2f} m"
    )
    if "best_recovering_setting" in v:
        second += (
            f", while the best-fitting setting that recovers all four "
            f"({v['best_recovering_setting']}, slowest recovery at step "
            f"{v['best_recovering_worst_step']}) misses the step-1 numbers by up to "
            f"{100 * v['best_recovering_residual']:.0f} %."
        )
    else:
        second += "; no scanned setting recovers all four drops."
    return first + " " + second


def render_claims_markdown(table: pd.DataFrame, verdict: Verdict) -> str:
    """``recovery_claims.md``: the verdict, the Pareto front and the whole table."""
    front = pareto_front(table)
    lines = [
        "# Recovery claim of the paper vs. the scanned controller settings",
        "",
        verdict_sentences(verdict),
        "",
        "## Trade-off: settings not beaten in both step-1 residual and slowest recovery",
        "",
        front.to_markdown(index=False) if len(front) else "(no setting recovers all drops)",
        "",
        "## All settings",
        "",
        table.to_markdown(index=False),
        "",
    ]
    return "\n".join(lines)


__all__ += ["verdict_sentences", "render_claims_markdown"]
