# Stage: data (rules are added by the issue that builds this stage).
DATA_MANIFEST = "results/data/dataset_manifest.csv"
