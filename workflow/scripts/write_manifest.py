"""Write results/MANIFEST.sha256 over every file under results/ (thin adapter)."""

import logging
from pathlib import Path

from vprun.logs import script_logging
from vprun.provenance import write_manifest

with script_logging(snakemake.log[0]):
    out = Path(snakemake.output[0])
    n = write_manifest(out.parent, out)
    logging.getLogger("vprun").info("manifest lists %d files", n)
