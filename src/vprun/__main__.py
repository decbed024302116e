"""Command line of vprun: ``python -m vprun inspect|figshare registry|c3d|verify|clean-stale ...``.

``verify [RESULTS] [--dataset PATH]`` checks the manifest, the production hashes and the provenance
record (and the dataset's files: those of a local source with ``--dataset``) and exits 1 naming every
file that does not match; ``clean-stale [RESULTS] [--dry-run]`` lists and removes files
of another configuration that the manifest does not list (:mod:`vprun.provenance`).

``c3d FILE...`` tells what the pipeline will make of C3D files (:mod:`vprun.io.c3d_report`);
``figshare registry`` writes a registry from a saved share listing (:mod:`vprun.io.figshare`).

``inspect`` prints what a NetCDF output holds: dimensions, variables with
their units and long names, global attributes and the provenance record.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

__all__ = ["describe_netcdf", "main"]


def describe_netcdf(path: str | Path) -> str:
    """A human-readable description of the NetCDF file at ``path``.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    ValueError
        If the file cannot be opened as NetCDF.
    """
    import xarray as xr

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no such file: {path}")
    try:
        ds = xr.open_dataset(path, engine="netcdf4", decode_timedelta=False)
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path} is not a readable NetCDF file: {exc}") from exc
    with ds:
        lines = [f"file: {path}", "", "dimensions:"]
        lines += [f"  {name} = {size}" for name, size in ds.sizes.items()]

        def var_lines(variables) -> list[str]:
            out = []
            for name, var in variables.items():
                dims = ", ".join(map(str, var.dims))
                units = var.attrs.get("units", "-")
                long_name = var.attrs.get("long_name", "")
                out.append(f"  {name}({dims}) [{units}] {var.dtype}  {long_name}".rstrip())
            return out

        lines += ["", "coordinates:", *var_lines(ds.coords)]
        lines += ["", "variables:", *var_lines(ds.data_vars)]
        prov = {k: v for k, v in ds.attrs.items() if k.startswith("provenance_")}
        other = {k: v for k, v in ds.attrs.items() if not k.startswith("provenance_")}
        lines += ["", "attributes:"]
        lines += [f"  {k} = {v}" for k, v in other.items()]
        lines += ["", "provenance:"]
        if not prov:
            lines.append("  (none recorded)")
        for key, value in prov.items():
            name = key.removeprefix("provenance_")
            if isinstance(value, str) and value[:1] in "{[":
                try:
                    value = json.dumps(json.loads(value), indent=2, sort_keys=True).replace(
                        "\n", "\n    "
                    )
                except json.JSONDecodeError:
                    pass
            lines.append(f"  {name} = {value}")
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``python -m vprun`` and the ``vprun`` script."""
    parser = argparse.ArgumentParser(prog="vprun", description=__doc__.splitlines()[0])
    from vprun import __version__  # the one version source (pyproject reads it too)

    parser.add_argument("--version", action="version", version=f"vprun {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    p_inspect = sub.add_parser("inspect", help="describe a NetCDF output of the workflow")
    p_inspect.add_argument("path", help="path of a .nc file, e.g. results/sim/stepdown.nc")
    # vprun verify / vprun clean-stale: integrity of a results folder (vprun.provenance)
    p_verify = sub.add_parser(
        "verify",
        help="check the manifest, the production hashes and the provenance record of a results folder",
    )
    p_verify.add_argument(
        "results", nargs="?", default="results", help="results folder (default: results)"
    )
    p_verify.add_argument(
        "--dataset",
        metavar="PATH",
        help="the dataset folder of a local source (data.local_path), to check its files against "
        "the data manifest too (the results do not record where it lives)",
    )
    p_stale = sub.add_parser(
        "clean-stale",
        help="list and remove files the manifest does not list (left by another configuration)",
    )
    p_stale.add_argument(
        "results", nargs="?", default="results", help="results folder (default: results)"
    )
    p_stale.add_argument("-n", "--dry-run", action="store_true", help="only list them")
    from vprun.io import c3d_report
    from vprun.io.figshare import add_figshare_cli

    add_figshare_cli(sub)  # figshare registry LISTING [-o REGISTRY]
    c3d_report.add_parser(sub)  # c3d FILE... [--profile NAME] [--json]
    args = parser.parse_args(argv)
    if args.command in ("verify", "clean-stale"):
        from vprun.provenance import integrity_command

        return integrity_command(
            args.command,
            args.results,
            dry_run=getattr(args, "dry_run", False),
            dataset=getattr(args, "dataset", None),
        )
    if args.command == "figshare":
        return args.run(args)
    if args.command == "c3d":
        return c3d_report.run(args)
    if args.command == "inspect":
        try:
            sys.stdout.write(describe_netcdf(args.path))
        except (FileNotFoundError, ValueError) as exc:
            print(f"vprun inspect: {exc}", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
