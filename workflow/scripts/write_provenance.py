"""Write results/provenance.json (thin adapter)."""

from vprun.logs import script_logging
from vprun.outputs import write_json
from vprun.provenance import provenance_record

with script_logging(snakemake.log[0]):
    record = provenance_record(snakemake.params.config, data_manifest=snakemake.input.data_manifest)
    write_json(record, snakemake.output[0])
