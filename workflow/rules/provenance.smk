# Provenance record and checksum manifest of everything under results/.


rule provenance:
    input:
        data_manifest=DATA_MANIFEST,
    output:
        "results/provenance.json",
    params:
        config=config,
    log:
        log_path("provenance"),
    script:
        "../scripts/write_provenance.py"


rule manifest:
    input:
        FINAL_TARGETS,
        "results/provenance.json",
    output:
        "results/MANIFEST.sha256",
    log:
        log_path("manifest"),
    script:
        "../scripts/write_manifest.py"
