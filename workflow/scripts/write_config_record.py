"""Write the effective (merged and validated) configuration to results/config.yaml.

The record names no dataset location (vprun.provenance.recorded_config): a local dataset is
identified by its data manifest; where it lives goes to this job's log only.
"""

import logging

import yaml

from vprun.logs import script_logging
from vprun.outputs import write_text
from vprun.provenance import recorded_config

with script_logging(snakemake.log[0]):
    config = dict(snakemake.params.config)
    local_path = (config.get("data") or {}).get("local_path")
    if local_path is not None:
        logging.getLogger("vprun").info(
            "data.local_path = %r (recorded in results/config.yaml by the data manifest, not the path)",
            str(local_path),
        )
    write_text(yaml.safe_dump(recorded_config(config), sort_keys=True), snakemake.output[0])
