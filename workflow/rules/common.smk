# Helpers shared by all stages. Validation happens here, at parse time, so a
# bad config stops the run before any job is scheduled.
try:
    from vprun.config import check_config_files, validate_config
except ModuleNotFoundError as exc:  # pragma: no cover - message for a user
    raise WorkflowError(
        "the vprun package is not installed in this environment; run "
        "'pip install -r environment-lock.txt && pip install -e .' (or 'make run')"
    ) from exc

# No YTE, bounded size (the Snakefile checks the project's file before reading it; this also covers
# a Snakefile that includes common.smk after its own configfile: directive).
check_config_files([*workflow.configfiles, *workflow.overwrite_configfiles])
validate_config(config, workflow.source_path("../schemas/config.schema.yaml"))

# numba's on-disk cache: the warm-up job (rule numba_warmup) compiles the TSLIP kernels once, every
# later job (local or on a cluster node) loads them. Jobs inherit the variable. The cache is the
# environment's, <venv>/numba-cache, where `make` filled it when it installed the environment (so a
# clean build of results/ loads the kernels compiled then); else .numba-cache inside the project.
# A NUMBA_CACHE_DIR set by the caller wins.
import os as _os
import sys as _sys

ENV_NUMBA_CACHE = _os.path.join(_sys.prefix, "numba-cache")
NUMBA_CACHE_DIR = _os.environ.setdefault(
    "NUMBA_CACHE_DIR",
    ENV_NUMBA_CACHE if _os.path.isdir(ENV_NUMBA_CACHE) else _os.path.abspath(".numba-cache"),
)
NUMBA_WARMUP = ".numba-cache/tslip_kernels.compiled"

# The project folder (where the Snakefile lives) and a path into it, relative to the working
# directory when possible: input files such as the schemas keep a stable name across invocations,
# and the workflow runs when started with -s from another directory.
from pathlib import Path as _Path

_PROJECT_DIR = _Path(workflow.basedir)


def project_file(rel):
    """A file of the project (schemas, registry), named relative to the working directory."""
    path = _PROJECT_DIR / rel
    try:
        return _os.path.relpath(path)
    except ValueError:  # another drive (Windows)
        return str(path)


# Every stage registers the files that make up its results here; the manifest
# (provenance.smk) depends on all of them, and `rule all` on the manifest.
FINAL_TARGETS = []


def register_targets(*paths):
    """Add final outputs of a stage to the manifest's inputs.

    Each item is a path, a list of paths, or an input function (e.g. from per_subject() for
    figshare, evaluated after the download).
    """
    for path in paths:
        if isinstance(path, list | tuple):
            FINAL_TARGETS.extend(path)
        else:
            FINAL_TARGETS.append(path)
    return list(paths)


def log_path(name):
    """Log files live outside results/ so that the manifest stays reproducible."""
    return f"logs/{name}.log"


# The pinned software of every rule, for `snakemake --sdm conda` (make run installs
# the same lock into .venv). Paths in `conda:` are relative to the .smk file.
CONDA_ENV = "../envs/vprun.yaml"


# --- subjects (data stage) -----------------------------------------------------------------------
# data.smk sets DATA_SOURCE and SUBJECTS; for figshare the subjects are known after the download.


def figshare_dataset():
    """Subjects and trial files of the adapted figshare download (after checkpoint adapt_figshare)."""
    trials = checkpoints.adapt_figshare.get().output.trials
    import pandas as pd

    folder = _Path(trials).parent
    subjects = pd.read_csv(folder / "subjects.csv", dtype=str, keep_default_na=False)["subject"]
    files = pd.read_csv(trials, dtype=str, keep_default_na=False)["file"]
    return sorted(subjects), [f"{folder.as_posix()}/{f}" for f in files]


def per_subject(pattern):
    """``pattern`` (with ``{subject}``) expanded over the dataset's subjects, as an input.

    A list for the synthetic and local sources; for figshare an input function evaluated after
    the download (checkpoint adapt_figshare).
    """
    if DATA_SOURCE != "figshare":
        return expand(pattern, subject=SUBJECTS)
    return lambda wildcards: expand(pattern, subject=figshare_dataset()[0])


def batched_or_per_subject(pattern):
    """Outputs of a job for all subjects (known at parse time), else ``pattern`` with ``{subject}``.

    For the synthetic and local sources the list of every subject's file; for figshare the
    pattern itself, so that one job per subject runs after the download.
    """
    if DATA_SOURCE != "figshare":
        return expand(pattern, subject=SUBJECTS)
    return pattern


# --- the manifest's files (provenance.smk) -------------------------------------------------------
from snakemake.io import apply_wildcards as _apply_wildcards


def _dag_outputs(targets):
    """Every output under results/ of the jobs that make ``targets`` (static inputs followed).

    A path is made by the first rule (in the order of the workflow) with a product that matches it,
    as Rule.is_producer() decides; products without wildcards are looked up by name (one dict
    instead of a pattern per product: the generator alone has 500 outputs; such a path has no
    wildcards), only those with wildcards matched as patterns.
    """
    rules_ = [r for r in workflow.rules if r.name not in ("all", "manifest")]
    static, patterns = {}, []  # path -> index of its first rule; (index, product) with wildcards
    for index, r in enumerate(rules_):
        for product in r.products():
            if product.contains_wildcard():
                patterns.append((index, product))
            else:
                static.setdefault(str(product), index)
    seen, outputs, queue = set(), set(), [str(t) for t in targets]
    while queue:
        path = queue.pop()
        # an output already listed belongs to a job already followed (its inputs are queued):
        # the dataset's C3D files would otherwise each search the generator's 500 outputs again
        if path in seen or path in outputs:
            continue
        seen.add(path)
        first, wildcards = static.get(path, len(rules_)), {}
        for index, product in patterns:
            if index >= first:
                break
            if product.match(path):
                first, wildcards = index, None
                break
        if first == len(rules_):
            continue
        r = rules_[first]
        if wildcards is None:  # a pattern matched (a name of the rule's own has no wildcards)
            wildcards = r.get_wildcards(path)
        outputs.update(_apply_wildcards(str(o), wildcards) for o in r.output)
        queue.extend(_apply_wildcards(str(i), wildcards) for i in r.input if isinstance(i, str))
    return sorted(o for o in outputs if o.startswith("results/") and o != "results/MANIFEST.sha256")


def _manifest_files(wildcards=None):
    """What the manifest lists (its inputs): every output of the DAG under results/ (see provenance.smk)."""
    targets = ["results/provenance.json", "results/config.yaml"]
    for target in FINAL_TARGETS:
        targets.extend(target(wildcards) if callable(target) else [target])
    files = _dag_outputs(targets)
    if DATA_SOURCE == "figshare":  # the adapted C3D files, known after the download
        files = sorted({*files, *figshare_dataset()[1]})
    return files
