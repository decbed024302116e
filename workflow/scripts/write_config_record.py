"""Write the effective (merged and validated) configuration to results/config.yaml."""

import yaml

from vprun.logs import script_logging
from vprun.outputs import write_text

with script_logging(snakemake.log[0]):
    write_text(yaml.safe_dump(dict(snakemake.params.config), sort_keys=True), snakemake.output[0])
