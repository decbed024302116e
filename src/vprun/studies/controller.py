"""Controller settings, their evaluation over the step-downs, and the largest recoverable drop.

A *setting* is a value for each of :data:`SETTING_KEYS` (the controller of a scan point); the
leg-gain settings are given by their -10 cm values and follow the appendix's schedule to -40 cm
(:data:`vprun.tslip.configure.LEG_GAIN_SCHEDULE`). The VP law held fixed is ``k_vp = 0``.

Largest recoverable drop (:func:`largest_recoverable_drop`): bisection of the drop height on
``[lowest_m, 0]`` (config ``simulation.max_drop``; -0.60 m) to ``resolution_m`` (1 cm), a drop
counting as recoverable when its recovery status is ``recovered`` within ``n_steps`` (100). The
bisection starts from the bracket the step-down drops of the scan already give (the deepest drop
that recovers with every shallower scan drop recovering, and the next one that does not). It
assumes one threshold; a setting whose recoverable drops are not one interval gets the lower
end of the first gap.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from vprun.settings import (
    ClaimsSettings,
    ControllerScheduleSettings,
    KvpScanSettings,
    MaxDropSettings,
    ModelSettings,
    StepdownSettings,
)

if TYPE_CHECKING:
    from vprun.tslip.gait import BaseGait
    from vprun.tslip.recovery import RecoveryMeasure

# The simulation (vprun.tslip: the engine, numba and scipy, about 1 CPU-s of imports) is imported
# by the functions that simulate: the settings, their labels and the claims' verdict
# (vprun.studies.claims, the study figures) need none of it.

__all__ = [
    "SETTING_KEYS",
    "PAPER_STEP1",
    "REPRESENTATIVE_MEASURES",
    "scan_settings",
    "setting_name",
    "run_gait",
    "largest_recoverable_drop",
    "SettingResult",
    "evaluate_setting",
    "evaluate_settings",
    "step1_residual",
]

#: the controller keys a study setting fixes (the dims of the scan datasets, in this order)
SETTING_KEYS = (
    "trunk_measure",
    "k_vp",
    "speed_reference",
    "k_xdot_at_10cm",
    "k_xdot0_ratio_at_10cm",
)

#: where a setting's trunk measure does not act (k_vp = 0), tables and attrs show it with the
#: first of these (the previous default first)
REPRESENTATIVE_MEASURES = (
    "apex_angle_change",
    "mean_angle_change",
    "mean_angle_last_step",
    "apex_angle",
)

#: the paper's numbers of step 1 at -10 cm (section 3.2): name -> (value, variable, transform)
PAPER_STEP1 = {
    "impulse_z_norm": 1.36,
    "impulse_brake_x_norm": 0.18,  # magnitude
    "impulse_prop_x_norm": 0.12,
    "trunk_excursion_deg": 8.6,
    "speed_drop_pct": 11.1,
}


#: a setting: a value for each of :data:`SETTING_KEYS` (floats, and str for the two readings)
Setting = Mapping[str, float | str]


def scan_settings(scan: KvpScanSettings) -> list[dict[str, float | str]]:
    """All settings of the k_vp scan (grid over :data:`SETTING_KEYS`)."""
    lists = {
        "trunk_measure": list(scan.trunk_measures),
        "k_vp": [float(v) for v in scan.k_vp],
        "speed_reference": list(scan.speed_references),
        "k_xdot_at_10cm": [float(v) for v in scan.k_xdot_at_10cm],
        "k_xdot0_ratio_at_10cm": [float(v) for v in scan.k_xdot0_ratio_at_10cm],
    }
    return [
        dict(zip(SETTING_KEYS, vals, strict=True))
        for vals in itertools.product(*(lists[k] for k in SETTING_KEYS))
    ]


def setting_name(s: Setting) -> str:
    """Label of a setting's gaits, e.g. ``apex_angle_change/k_vp=0.125/fixed/k_xdot=0.25/ratio=0.5``.

    Settings that give the same gaits get the same label: with ``k_vp = 0`` the trunk measure
    does not act (``vp_fixed``), with ratio 0 the speed reference does not (``no_speed_ref``).
    """
    ratio = float(s["k_xdot0_ratio_at_10cm"])
    measure = "vp_fixed" if float(s["k_vp"]) == 0 else s["trunk_measure"]
    speed = "no_speed_ref" if ratio == 0 else s["speed_reference"]
    return (
        f"{measure}/k_vp={float(s['k_vp']):g}/{speed}/"
        f"k_xdot={float(s['k_xdot_at_10cm']):g}/ratio={ratio:g}"
    )


def _effective_key(s: Setting) -> tuple:
    """Settings that give the same gaits share this key (no speed reference without k_xdot0,
    no trunk measure without k_vp)."""
    ratio = float(s["k_xdot0_ratio_at_10cm"])
    kvp = float(s["k_vp"])
    return (
        "*" if kvp == 0 else s["trunk_measure"],
        kvp,
        "*" if ratio == 0 else s["speed_reference"],
        float(s["k_xdot_at_10cm"]),
        ratio,
    )


def run_gait(
    base: BaseGait,
    model: ModelSettings,
    schedule: ControllerScheduleSettings | None,
    setting: Setting,
    dz: float,
    *,
    n_steps: int,
    n_samples: int = 0,
    **terrain: Any,
):
    """Simulate one gait of a setting over a terrain step ``dz`` (m).

    The controller is ``schedule`` with the setting's values (:func:`controller_schedule`);
    without a schedule the setting gives every value.
    """
    from vprun.tslip.configure import (
        controller_schedule,
        drop_controller,
        fall_limits,
        solver_settings,
    )
    from vprun.tslip.stepdown import simulate_stepdown

    ctrl = drop_controller(controller_schedule(schedule, **dict(setting)), dz)
    return simulate_stepdown(
        base,
        dz=dz,
        n_steps=n_steps,
        controller=ctrl,
        settings=solver_settings(model),
        limits=fall_limits(model),
        n_samples=n_samples,
        **terrain,
    )


def _measure(base, model, setting, dz, n_steps, tol) -> RecoveryMeasure:
    from vprun.tslip.recovery import recovery_measure

    run = run_gait(base, model, None, setting, dz, n_steps=n_steps)
    return recovery_measure(
        run, base.apex, tol=tol, l0=base.params.leg_length_m, g=base.params.gravity_m_per_s2
    )


def largest_recoverable_drop(
    base: BaseGait,
    model: ModelSettings,
    setting: Setting,
    *,
    max_drop: MaxDropSettings,
    recovery_tol: float,
    known: Mapping[float, bool] | None = None,
) -> tuple[float, int]:
    """Largest drop depth (m, >= 0) that recovers, by bisection; and the gaits it simulated.

    The setting gives the whole controller. ``known`` maps drop heights (m, < 0) already
    simulated over ``max_drop.n_steps`` steps to whether they recovered.
    """
    lowest, res = float(max_drop.lowest_m), float(max_drop.resolution_m)
    n_steps, tol = int(max_drop.n_steps), float(recovery_tol)
    cache = {float(k): bool(v) for k, v in (known or {}).items()}
    n_run = 0

    def ok(dz):
        nonlocal n_run
        if dz not in cache:
            cache[dz] = _measure(base, model, setting, dz, n_steps, tol).status == "recovered"
            n_run += 1
        return cache[dz]

    # bisection on the grid of multiples of the resolution (drops in whole centimetres)
    def on_grid(dz):
        return abs(dz / res - round(dz / res)) < 1e-9

    n_low = int(round(lowest / res))
    lo, hi = 0, None  # grid indices (<= 0): lo recovers, hi does not
    for dz in sorted((d for d in cache if d >= lowest and on_grid(d)), reverse=True):
        if cache[dz]:
            lo = int(round(dz / res))
        else:
            hi = int(round(dz / res))
            break
    if hi is None:
        if ok(round(n_low * res, 10)):
            return round(abs(n_low * res), 10), n_run
        hi = n_low
    while lo - hi > 1:
        mid = (lo + hi) // 2 if (lo + hi) % 2 == 0 else (lo + hi + 1) // 2
        if ok(round(mid * res, 10)):
            lo = mid
        else:
            hi = mid
    return round(abs(lo * res), 10), n_run


def step1_residual(values: Mapping[str, float]) -> float:
    """Largest relative error of the step-1 numbers against :data:`PAPER_STEP1` (NaN -> inf)."""
    errs = []
    for k, ref in PAPER_STEP1.items():
        v = (
            abs(float(values.get(k, math.nan)))
            if k == "impulse_brake_x_norm"
            else float(values.get(k, math.nan))
        )
        errs.append(abs(v - ref) / abs(ref) if math.isfinite(v) else math.inf)
    return float(max(errs))


@dataclass(frozen=True)
class SettingResult:
    """One setting evaluated: a recovery measure per drop, the largest recoverable drop, step 1
    at the claim's drop (``PAPER_STEP1`` quantities) and its residual."""

    setting: dict[str, float | str]
    measures: tuple[RecoveryMeasure, ...]
    max_drop_m: float
    step1: dict
    step1_residual: float
    n_gaits: int


def evaluate_setting(
    base: BaseGait,
    model: ModelSettings,
    setting: Setting,
    dzs: Sequence[float],
    *,
    stepdown: StepdownSettings,
    max_drop: MaxDropSettings,
    claims: ClaimsSettings,
) -> SettingResult:
    """Simulate the step-downs ``dzs`` (``stepdown.n_steps`` steps), find the largest
    recoverable drop and the step-1 quantities at ``claims.dz_m``. The setting gives the
    whole controller."""
    from vprun.tslip.quantities import step_quantities
    from vprun.tslip.recovery import recovery_measure

    n_steps = int(stepdown.n_steps)
    tol = float(stepdown.recovery_tol)
    claim_dz = float(claims.dz_m)
    measures, known, step1 = [], {}, {}
    for dz in dzs:
        run = run_gait(
            base,
            model,
            None,
            setting,
            dz,
            n_steps=n_steps,
            n_samples=int(model.n_normalised) if abs(dz - claim_dz) < 1e-9 else 0,
        )
        m = recovery_measure(
            run, base.apex, tol=tol, l0=base.params.leg_length_m, g=base.params.gravity_m_per_s2
        )
        measures.append(m)
        if n_steps == int(max_drop.n_steps):
            known[float(dz)] = m.status == "recovered"
        if abs(dz - claim_dz) < 1e-9:
            if len(run.steps) > 2 and run.steps[2].ok:
                q = step_quantities(run.steps[2], base.params)
                step1 = {k: float(q[k]) for k in PAPER_STEP1}
    if not step1:
        step1 = dict.fromkeys(PAPER_STEP1, math.nan)
    max_drop_m, n_more = largest_recoverable_drop(
        base, model, setting, max_drop=max_drop, recovery_tol=tol, known=known
    )
    return SettingResult(
        dict(setting), tuple(measures), max_drop_m, step1, step1_residual(step1), len(dzs) + n_more
    )


def evaluate_settings(
    base: BaseGait,
    model: ModelSettings,
    settings: Sequence[Setting],
    dzs: Sequence[float],
    *,
    stepdown: StepdownSettings,
    max_drop: MaxDropSettings,
    claims: ClaimsSettings,
    log=None,
) -> list[SettingResult]:
    """:func:`evaluate_setting` for many settings; settings with identical gaits are run once."""
    done: dict[tuple, SettingResult] = {}
    out = []
    for i, s in enumerate(settings):
        key = _effective_key(s)
        if key not in done:
            done[key] = evaluate_setting(
                base, model, s, dzs, stepdown=stepdown, max_drop=max_drop, claims=claims
            )
            if log is not None:
                log.info(
                    "setting %d/%d %s: max drop %.2f m, step-1 residual %.3f",
                    i + 1,
                    len(settings),
                    setting_name(s),
                    done[key].max_drop_m,
                    done[key].step1_residual,
                )
        r = done[key]
        out.append(
            SettingResult(dict(s), r.measures, r.max_drop_m, r.step1, r.step1_residual, r.n_gaits)
        )
    return out
