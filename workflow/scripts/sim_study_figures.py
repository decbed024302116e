"""One figure of the studies (wildcard figure), PNG and PDF."""

import pandas as pd
import xarray as xr

from vprun.logs import script_logging
from vprun.plotting import save_figure
from vprun.settings import ClaimsSettings, StepdownSettings
from vprun.studies.figures import make_figure

with script_logging(snakemake.log[0]):
    data = {}
    for key in snakemake.input.keys():  # only the files this figure plots
        path = snakemake.input[key]
        if path.endswith(".csv"):
            data[key] = pd.read_csv(path)
        else:
            with xr.open_dataset(path) as ds:
                data[key] = ds.load()
    sim = snakemake.params.sim
    fig = make_figure(
        snakemake.params.figure,
        stepdown_settings=StepdownSettings.from_config(sim["stepdown"]),
        claims_settings=ClaimsSettings.from_config(sim["claims"]) if "claims" in sim else None,
        **data,
    )
    save_figure(fig, [snakemake.output.png, snakemake.output.pdf])
