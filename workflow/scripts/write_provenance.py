"""Write results/provenance.json (thin adapter; the record names no dataset location)."""

import logging

from vprun.logs import script_logging
from vprun.outputs import write_json
from vprun.provenance import provenance_record

with script_logging(snakemake.log[0]):
    local_path = (dict(snakemake.params.config).get("data") or {}).get("local_path")
    if local_path is not None:
        logging.getLogger("vprun").info("dataset read from data.local_path = %r", str(local_path))
    record = provenance_record(snakemake.params.config, data_manifest=snakemake.input.data_manifest)
    write_json(record, snakemake.output[0])
