"""Benchmark of the stability studies (issue 11, item 8); writes results/benchmarks/stability.json.

* the three stability maps of ``config/studies-full.yaml`` (>= 10,000 gaits of 100 steps) built
  by ``snakemake -c2 results/sim/stability_map.nc`` in a temporary copy of the workflow
  (target <= 600 s wall), from the start of Snakemake to the combined NetCDF, with the CPU time
  of all child processes and the load average before and after (the machine may be shared);
* the largest-recoverable-drop search (bisection between 0 and -0.60 m to 1 cm, 100 steps) for
  one setting -- the default controller and the appendix's -- after JIT warm-up (target <= 20 s).

Usage: ``.venv/bin/python benchmarks/bench_stability.py [--maps-config FILE] [--skip-maps]
[--out results/benchmarks/stability.json]``; ``--maps-config`` runs a smaller map set (the
result says which file and how many gaits).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import xarray as xr
import yaml

ROOT = Path(__file__).resolve().parents[1]


def time_maps(config: Path) -> dict:
    """Wall and CPU time of ``snakemake -c2 results/sim/stability_map.nc`` for ``config``."""
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        shutil.copytree(
            ROOT / "workflow", work / "workflow", ignore=shutil.ignore_patterns("__pycache__")
        )
        shutil.copytree(ROOT / "config", work / "config")
        shutil.copy2(config, work / "maps.yaml")
        (work / "Snakefile").write_text(
            'configfile: "config/config.yaml"\n'
            'include: "workflow/rules/common.smk"\n'
            'include: "workflow/rules/simulation.smk"\n'
            'include: "workflow/rules/studies.smk"\n'
        )
        # the base gait (and the numba cache) first: the maps are what is timed
        snake = str(Path(sys.executable).parent / "snakemake")
        args = ["--configfile", "config/config.yaml", "maps.yaml"]
        subprocess.run(
            [snake, "-c2", "results/sim/base_gait.nc", *args],
            cwd=work,
            check=True,
            capture_output=True,
            text=True,
        )
        load0 = os.getloadavg()
        c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(
            [snake, "-c2", "results/sim/stability_map.nc", *args],
            cwd=work,
            check=True,
            capture_output=True,
            text=True,
        )
        wall = time.perf_counter() - t0
        c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        load1 = os.getloadavg()
        with xr.open_dataset(work / "results" / "sim" / "stability_map.nc") as ds:
            n_gaits = int(ds.attrs["n_gaits"])
            counts = {}
            for name in ds.attrs["maps"].split(","):
                vals, n = __import__("numpy").unique(
                    ds[f"{name}_status"].values.astype(str), return_counts=True
                )
                counts[name] = dict(zip(vals.tolist(), n.tolist(), strict=True))
    return {
        "maps_config": str(config.relative_to(ROOT))
        if config.is_relative_to(ROOT)
        else str(config),
        "maps_n_gaits": n_gaits,
        "maps_steps_per_gait": 100,
        "maps_wall_s": round(wall, 1),
        "maps_cpu_s": round((c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime), 1),
        "maps_target_wall_s": 600,
        "maps_status_counts": counts,
        "load_average_1min_before_maps": round(load0[0], 2),
        "load_average_1min_after_maps": round(load1[0], 2),
    }


def time_max_drop() -> dict:
    """Time of the largest-recoverable-drop search for the default and the appendix setting."""
    from vprun.settings import ModelSettings, StudiesSettings
    from vprun.studies.controller import largest_recoverable_drop, setting_name
    from vprun.tslip.configure import solve_model_base_gait

    sim = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["simulation"]
    model = ModelSettings.from_config(sim)
    studies = StudiesSettings.from_config(sim)
    base = solve_model_base_gait(model)

    def max_drop(setting):
        return largest_recoverable_drop(
            base,
            model,
            setting,
            max_drop=studies.max_drop,
            recovery_tol=studies.stepdown.recovery_tol,
        )

    c = sim["controller"]
    default = {
        k: c[k]
        for k in (
            "k_vp",
            "trunk_measure",
            "speed_reference",
            "k_xdot_at_10cm",
            "k_xdot0_ratio_at_10cm",
        )
    }
    appendix = {
        **default,
        "k_vp": 0.125,
        "trunk_measure": "apex_angle_change",
        "speed_reference": "fixed",
        "k_xdot0_ratio_at_10cm": 0.5,
    }
    max_drop(appendix)  # JIT warm-up
    out = {}
    for label, s in (("default", default), ("appendix", appendix)):
        t0 = time.perf_counter()
        drop, n = max_drop(s)
        out[f"max_drop_{label}"] = {
            "setting": setting_name(s),
            "max_drop_m": drop,
            "gaits": n,
            "wall_s": round(time.perf_counter() - t0, 3),
        }
    out["max_drop_target_wall_s"] = 20
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "results" / "benchmarks" / "stability.json"))
    ap.add_argument("--maps-config", default=str(ROOT / "config" / "studies-full.yaml"))
    ap.add_argument("--skip-maps", action="store_true", help="time only the max-drop search")
    args = ap.parse_args()
    result = {"cpu_count": os.cpu_count(), "load_average_1min_start": round(os.getloadavg()[0], 2)}
    result.update(time_max_drop())
    if not args.skip_maps:
        result.update(time_maps(Path(args.maps_config).resolve()))
    print(json.dumps(result, indent=2))
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
