"""The verdict table on the paper's recovery claim (results/tables/recovery_claims.{csv,md})."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_csv, write_text
from vprun.settings import ClaimsSettings
from vprun.studies.claims import claims_verdict, recovery_claims_table, render_claims_markdown

with script_logging(snakemake.log[0]) as log:
    claims = ClaimsSettings.from_config(snakemake.params.sim["claims"])
    with xr.open_dataset(snakemake.input.scan) as ds:
        table = recovery_claims_table(ds.load(), claims)
    verdict = claims_verdict(table, claims)
    log.info("verdict: %s", verdict)
    write_csv(table, snakemake.output.csv)
    write_text(render_claims_markdown(table, verdict), snakemake.output.md)
