# Software environment of every rule, for `snakemake --sdm conda`. It installs the
# same pinned packages as `make run` (environment-lock.txt) into Python 3.11, plus vprun itself.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r ../../environment-lock.txt
      - -e ../..
