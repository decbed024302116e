"""Download and md5-verify the figshare files; write data/raw/figshare/MANIFEST.csv last."""

import logging
from pathlib import Path

from vprun.io.figshare import download_figshare
from vprun.logs import script_logging

with script_logging(snakemake.log[0]):
    # vprun logs every file and its progress; pooch's own lines would go to the console.
    logging.getLogger("pooch").setLevel(logging.WARNING)
    manifest = Path(snakemake.output.manifest)
    download_figshare(dict(snakemake.params.figshare), manifest.parent, manifest=manifest)
