"""Generate the synthetic contract dataset folder (thin adapter for rule generate_synthetic)."""

import logging
from pathlib import Path

from vprun.logs import script_logging
from vprun.synthetic import SyntheticSettings, generate_dataset

with script_logging(snakemake.log[0]):
    log = logging.getLogger("vprun")
    settings = SyntheticSettings.from_config(snakemake.params.synthetic)
    out_dir = Path(snakemake.output.trials).parent
    summary = generate_dataset(out_dir, settings=settings, workers=snakemake.threads)
    for key, value in summary.items():
        log.info("%s = %s", key, value)
