"""CF-1.10 conformance of the NetCDF outputs (issue 15, item 5).

The unit tests check the writer on small datasets; the integration test runs the IOOS
compliance checker (``compliance-checker``, suite ``cf:1.10``, offline with its bundled
standard-name table, version 93) over every NetCDF file a small build produces.
"""

from __future__ import annotations

import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import cf_units
import netCDF4
import numpy as np
import pytest
import xarray as xr

from vprun.outputs import (
    CF_CONVENTIONS,
    DataSource,
    data_source,
    join_components,
    split_components,
    write_netcdf,
)

GLOBALS = ("title", "source", "history", "references", "Conventions", "source_data")
CHECKER = str(Path(sys.executable).parent / "compliance-checker")
#: Checker processes at a time (CI has two cores; the test process itself only waits).
CHECKER_PROCESSES = 2


def _dataset() -> xr.Dataset:
    return xr.Dataset(
        {
            "state": (
                ("step", "component"),
                np.arange(6.0).reshape(2, 3),
                {"units": "m, rad, m s-1 (per component)", "long_name": "apex state"},
            ),
            "peak_grf_z_bw": ("step", [2.9, 3.1], {"units": "1", "long_name": "peak vertical GRF"}),
        },
        coords={
            "step": ("step", [-1, 0], {"units": "1", "long_name": "step index"}),
            "component": ("component", ["z", "theta", "xdot"]),
        },
    )


def test_split_components_gives_one_variable_per_component_with_a_udunits_unit():
    units = {"z": "m", "theta": "rad", "xdot": "m s-1"}
    ds = _dataset()
    out = split_components(ds, "state", units=units)
    assert "state" not in out and "component" not in out.dims
    assert "state" in ds  # the input is not changed
    for k, (label, unit) in enumerate(units.items()):
        var = out[f"state_{label}"]
        assert var.dims == ("step",)
        assert var.attrs["units"] == unit
        cf_units.Unit(unit)  # parses
        np.testing.assert_array_equal(var.values, ds["state"].values[:, k])
    back = join_components(out, "state", list(units))
    np.testing.assert_array_equal(back.values, ds["state"].values)
    assert list(back["component"].values) == list(units)
    with pytest.raises(ValueError, match="no unit given"):
        split_components(ds, "state", units={"z": "m"})
    with pytest.raises(KeyError, match="state_zdot"):
        join_components(out, "state", ["z", "zdot"])


def test_writer_sets_cf_globals_and_no_fill_value_on_coordinates(tmp_path):
    ds = split_components(_dataset(), "state", units={"z": "m", "theta": "rad", "xdot": "m s-1"})
    manifest = tmp_path / "dataset_manifest.csv"
    manifest.write_text("file,size,sha256\nS01/a.c3d,10,00\n")
    src = data_source("synthetic", manifest)
    write_netcdf(ds.assign_attrs(title="a test"), tmp_path / "a.nc", source_data=src)
    with netCDF4.Dataset(tmp_path / "a.nc") as nc:
        for name in GLOBALS:
            assert name in nc.ncattrs(), name
        assert nc.getncattr("Conventions") == CF_CONVENTIONS == "CF-1.10"
        assert nc.getncattr("title") == "a test"
        assert "10.1098/rsos.200570" in nc.getncattr("references")
        assert nc.getncattr("source_data") == "synthetic"
        import hashlib

        assert (
            nc.getncattr("source_data_sha256") == hashlib.sha256(manifest.read_bytes()).hexdigest()
        )
        for coord in ("step",):
            assert "_FillValue" not in nc.variables[coord].ncattrs(), coord
    # no wall-clock time: a second write is byte-identical
    write_netcdf(ds.assign_attrs(title="a test"), tmp_path / "b.nc", source_data=src)
    assert (tmp_path / "a.nc").read_bytes() == (tmp_path / "b.nc").read_bytes()
    # an output built from no dataset says so
    write_netcdf(ds, tmp_path / "c.nc")
    with xr.open_dataset(tmp_path / "c.nc") as c:
        assert c.attrs["source_data"] == "none"
        assert DataSource.from_attrs(c.attrs) is None


def test_standard_names_are_entries_of_the_cf_table_with_compatible_units():
    import compliance_checker

    from vprun.outputs import STANDARD_NAMES

    table = Path(compliance_checker.__file__).parent / "data" / "cf-standard-name-table.xml"
    import xml.etree.ElementTree as ET

    entries = {
        e.get("id"): e.findtext("canonical_units") for e in ET.parse(table).getroot().iter("entry")
    }
    assert len(entries) > 4000  # the real table, not a stub
    for var, standard_name in STANDARD_NAMES.items():
        assert standard_name in entries, (var, standard_name)
        unit = var.rsplit("_", 1)[-1]  # the project's names end in their unit (..._m)
        assert cf_units.Unit(unit).is_convertible(cf_units.Unit(entries[standard_name])), var


def test_data_source_refuses_unknown_kinds_and_bad_hashes():
    with pytest.raises(ValueError, match="not one of"):
        DataSource("web", "0" * 64)
    with pytest.raises(ValueError, match="SHA-256"):
        DataSource("local", "abc")


def _check(paths: list[Path], out: Path) -> dict:
    proc = subprocess.run(
        [
            CHECKER,
            "--test=cf:1.10",
            "--criteria=normal",
            "--format=json_new",
            f"--output={out}",
            *map(str, paths),
        ],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert out.is_file(), proc.stdout[-3000:] + proc.stderr[-3000:]
    return json.loads(out.read_text()), proc


#: The one check the compliance checker cannot evaluate on a string-valued coordinate variable
#: (``condition`` of the experimental files, so that ``.sel(condition="V10")`` works with plain
#: xarray; docs/glossary.md says why): it raises "unsupported operand type(s) for -: 'str' and
#: 'str'" instead of scoring. Every other check must run and pass.
STRING_COORDINATE_CHECK = "check_coordinate_variables_strict_monotonicity"


def _string_dimension_coordinates(path: Path) -> list[str]:
    with netCDF4.Dataset(path) as nc:
        return [n for n in nc.dimensions if n in nc.variables and nc.variables[n].dtype is str]


def _checker_exceptions(stdout: str) -> list[str]:
    """The checks that raised, from the checker's "exceptions occurred" warning."""
    import re

    return sorted(set(re.findall(r"^cf:1\.10\.(\w+):", stdout, flags=re.MULTILINE)))


@pytest.mark.integration
def test_every_netcdf_of_a_small_build_passes_the_cf_checker(small_build, tmp_path):
    files = sorted((small_build / "results").rglob("*.nc"))
    assert len(files) >= 10, files  # preprocessed subjects, simulations, comparison
    assert any(_string_dimension_coordinates(f) for f in files)
    # one checker run per file: its exit code and its warnings describe the last file it read.
    # The runs are independent processes (each a few seconds, most of it the checker's start-up),
    # so they run two at a time; every run is then checked in file order exactly as before.
    with ThreadPoolExecutor(max_workers=CHECKER_PROCESSES) as pool:
        runs = list(
            pool.map(lambda k: _check([files[k]], tmp_path / f"cf-{k}.json"), range(len(files)))
        )
    problems, labelled_raised = {}, set()
    for path, (report, proc) in zip(files, runs, strict=True):
        assert list(report) == [str(path)], "the file is missing from the report"
        suite = report[str(path)]["cf:1.10"]
        assert suite["scored_points"] == suite["possible_points"] > 50, (
            path,
            suite["scored_points"],
        )
        for priority in ("high_priorities", "medium_priorities"):
            for item in suite.get(priority, []):
                msgs = [m for m in item.get("msgs", []) if m]
                if item.get("value") and item["value"][0] < item["value"][1] and msgs:
                    problems.setdefault(path.name, []).extend(f"{item['name']}: {m}" for m in msgs)
        raised = _checker_exceptions(proc.stdout + proc.stderr)
        if raised:
            # only the string-label check, and only on a file with a string coordinate variable
            assert raised == [STRING_COORDINATE_CHECK], (path, raised)
            assert _string_dimension_coordinates(path), path
            labelled_raised.add(path.name)
        else:
            assert proc.returncode == 0, (path, proc.stdout[-3000:] + proc.stderr[-3000:])
    assert not problems, json.dumps(problems, indent=1)[:6000]
    # the experimental files are among those the waived check was tried on
    assert {"S01.nc", "curves.nc"} <= labelled_raised, labelled_raised
    for path in files:
        with netCDF4.Dataset(path) as nc:
            missing = [g for g in GLOBALS if g not in nc.ncattrs()]
            assert not missing, f"{path.name} lacks {missing}"
            for name, var in nc.variables.items():
                if name in nc.dimensions:
                    assert "_FillValue" not in var.ncattrs(), f"{path.name}: coordinate {name}"
                if "units" in var.ncattrs():
                    cf_units.Unit(var.getncattr("units"))  # UDUNITS parses every unit
            for name in ("norm_com_height_m", "model_com_height_m"):
                if name in nc.variables:
                    assert nc.variables[name].getncattr("standard_name") == "height"
                    assert nc.variables[name].getncattr("positive") == "up"
            kind = nc.getncattr("source_data")
            in_exp = "exp" in path.parts or "compare" in path.parts
            assert kind == ("synthetic" if in_exp else "none"), (path, kind)
