"""What the lab records of a synthetic trial: the plates' analog channels (forces, moments about
the transducer origin, free moment) and the markers of the stick figure."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vprun.io.c3d import plate_channels
from vprun.synthetic.dynamics import StanceSpec, stance_cop_x, stance_force
from vprun.synthetic.spec import (
    SubjectTruth,
    SyntheticSettings,
)
from vprun.synthetic.steps import TRIAL_STEPS, Steps
from vprun.synthetic.stick_figure import Contact, build_figure, zero_com_jitter

#: Plate transducer origin (m, plate frame): a few mm off centre, 40.5 mm below the surface.
PLATE_ORIGIN_M = (0.0012, -0.0008, -0.0405)


@dataclass
class PlateLoads:
    grf: np.ndarray
    foot_cop: np.ndarray
    plate_cop: np.ndarray
    free_moment: np.ndarray
    recorded: np.ndarray


def plate_loads(
    specs: dict[int, StanceSpec],
    ta: np.ndarray,
    state_a: np.ndarray,
    shift: float,
    plates,
    surface_z: np.ndarray,
    *,
    settings: SyntheticSettings,
    rng: np.random.Generator,
) -> PlateLoads:
    """GRF, CoPs, free moments and the recorded (noisy) channels of both plates at the analog samples."""
    n_analog = ta.size
    grf = np.zeros((2, 3, n_analog))
    foot_cop = np.full((2, 3, n_analog), np.nan)
    plate_cop = np.full((2, 3, n_analog), np.nan)
    free_moment = np.zeros((2, n_analog))
    signals = np.zeros((2, 6, n_analog))
    channel_sign = -1.0 if settings.grf_convention == "reaction" else 1.0
    for p_idx, k in enumerate((-1, 0)):
        spec = specs[k]
        inside = (ta >= spec.t_td) & (ta <= spec.t_to)
        fx, fz = stance_force(ta, state_a[0], state_a[1], stance=spec)
        grf[p_idx, 0], grf[p_idx, 2] = fx, fz
        s = np.clip((ta - spec.t_td) / spec.duration, 0, 1)
        tz_amp = rng.normal(0.0, 1.5)
        free_moment[p_idx] = np.where(
            inside, tz_amp * np.sin(2 * np.pi * s) * np.sin(np.pi * s), 0.0
        )
        cop_all = np.vstack(
            [
                stance_cop_x(ta, stance=spec) + shift,
                np.full(n_analog, spec.cop_y),
                np.full(n_analog, spec.cop_z),
            ]
        )
        # Channels: load applied at the foot's CoP (on the block for C0), zero off contact. plate_channels
        # gives the load on the plate; real exports store the reaction on the subject, its negative.
        signals[p_idx] = plate_channels(
            grf[p_idx], np.where(inside, cop_all, 0.0), free_moment[p_idx], plate=plates[p_idx]
        )
        foot_cop[p_idx][:, inside] = cop_all[:, inside]
        dz = surface_z[p_idx] - spec.cop_z
        with np.errstate(divide="ignore", invalid="ignore"):
            rep = cop_all + dz * np.vstack([fx / fz, np.zeros(n_analog), np.ones(n_analog)])
        plate_cop[p_idx][:, inside & (fz > 0)] = rep[:, inside & (fz > 0)]
    noise_scale = np.array([settings.plate_noise_n] * 3 + [settings.plate_moment_noise_nm] * 3)
    # The noise belongs to the plate's reading: the two conventions store exact negatives of each other.
    recorded = channel_sign * (
        signals + rng.normal(0.0, 1.0, signals.shape) * noise_scale[None, :, None]
    )
    return PlateLoads(
        grf=grf, foot_cop=foot_cop, plate_cop=plate_cop, free_moment=free_moment, recorded=recorded
    )


def trial_markers(
    steps: Steps,
    subject: SubjectTruth,
    com: np.ndarray,
    tp: np.ndarray,
    shift: float,
    *,
    settings: SyntheticSettings,
    rng: np.random.Generator,
) -> np.ndarray:
    """The 12 contract markers (12, 3, n_frames), m: the stick figure around the CoM, feet on the contacts."""
    specs, side, t_w0, h = steps.specs, steps.side, steps.t_w0, subject.height_m
    period = specs[0].t_td - specs[-1].t_td
    step_len = specs[0].cop_x_td - specs[-1].cop_x_td
    ankle_back = 0.02 * h
    ankle_h = 0.039 * h
    contacts = []
    for k in TRIAL_STEPS:
        sp = specs[k]
        contacts.append(
            Contact(
                side[k],
                sp.t_td,
                sp.t_to,
                (sp.cop_x_td + shift - ankle_back, sp.cop_y, sp.cop_z + ankle_h),
            )
        )
    for k, direction in ((-2, -1), (-1, -1), (0, 1), (1, 1)):
        sp = specs[k]
        dt = 2 * period * direction
        contacts.append(
            Contact(
                side[k],
                sp.t_td + dt,
                sp.t_to + dt,
                (
                    sp.cop_x_td + shift - ankle_back + 2 * step_len * direction,
                    sp.cop_y,
                    sp.cop_z + ankle_h,
                ),
            )
        )
    phase = 2 * np.pi * (tp - specs[0].t_td) / period
    gamma = subject.trunk_lean_rad + np.deg2rad(1.5) * np.cos(phase)
    markers = build_figure(
        com,
        gamma,
        tp - t_w0,
        [Contact(c.side, c.t_on - t_w0, c.t_off - t_w0, c.ankle) for c in contacts],
        height_m=h,
    )
    if settings.marker_noise_m > 0:
        markers = markers + zero_com_jitter(rng.normal(0.0, settings.marker_noise_m, markers.shape))
    return markers
