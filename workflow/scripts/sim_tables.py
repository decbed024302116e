"""Table 2 and the step-down tables (CSV, Markdown, LaTeX)."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_csv, write_text
from vprun.tslip.packing import (
    stepdown_per_step_table,
    stepdown_recovery_table,
    table2,
    table2_latex,
)

with script_logging(snakemake.log[0]):
    with xr.open_dataset(snakemake.input.base) as ds:
        t2 = table2(ds.load())
    write_csv(t2, snakemake.output.table2_csv)
    shown = t2.assign(value=[f"{v:.4g}" for v in t2["value"]])
    write_text(shown.to_markdown(index=False) + "\n", snakemake.output.table2_md)
    write_text(table2_latex(t2), snakemake.output.table2_tex)
    with xr.open_dataset(snakemake.input.stepdown) as ds:
        ds = ds.load()
    write_csv(stepdown_per_step_table(ds), snakemake.output.per_step)
    write_csv(stepdown_recovery_table(ds), snakemake.output.recovery)
