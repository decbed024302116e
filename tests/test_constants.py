"""The domain constants (src/vprun/constants.py) and the schemas' enums say the same (docs/data-contract.md)."""

from __future__ import annotations

from pathlib import Path

import yaml

from vprun import constants

SCHEMAS = Path(__file__).resolve().parents[1] / "workflow" / "schemas"


def _schema(name: str) -> dict:
    return yaml.safe_load((SCHEMAS / name).read_text())


def test_trials_schema_conditions_are_the_constants():
    schema = _schema("trials.schema.yaml")
    assert schema["properties"]["condition"]["enum"] == list(constants.CONDITIONS)


def test_config_schema_stats_conditions_are_the_vp_conditions():
    stats = _schema("config.schema.yaml")["properties"]["analysis"]["properties"][
        "stats_conditions"
    ]
    assert stats["items"]["enum"] == list(constants.VP_CONDITIONS)
    assert stats["default"] == list(constants.VP_CONDITIONS)
    assert "C0" not in constants.VP_CONDITIONS and set(constants.VP_CONDITIONS) < set(
        constants.CONDITIONS
    )


def test_plate_step_map_landmarks_rates_and_g():
    assert dict(constants.PLATE_STEP) == {1: -1, 2: 0}
    assert len(constants.LANDMARK_LABELS) == len(set(constants.LANDMARK_LABELS)) == 12
    assert constants.ANALOG_RATE_HZ / constants.POINT_RATE_HZ == 4
    assert constants.GRAVITY_M_PER_S2 == 9.81


def test_code_uses_the_constants_instead_of_restating_them():
    from vprun.experiment import kinematics, subject, trial
    from vprun.io import c3d, dataset
    from vprun.synthetic import dynamics, spec

    assert (
        c3d.MARKER_LABELS is constants.LANDMARK_LABELS
        and kinematics.MARKER_LABELS is constants.LANDMARK_LABELS
    )
    assert dataset.CONDITIONS is constants.CONDITIONS and spec.CONDITIONS is constants.CONDITIONS
    assert (
        subject.VP_CONDITIONS is constants.VP_CONDITIONS
        and subject.CONDITION_ORDER is constants.CONDITIONS
    )
    assert trial.GRAVITY == dynamics.G == constants.GRAVITY_M_PER_S2
    assert trial.STEPS == dict(constants.PLATE_STEP)


def test_plate_lowering_and_drops_follow_the_contract():
    # docs/data-contract.md §5: plate 2 lowered in V10, C10 and C0; C0's block keeps the step level
    assert constants.LOWERED_PLATE2_Z_M == -0.10
    assert set(constants.PLATE2_LOWERED_CONDITIONS) == {"V10", "C0", "C10"}
    assert constants.DROP_CONDITIONS == ("V10", "C10")


def test_per_condition_tables_derive_from_the_constants():
    from vprun.compare import figures, table
    from vprun.experiment import plausibility
    from vprun.io.adapters import drama2020
    from vprun.synthetic import spec

    assert spec.PLATE2_Z == {"V0": 0.0, "V10": -0.10, "C0": -0.10, "C10": -0.10}
    assert spec.FOOT_GROUND_Z_STEP0 == {"V0": 0.0, "V10": -0.10, "C0": 0.0, "C10": -0.10}
    assert plausibility.PLATE2_DROP_BY_CONDITION == {
        "V0": 0.0,
        "V10": -1.0,
        "C0": -1.0,
        "C10": -1.0,
    }
    assert table.PAIRS == (("V0", -1), ("V10", 0), ("V10", 1), ("C10", 0), ("C10", 1))
    assert figures._PERTURBED_CONDITIONS == ("V10", "C10") and figures._LEVEL_CONDITIONS == ("V0",)
    assert drama2020.parse_trial_name("S01_C10_03.c3d") == ("S01", "C10", 3)
    assert drama2020.parse_trial_name("S01_X10_03.c3d") is None
