"""Writing outputs atomically and reproducibly.

Every file the workflow writes goes through these helpers, so that

* a killed job never leaves a complete-looking file under its final name
  (data are written to a temporary sibling and renamed into place, which is
  atomic on POSIX file systems);
* a clean rebuild gives byte-identical files (no wall-clock time, fixed float
  formatting, sorted keys), so that ``results/MANIFEST.sha256`` means something;
* every NetCDF file follows the CF conventions (CF-1.10): units that UDUNITS parses,
  no ``_FillValue`` on coordinates, ``standard_name`` only where the CF standard-name
  table has one, and the global attributes ``title``, ``source``, ``history``
  (without a time stamp), ``references``, ``Conventions`` and ``source_data``.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import tempfile
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd

if TYPE_CHECKING:  # xarray on first use (0.3 CPU-s): jobs that write only tables skip it
    import xarray as xr

__all__ = [
    "CF_CONVENTIONS",
    "DataSource",
    "PAPER_REFERENCE",
    "PRODUCTION_DIR",
    "STANDARD_NAMES",
    "atomic_path",
    "cf_global_attributes",
    "data_source",
    "join_components",
    "production_record_path",
    "record_production",
    "split_components",
    "write_csv",
    "write_json",
    "write_netcdf",
    "write_text",
    "MissingUnitsError",
]


class MissingUnitsError(ValueError):
    """A NetCDF output would hold a variable without a ``units`` attribute."""


#: The CF version the NetCDF outputs follow (global attribute ``Conventions``).
CF_CONVENTIONS = "CF-1.10"

#: The paper every output reproduces (global attribute ``references``).
PAPER_REFERENCE = (
    "Drama O, Vielemeyer J, Badri-Sprowitz A, Muller R. 2020 Postural stability in human running "
    "with step-down perturbations: an experimental and numerical study. R. Soc. Open Sci. 7: 200570. "
    "doi:10.1098/rsos.200570"
)

#: Variable names that get a CF ``standard_name``. Only names whose meaning matches an entry of
#: the CF standard-name table (version 93, as bundled with compliance-checker) belong here.
#: Most biomechanical quantities (ground reaction force, centre of mass, virtual point, trunk
#: angle, impulses) have no entry, so they carry ``long_name`` only: a standard name is never
#: invented. ``time`` is not listed: CF reserves ``standard_name = time`` for coordinates with
#: units "<unit> since <epoch>", and the trial clocks here are seconds from the first frame.
#: ``height`` is "the vertical distance above the surface": the CoM height above the running
#: surface (plate surface, or the ground of the model's step) is exactly that. CF counts
#: ``height`` as a vertical coordinate type, which must say its direction (``positive``).
STANDARD_NAMES: dict[str, str] = {
    "norm_com_height_m": "height",
    "model_com_height_m": "height",
}
_VERTICAL_STANDARD_NAMES = {"height": "up"}

#: Where the data behind an output come from (global attribute ``source_data``).
DATA_SOURCES = ("synthetic", "figshare", "local")


@dataclass(frozen=True)
class DataSource:
    """The dataset an output was built from.

    Parameters
    ----------
    kind
        ``"synthetic"``, ``"figshare"`` or ``"local"`` (config ``data.source``).
    sha256
        SHA-256 of the dataset manifest (``results/data/dataset_manifest.csv``, which lists
        every file of the dataset with its own SHA-256).
    """

    kind: str
    sha256: str

    def __post_init__(self) -> None:
        if self.kind not in DATA_SOURCES:
            raise ValueError(f"data source {self.kind!r} is not one of {', '.join(DATA_SOURCES)}")
        if len(self.sha256) != 64 or any(c not in "0123456789abcdef" for c in self.sha256):
            raise ValueError(f"dataset hash {self.sha256!r} is not a SHA-256 hex digest")

    def as_attrs(self) -> dict[str, str]:
        """Global attributes ``source_data`` and ``source_data_sha256``."""
        return {"source_data": self.kind, "source_data_sha256": self.sha256}

    @classmethod
    def from_attrs(cls, attrs: Mapping[str, Any]) -> DataSource | None:
        """The data source recorded in a NetCDF file's global attributes (None if none is)."""
        kind, sha = attrs.get("source_data"), attrs.get("source_data_sha256")
        return cls(str(kind), str(sha)) if kind in DATA_SOURCES and sha else None


def data_source(kind: str, manifest: str | os.PathLike[str]) -> DataSource:
    """The :class:`DataSource` of a dataset, hashed from its manifest file."""
    h = hashlib.sha256(Path(manifest).read_bytes()).hexdigest()
    return DataSource(kind, h)


def cf_global_attributes(
    ds: xr.Dataset, path: str | os.PathLike[str], *, source_data: DataSource | None
) -> dict[str, str]:
    """The CF global attributes of an output (those already in ``ds.attrs`` win).

    ``title`` defaults to the file name, ``source`` to this vprun version, ``history`` names
    the writer and version without a time stamp (a clean rebuild stays byte-identical),
    ``references`` gives the paper's DOI. ``source_data`` is ``synthetic``, ``figshare`` or
    ``local`` with the dataset hash in ``source_data_sha256``; an output built from no
    dataset at all (the model simulations) says ``none``.
    """
    from vprun import __version__

    attrs = {
        "title": f"vprun output {Path(path).name}",
        "source": f"vprun {__version__}",
        "history": f"written by vprun {__version__} (vprun.outputs.write_netcdf); "
        "no time stamp, so that a clean rebuild is byte-identical",
        "references": PAPER_REFERENCE,
    }
    attrs.update({k: str(v) for k, v in ds.attrs.items() if k in attrs})
    attrs["Conventions"] = CF_CONVENTIONS
    if source_data is not None:
        attrs.update(source_data.as_attrs())
    else:
        attrs.update(source_data="none", source_data_sha256="none")
    return attrs


def split_components(
    ds: xr.Dataset,
    name: str,
    *,
    dim: str = "component",
    units: Mapping[str, str],
    long_name: str | None = None,
) -> xr.Dataset:
    """Split a variable along ``dim`` into one variable per component, each with its unit.

    A state vector such as (x, z, theta, xdot, zdot, thetadot) has no single unit that CF
    readers can parse; ``name_<component>`` variables with one UDUNITS unit each do.

    Parameters
    ----------
    ds
        Dataset holding ``name`` with dimension ``dim``.
    name
        The variable to split; it is removed from the result.
    dim
        The component dimension; dropped from the result when no other variable uses it.
    units
        UDUNITS unit of each component, keyed by the component labels of ``dim``.
    long_name
        Stem of the new variables' ``long_name`` (default: that of ``name``).

    Returns
    -------
    xarray.Dataset
        A new dataset; ``ds`` is not changed.
    """
    var = ds[name]
    labels = [str(c) for c in ds[dim].values]
    missing = [c for c in labels if c not in units]
    if missing:
        raise ValueError(f"split_components({name!r}): no unit given for component(s) {missing}")
    stem = long_name or str(var.attrs.get("long_name", name))
    out = ds.drop_vars(name)
    for label in labels:
        part = var.sel({dim: label}, drop=True)
        part.attrs = {"units": units[label], "long_name": f"{stem}: {label}"}
        out[f"{name}_{label}"] = part
    if not any(dim in v.dims for v in out.variables.values() if v.dims != (dim,)):
        out = out.drop_vars(dim)
    return out


def join_components(
    ds: xr.Dataset, name: str, components: Sequence[str], *, dim: str = "component"
) -> xr.DataArray:
    """Stack ``name_<component>`` variables (see :func:`split_components`) back along ``dim``."""
    missing = [f"{name}_{c}" for c in components if f"{name}_{c}" not in ds]
    if missing:
        raise KeyError(f"join_components({name!r}): the dataset has no variable(s) {missing}")
    import xarray as xr

    parts = [ds[f"{name}_{c}"] for c in components]
    return xr.concat(parts, dim=dim).assign_coords({dim: list(components)}).transpose(..., dim)


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path next to ``path``; rename it onto ``path`` on success.

    On an exception the temporary file is removed and ``path`` is untouched.
    """
    final = Path(path)
    final.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{final.name}.", suffix=".part", dir=final.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        # mkstemp creates the file 0600; give it the usual mode (0666 less the umask).
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        digest = _sha256(tmp)
        os.replace(tmp, final)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    record_production(final, digest=digest)


# --- production hashes ---------------------------------------------------------------------------
#: Folder (under ``results/``) of the production records: ``results/.production/<path>.sha256``
#: holds the SHA-256 a file had when the job that made it wrote it (``sha256sum`` format).
PRODUCTION_DIR = ".production"


def _sha256(path: Path) -> str:
    import hashlib

    h = hashlib.sha256()
    with open(path, "rb") as fh:
        while block := fh.read(1 << 20):
            h.update(block)
    return h.hexdigest()


def _results_root(path: Path) -> Path | None:
    """The nearest folder named ``results`` that holds ``path`` (None: not a workflow output)."""
    for parent in path.absolute().parents:
        if parent.name == "results":
            return parent
    return None


def production_record_path(path: str | os.PathLike[str]) -> Path | None:
    """Where the production hash of the output ``path`` is recorded.

    None for a path that is not a workflow output: outside a ``results/`` folder, or inside a
    hidden (dot) folder of it, where jobs build things before moving them into place (the figshare
    adapter's ``results/.dataset.*/build/``) and where the records themselves live.
    """
    final = Path(path)
    root = _results_root(final)
    if root is None:
        return None
    rel = final.absolute().relative_to(root)
    if any(part.startswith(".") for part in rel.parts[:-1]):
        return None
    return root / PRODUCTION_DIR / f"{rel.as_posix()}.sha256"


def record_production(path: str | os.PathLike[str], *, digest: str | None = None) -> Path | None:
    """Record the SHA-256 of the output ``path`` as written by its job.

    Every writer of this module calls it after the rename; a job that writes a
    file by other means calls it once the file is complete. The manifest rule
    refuses to certify a file whose hash differs from this record (see
    :mod:`vprun.provenance`). Files outside a ``results/`` folder, or in a hidden
    (temporary) folder of it, get no record (:func:`production_record_path`).
    """
    final = Path(path)
    record = production_record_path(final)
    if record is None:
        return None
    digest = digest or _sha256(final)
    root = _results_root(final)
    line = f"{digest}  {Path(root.name, final.absolute().relative_to(root)).as_posix()}\n"
    record.parent.mkdir(parents=True, exist_ok=True)
    tmp = record.with_name(f".{record.name}.{os.getpid()}.part")
    tmp.write_text(line, encoding="utf-8")
    os.replace(tmp, record)
    return record


def write_text(text: str, path: str | os.PathLike[str]) -> None:
    """Write ``text`` (UTF-8, ``\\n`` line ends) atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def write_json(obj: Any, path: str | os.PathLike[str]) -> None:
    """Write ``obj`` as indented JSON with sorted keys, atomically."""
    write_text(json.dumps(obj, indent=2, sort_keys=True, default=str) + "\n", path)


def write_csv(
    df: pd.DataFrame, path: str | os.PathLike[str], *, float_format: str = "%.10g"
) -> None:
    """Write a table as CSV without index, with a fixed float format, atomically."""
    with atomic_path(path) as tmp:
        df.to_csv(tmp, index=False, float_format=float_format, lineterminator="\n")


def _check_units(ds: xr.Dataset) -> None:
    missing = [
        str(name)
        for name, var in {**ds.data_vars, **ds.coords}.items()
        if "units" not in var.attrs and var.dtype.kind in "fiuc"
    ]
    if missing:
        raise MissingUnitsError(
            "NetCDF variables without a 'units' attribute: " + ", ".join(sorted(missing))
        )


def write_netcdf(
    ds: xr.Dataset,
    path: str | os.PathLike[str],
    *,
    provenance: Mapping[str, Any] | None = None,
    source_data: DataSource | None = None,
    compress: bool = True,
) -> None:
    """Write ``ds`` as a NetCDF-4 file, atomically and reproducibly.

    Parameters
    ----------
    ds
        Dataset to write. Every numeric data variable and coordinate must
        carry a ``units`` attribute (CF convention); ``long_name`` is
        recommended.
    path
        Final file name.
    provenance
        Extra global attributes (e.g. config hash, package version). Values
        that are not str/int/float are stored as JSON strings. No wall-clock
        time must be passed here.
    source_data
        The dataset the output was built from (:func:`data_source`); None for outputs built
        from no dataset (the model simulations), which then say ``source_data = none``.
    compress
        Store numeric variables with zlib level 4.

    Raises
    ------
    MissingUnitsError
        If a numeric variable has no ``units`` attribute.
    """
    _check_units(ds)
    out = ds.copy()
    for name, standard_name in STANDARD_NAMES.items():
        if name in out.variables:
            out[name].attrs["standard_name"] = standard_name
            if standard_name in _VERTICAL_STANDARD_NAMES:
                out[name].attrs["positive"] = _VERTICAL_STANDARD_NAMES[standard_name]
    attrs = dict(out.attrs)
    attrs.update(cf_global_attributes(ds, path, source_data=source_data))
    for key, value in (provenance or {}).items():
        attrs[f"provenance_{key}"] = (
            value if isinstance(value, str | int | float) else json.dumps(value, sort_keys=True)
        )
    out.attrs = {
        k: (v if isinstance(v, str | int | float) else json.dumps(v, sort_keys=True, default=str))
        for k, v in attrs.items()
    }
    # CF: coordinates hold no missing values, so they carry no _FillValue.
    encoding: dict[str, dict[str, Any]] = {str(name): {"_FillValue": None} for name in out.coords}
    if compress:
        for name, var in out.data_vars.items():
            if var.dtype.kind in "fiu" and var.ndim > 0:
                encoding.setdefault(str(name), {}).update(zlib=True, complevel=4)
    with atomic_path(path) as tmp:
        out.to_netcdf(tmp, engine="netcdf4", format="NETCDF4", encoding=encoding)
