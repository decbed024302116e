"""Download and md5-verify the figshare files; write data/raw/figshare/MANIFEST.csv last."""

import logging
from pathlib import Path

from vprun.io.figshare import FigshareSettings, download_figshare
from vprun.logs import script_logging

with script_logging(snakemake.log[0]):
    # vprun logs every file and its progress; pooch's own lines would go to the console.
    logging.getLogger("pooch").setLevel(logging.WARNING)
    manifest = Path(snakemake.output.manifest)
    settings = FigshareSettings.from_config(dict(snakemake.params.figshare))
    download_figshare(settings, manifest.parent, manifest=manifest)
