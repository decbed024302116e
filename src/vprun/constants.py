"""Domain constants of the data contract (docs/data-contract.md), in one place.

Everything that states a condition name, a landmark label, the plate-to-step
map, the contract rates or g imports it from here instead of restating it.
"""

from __future__ import annotations

from types import MappingProxyType

__all__ = [
    "ANALOG_RATE_HZ",
    "CONDITIONS",
    "DROP_CONDITIONS",
    "FIT_WINDOWS",
    "GRAVITY_M_PER_S2",
    "LANDMARK_LABELS",
    "LOWERED_PLATE2_Z_M",
    "PLATE2_LOWERED_CONDITIONS",
    "PLATE_STEP",
    "POINT_RATE_HZ",
    "VP_CONDITIONS",
]

#: The four conditions of the experiment (docs/data-contract.md, "Dataset folder"):
#: V0 level, V10 visible 10 cm drop, C0 camouflaged level (block on the lowered plate),
#: C10 camouflaged 10 cm drop. The order is the one tables use.
CONDITIONS: tuple[str, ...] = ("V0", "V10", "C0", "C10")

#: Conditions for which a virtual point is estimated. C0 has none: the block under the
#: camouflage sheet makes the CoP that plate 2 reports not the foot's CoP.
VP_CONDITIONS: tuple[str, ...] = ("V0", "V10", "C10")

#: The two fit windows of the per-stance VP fit, as the percent of stance kept: 100 (all of
#: stance) and 90 (the first ``analysis.drop_fraction`` of stance dropped). The paper calls them
#: the "100 % dataset" and the "90 % dataset"; the ``dataset`` column of the VP tables holds them.
FIT_WINDOWS: tuple[int, ...] = (100, 90)

#: The twelve contract landmark labels, in contract order (docs/data-contract.md, "Landmarks").
LANDMARK_LABELS: tuple[str, ...] = (
    "R_TOE5",
    "L_TOE5",
    "R_LMAL",
    "L_LMAL",
    "R_LFE",
    "L_LFE",
    "R_GTR",
    "L_GTR",
    "R_ACR",
    "L_ACR",
    "L5",
    "C7",
)

#: Contract plate number (1-based) -> step index: plate 1 carries step -1, plate 2 step 0.
PLATE_STEP: MappingProxyType = MappingProxyType({1: -1, 2: 0})

#: Surface height of the lowered plate 2 in V10, C10 and C0 (m); 0 in V0.
LOWERED_PLATE2_Z_M: float = -0.10

#: Conditions whose plate 2 is lowered by ``LOWERED_PLATE2_Z_M`` (V0: level). In C0 a block on the
#: lowered plate, under the camouflage sheet, keeps the step itself level.
PLATE2_LOWERED_CONDITIONS: tuple[str, ...] = ("V10", "C0", "C10")

#: Conditions in which the foot meets a drop at step 0 (plate 2 lowered and no block).
DROP_CONDITIONS: tuple[str, ...] = ("V10", "C10")

#: Contract marker rate (Hz) and force-plate analog rate (Hz): 4 analog samples per frame.
POINT_RATE_HZ: float = 250.0
ANALOG_RATE_HZ: float = 1000.0

#: Gravitational acceleration (m/s^2), along -Z of the contract frame.
GRAVITY_M_PER_S2: float = 9.81
