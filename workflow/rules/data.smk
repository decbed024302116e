# Stage: data. Where the contract dataset comes from (data.source), and the trial sheet.
#   synthetic  rule generate_synthetic writes results/dataset/ (subjects.csv, trials.csv, one C3D per
#              trial in a folder per subject, ground_truth.csv, ground_truth_subjects.csv)
#   local      the folder data.local_path, checked against the data contract (docs/data-contract.md) at parse time
#   figshare   the figshare rules (below) write results/dataset/ (completion target results/dataset/trials.csv)
# Then rule trial_sheet validates subjects.csv and trials.csv against workflow/schemas/ and writes
# results/data/trial_sheet.csv (drives the per-subject wildcards) and results/data/dataset_manifest.csv.
#
# Helpers for the other stages: per_subject(pattern) (the input files of every subject), SUBJECTS,
# TRIAL_SHEET, DATASET_DIR, DATA_MANIFEST. For figshare the subjects are known only after the
# download: adapt_figshare is a checkpoint, per_subject() returns an input function that asks it,
# and one `snakemake -c2` downloads, adapts and analyses (SUBJECTS stays empty at parse time).


TRIAL_SHEET = "results/data/trial_sheet.csv"
DATA_MANIFEST = "results/data/dataset_manifest.csv"
DATA_SOURCE = config["data"]["source"]

if DATA_SOURCE == "synthetic":
    from vprun.synthetic.spec import SyntheticSettings as _SyntheticSettings
    from vprun.synthetic.spec import trial_list as _synthetic_trial_list

    DATASET_DIR = "results/dataset"
    _SYNTHETIC_TRIALS = _synthetic_trial_list(_SyntheticSettings.from_config(config["synthetic"]))
    SUBJECTS = sorted({row[0] for row in _SYNTHETIC_TRIALS})
    DATASET_FILES = [f"{DATASET_DIR}/{row[3]}" for row in _SYNTHETIC_TRIALS]

    # Registered before the rule: snakefmt cannot parse a statement after a rule inside an
    # if-branch that an elif/else follows.
    register_targets(f"{DATASET_DIR}/ground_truth.csv", f"{DATASET_DIR}/ground_truth_subjects.csv")

    rule generate_synthetic:
        output:
            subjects=f"{DATASET_DIR}/subjects.csv",
            trials=f"{DATASET_DIR}/trials.csv",
            truth=f"{DATASET_DIR}/ground_truth.csv",
            truth_subjects=f"{DATASET_DIR}/ground_truth_subjects.csv",
            c3d=DATASET_FILES,
        log:
            log_path("data/generate_synthetic"),
        # the critical path of a clean build (data -> trial sheet -> preprocessing -> VP -> stats) first
        priority: 10
        conda:
            CONDA_ENV
        # forked workers, one trial each at a time; the dataset's bytes do not depend on their number
        threads: 2
        params:
            synthetic=config["synthetic"],
        script:
            "../scripts/data_generate_synthetic.py"

elif DATA_SOURCE == "local":
    # imported here: vprun.io.dataset loads pandas, which the other sources do not need at parse time
    from vprun.io.dataset import DatasetError as _DatasetError
    from vprun.io.dataset import check_dataset as _check_dataset
    from vprun.io.dataset import validate_tables as _validate_tables

    DATASET_DIR = str(config["data"]["local_path"]).rstrip("/")
    try:
        # A trial file listed in trials.csv but missing is not fatal: the trial sheet marks it
        # (file_exists) and the analysis records it in results/exp/excluded_trials.csv.
        _LOCAL_TABLES = _check_dataset(DATASET_DIR, require_files=False)
        # Ids become wildcards and file names: check every row now, not only in rule trial_sheet.
        _validate_tables(
            _LOCAL_TABLES,
            subjects_schema=project_file("workflow/schemas/subjects.schema.yaml"),
            trials_schema=project_file("workflow/schemas/trials.schema.yaml"),
        )
    except _DatasetError as _exc:
        raise WorkflowError(
            f"data.source is local, data.local_path = {DATASET_DIR!r}: {_exc}"
        ) from None
    SUBJECTS = sorted(_LOCAL_TABLES.subjects["subject"])
    DATASET_FILES = [
        f"{DATASET_DIR}/{f}"
        for f in _LOCAL_TABLES.trials["file"]
        if f not in _LOCAL_TABLES.missing_files
    ]

else:  # figshare: results/dataset/ comes from checkpoint adapt_figshare (below)
    DATASET_DIR = "results/dataset"
    SUBJECTS = []  # known after the download: use per_subject()
    DATASET_FILES = []


rule trial_sheet:
    input:
        subjects=f"{DATASET_DIR}/subjects.csv",
        trials=f"{DATASET_DIR}/trials.csv",
        c3d=DATASET_FILES,
        # The schemas are inputs (not params): a path from workflow.source_path() may point
        # into Snakemake's source cache and change between invocations.
        subjects_schema=project_file("workflow/schemas/subjects.schema.yaml"),
        trials_schema=project_file("workflow/schemas/trials.schema.yaml"),
    output:
        sheet=TRIAL_SHEET,
        manifest=DATA_MANIFEST,
    log:
        log_path("data/trial_sheet"),
    # the critical path of a clean build (data -> trial sheet -> preprocessing -> VP -> stats) first
    priority: 10
    localrule: True
    conda:
        CONDA_ENV
    script:
        "../scripts/data_trial_sheet.py"


register_targets(TRIAL_SHEET, DATA_MANIFEST)


# --- data from figshare ------------------------------------------------------------------------
# Stage: data from figshare (rules exist only when data.source is figshare).
#   download_figshare  lists/downloads and md5-verifies every file -> data/raw/figshare/MANIFEST.csv
#                      (files in data/raw/figshare/files/; a rerun skips verified files)
#   adapt_figshare     converts the download into the contract folder results/dataset/
#                      (completion target results/dataset/trials.csv, written last)
# See config/README.md, "Data from figshare".
FIGSHARE_DIR = "data/raw/figshare"
FIGSHARE_MANIFEST = f"{FIGSHARE_DIR}/MANIFEST.csv"

if config["data"]["source"] == "figshare":
    FIGSHARE_CONFIG = config["data"].get("figshare", {})

    # The registry CSV is an input only when the private link (not an article id) is used.
    FIGSHARE_REGISTRY = (
        [FIGSHARE_CONFIG.get("registry", "data/figshare_registry.csv")]
        if FIGSHARE_CONFIG.get("article_id") is None
        and not FIGSHARE_CONFIG.get("doi")
        and FIGSHARE_CONFIG.get("private_link")
        else []
    )

    rule download_figshare:
        input:
            registry=FIGSHARE_REGISTRY,
        output:
            manifest=FIGSHARE_MANIFEST,
        log:
            log_path("download_figshare"),
        # Compute nodes of a cluster often have no internet: download on the submit host.
        localrule: True
        params:
            figshare=FIGSHARE_CONFIG,
        script:
            "../scripts/download_figshare.py"

    # A checkpoint: the subjects (and so the per-subject jobs) are known once it has run.
    checkpoint adapt_figshare:
        input:
            manifest=FIGSHARE_MANIFEST,
        output:
            trials="results/dataset/trials.csv",
            subjects="results/dataset/subjects.csv",
        log:
            log_path("adapt_figshare"),
        params:
            adapter=FIGSHARE_CONFIG.get("adapter", "drama2020"),
            zip_limits={
                k: FIGSHARE_CONFIG[k]
                for k in ("max_member_bytes", "max_compression_ratio")
                if k in FIGSHARE_CONFIG
            },
        script:
            "../scripts/adapt_figshare.py"
