"""vprun.settings: one frozen settings object per stage, built once from the validated config."""

from __future__ import annotations

import copy
import dataclasses

import pytest
import yaml
from helpers.project import ROOT

from vprun.config import validate_config
from vprun.experiment.stance_analysis import AnalysisSettings
from vprun.experiment.trial import PreprocessSettings
from vprun.settings import (
    ComparisonSettings,
    ControllerScheduleSettings,
    DataSettings,
    Settings,
    StatisticsSettings,
    StepdownSettings,
    TerrainSettings,
)

SCHEMA = str(ROOT / "workflow" / "schemas" / "config.schema.yaml")


def validated(**changes) -> dict:
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    for dotted, value in changes.items():
        *parents, leaf = dotted.split("__")
        node = cfg
        for p in parents:
            node = node[p]
        node[leaf] = value
    return validate_config(cfg, SCHEMA)


def test_every_stage_is_built_from_the_default_config_with_its_values():
    cfg = validated()
    s = Settings.from_config(cfg)
    assert [f.name for f in dataclasses.fields(s)] == [
        "data",
        "lab",
        "preprocessing",
        "analysis",
        "statistics",
        "model",
        "controller",
        "studies",
        "comparison",
    ]
    # values are those of config/config.yaml, read here independently of the code under test
    raw = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    assert s.data.source == raw["data"]["source"]
    assert isinstance(s.preprocessing, PreprocessSettings)
    assert s.preprocessing.marker_cutoff_hz == raw["preprocess"]["marker_cutoff_hz"]
    assert isinstance(s.analysis, AnalysisSettings)
    assert s.analysis.drop_fraction == raw["analysis"]["drop_fraction"]
    assert s.statistics.conditions == tuple(raw["analysis"]["stats_conditions"])
    assert s.statistics.alpha == raw["stats"]["alpha"]
    assert s.model.mass_kg == raw["simulation"]["model"]["mass_kg"]
    assert s.model.base_gait.speed_m_per_s == raw["simulation"]["base_gait"]["speed_m_per_s"]
    assert s.model.solver.engine == raw["simulation"]["solver"]["engine"]
    assert s.controller.k_vp == raw["simulation"]["controller"]["k_vp"]
    assert s.studies.stepdown.dz_m == tuple(raw["simulation"]["stepdown"]["dz_m"])
    assert s.studies.sweep.chunk_axes == tuple(raw["simulation"]["sweep"]["chunk_axes"])
    assert s.comparison.dz_m == raw["compare"]["dz_m"]
    assert s.data.figshare.article_id == raw["data"]["figshare"]["article_id"]
    assert s.lab.profile == raw["lab"]["profile"]
    assert s.studies.terrain.pothole_dz_m == raw["simulation"]["terrain"]["pothole_dz_m"]
    assert s.studies.max_drop.lowest_m == raw["simulation"]["max_drop"]["lowest_m"]
    assert s.studies.claims.within_steps == raw["simulation"]["claims"]["within_steps"]
    assert s.studies.floquet.fd_step == raw["simulation"]["floquet"]["fd_step"]
    assert s.studies.stability_map.k_xdot == tuple(raw["simulation"]["stability_map"]["k_xdot"])


def test_settings_are_frozen_hashable_and_do_not_share_the_config():
    cfg = validated()
    before = copy.deepcopy(cfg)
    s = Settings.from_config(cfg)
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.statistics.alpha = 0.01  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.studies = None  # type: ignore[misc]
    with pytest.raises(TypeError):
        s.data.figshare["retries"] = 99  # read-only mapping
    hash(s.statistics), hash(s.studies), hash(s.controller)
    # changing the config afterwards does not change the settings, and building them did not
    # change the config
    assert cfg == before
    cfg["simulation"]["stepdown"]["dz_m"].append(-0.5)
    assert -0.5 not in s.studies.stepdown.dz_m


def test_a_changed_key_reaches_its_stage_only():
    base = Settings.from_config(validated())
    changed = Settings.from_config(validated(simulation__controller__k_vp=0.2))
    assert changed.controller.k_vp == 0.2
    assert changed.model == base.model and changed.studies == base.studies
    assert changed.statistics == base.statistics


def test_invalid_values_are_refused_with_the_key():
    with pytest.raises(ValueError, match="alpha"):
        StatisticsSettings(conditions=("V0", "V10"), alpha=1.5)
    with pytest.raises(ValueError, match="distinct conditions"):
        StatisticsSettings(conditions=("V0", "V0"), alpha=0.05)
    with pytest.raises(ValueError, match="compare.dz_m"):
        ComparisonSettings(dz_m=0.1)
    with pytest.raises(ValueError, match="local_path"):
        DataSettings.from_config({"source": "local", "local_path": None}, {})
    cfg = validated()
    del cfg["simulation"]["sweep"]["chunk_size"]
    with pytest.raises(KeyError, match="simulation.sweep.chunk_size"):
        Settings.from_config(cfg)


# --- the rule: library functions take settings objects, never raw config dicts ------------

SRC = ROOT / "src" / "vprun"
#: modules whose job is the config itself
CONFIG_MODULES = {
    "vprun/settings.py",
    "vprun/_sections.py",
    "vprun/config.py",
    "vprun/_config_guard.py",
}
#: public functions that take a mapping that is not a config section, each with the reason
NOT_CONFIG = {
    # provenance records the parameters as given (JSON and their hash); it reads no setting
    ("vprun/provenance.py", "config_hash", "config"),
    ("vprun/provenance.py", "provenance_record", "config"),
    # the config document as results/config.yaml records it (data.local_path replaced)
    ("vprun/provenance.py", "recorded_config", "config"),
    ("vprun/provenance.py", "netcdf_provenance", "parameters"),
    # the global attributes that netcdf_provenance returns, written as they are
    ("vprun/outputs.py", "write_netcdf", "provenance"),
    # a NetCDF file's attributes, read back into a DataSource
    ("vprun/outputs.py", "DataSource.from_attrs", "attrs"),
}
#: names the config sections went by when they were passed around whole
CONFIG_NAMES = {"sim", "cfg", "config", "conf", "section", "simulation"}
_MAPPING_TYPES = {"Mapping", "MutableMapping", "dict", "Dict"}


def _raw_mapping(annotation) -> bool:
    """Is ``annotation`` (an AST node) a bare mapping or one with ``Any`` values?"""
    import ast

    if annotation is None:
        return False
    if isinstance(annotation, ast.BinOp):  # X | None
        return _raw_mapping(annotation.left) or _raw_mapping(annotation.right)
    if isinstance(annotation, ast.Constant) and isinstance(annotation.value, str):
        return _raw_mapping(ast.parse(annotation.value, mode="eval").body)
    if isinstance(annotation, ast.Subscript):
        base = ast.unparse(annotation.value).rsplit(".", 1)[-1]
        if base not in _MAPPING_TYPES:
            return False
        args = annotation.slice.elts if isinstance(annotation.slice, ast.Tuple) else []
        return len(args) != 2 or ast.unparse(args[1]).rsplit(".", 1)[-1] == "Any"
    return ast.unparse(annotation).rsplit(".", 1)[-1] in _MAPPING_TYPES


def _raw_config_parameters(source: str, module: str) -> list[str]:
    """``module:line function(parameter: annotation)`` for every public function or method
    (``from_config`` constructors aside) with a parameter that is a raw mapping or has the
    name of a config section."""
    import ast

    found = []

    def visit(body, prefix=""):
        for node in body:
            if isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
                visit(node.body, f"{prefix}{node.name}.")
            elif isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                if node.name.startswith("_") and node.name != "__init__":
                    continue
                if node.name == "from_config" and prefix:
                    continue
                a = node.args
                params = [*a.posonlyargs, *a.args, *a.kwonlyargs, a.vararg, a.kwarg]
                for p in params:
                    if p is None or p.arg in ("self", "cls"):
                        continue
                    name = f"{prefix}{node.name}"
                    if (module, name, p.arg) in NOT_CONFIG:
                        continue
                    if _raw_mapping(p.annotation) or p.arg in CONFIG_NAMES:
                        ann = ast.unparse(p.annotation) if p.annotation else "unannotated"
                        found.append(f"{module}:{node.lineno} {name}({p.arg}: {ann})")

    visit(ast.parse(source).body)
    return found


def test_the_rule_check_finds_a_raw_config_parameter():
    # the check itself can fail: each of these takes a config dict
    offending = """
from collections.abc import Mapping
from typing import Any
def a(sim: Mapping[str, Any]) -> None: ...
def b(x, *, cfg) -> None: ...
def c(section: "dict | None") -> None: ...
class K:
    def run(self, settings: dict) -> None: ...
    @classmethod
    def from_config(cls, section: Mapping[str, Any]): ...
def fine(values: Mapping[str, float], settings: "StepdownSettings") -> None: ...
def _private(sim: dict) -> None: ...
"""
    found = _raw_config_parameters(offending, "example.py")
    assert [f.split(" ", 1)[1] for f in found] == [
        "a(sim: Mapping[str, Any])",
        "b(cfg: unannotated)",
        "c(section: 'dict | None')",
        "K.run(settings: dict)",
    ]


def test_no_library_function_takes_a_raw_config_dict():
    found = []
    for path in sorted(SRC.rglob("*.py")):
        module = path.relative_to(SRC.parent).as_posix()
        if module not in CONFIG_MODULES:
            found += _raw_config_parameters(path.read_text(), module)
    assert not found, (
        "library functions must take the settings objects of vprun.settings (or plain typed "
        "values), not config dicts; the conversion belongs in a from_config constructor:\n"
        + "\n".join(found)
    )


def test_a_rule_that_passes_part_of_a_section_still_gets_its_object():
    # a one-drop job gets its drop from the wildcard, not the list of drops
    one = StepdownSettings.from_config({"n_steps": 5, "recovery_tol": 0.01})
    assert one.dz_m == () and one.n_steps == 5
    # a step-down job passes only the step-up clearance of the terrain section
    t = TerrainSettings.from_config({"step_up_clearance_m": 0.002})
    assert t.step_up_clearance_m == 0.002 and t.pothole_steps == 1
    with pytest.raises(KeyError, match="simulation.stepdown.n_steps"):
        StepdownSettings.from_config({"recovery_tol": 0.01})


def test_a_study_setting_overrides_the_controller_schedule_by_the_appendix_rule():
    from vprun.tslip.configure import controller_schedule, drop_controller

    base = ControllerScheduleSettings.from_config(validated()["simulation"]["controller"])
    s = controller_schedule(base, k_xdot_at_10cm=0.5, k_xdot0_ratio_at_10cm=0.5, k_vp=None)
    # the -40 cm values follow 0.2/0.25 and 0.3/0.5 of the -10 cm ones (paper appendix)
    assert s.k_xdot_at_40cm == pytest.approx(0.4) and s.k_xdot0_ratio_at_40cm == pytest.approx(0.3)
    assert s.k_vp == base.k_vp  # None overrides nothing
    assert controller_schedule(base, k_xdot_at_10cm=0.5, k_xdot_at_40cm=0.1).k_xdot_at_40cm == 0.1
    # without a schedule the setting gives everything (speed reference fixed if absent)
    scan = controller_schedule(
        k_vp=0.1, trunk_measure="apex_angle", k_xdot_at_10cm=0.25, k_xdot0_ratio_at_10cm=0.0
    )
    assert scan.speed_reference == "fixed" and scan.k_xdot_at_40cm == pytest.approx(0.2)
    with pytest.raises(ValueError, match="lacks"):
        controller_schedule(k_vp=0.1)
    with pytest.raises(ValueError, match="unknown controller keys"):
        controller_schedule(base, k_bogus=1.0)
    c = drop_controller(s, -0.10)
    assert c.k_xdot == pytest.approx(0.5) and c.k_vp == base.k_vp
