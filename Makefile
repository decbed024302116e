# vprun: two commands get you from a fresh clone to a full run and the tests.
#   make run    create .venv (if absent), install the lock and the package, run snakemake -c2
#   make test   the same environment, then pytest
#   make test-fast  unit tests only (no Snakemake runs), under a minute
#   make demo   the small config (tests/configs/small.yaml) end to end, a few minutes
#   make lint   ruff check, ruff format --check, snakefmt --check, snakemake --lint
#   make slurm-env  add the SLURM executor plugin (environment-lock-slurm.txt) for cluster runs
#   make numba-cache  compile the numba kernels into the environment's numba cache (run, test, demo do it)
PYTHON ?= python3.11
VENV   ?= .venv
BIN     = $(VENV)/bin
STAMP   = $(VENV)/.installed

.PHONY: run test test-fast demo lint report lock clean slurm-env numba-cache

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

# pip shows what it collects and installs, with progress bars (the lock takes a minute or two)
PIP_INSTALL = $(BIN)/python -m pip install --progress-bar on --no-input

$(STAMP): environment-lock.txt pyproject.toml | $(BIN)/python
	@echo "== installing the pinned environment into $(VENV) (environment-lock.txt)"
	$(PIP_INSTALL) --upgrade pip
	$(PIP_INSTALL) -r environment-lock.txt
	$(PIP_INSTALL) --no-deps -e .
	# refuse YTE config files before Snakemake's front end evaluates them (src/vprun/_config_guard.py)
	$(BIN)/python -m vprun._config_guard --install
	touch $(STAMP)
	@echo "== environment ready"

# Cluster execution: the SLURM executor plugin, kept out of the main lock because it runs
# `scontrol show config` whenever Snakemake starts (a ~10 s wait without a reachable controller).
SLURM_STAMP = $(VENV)/.installed-slurm
$(SLURM_STAMP): environment-lock-slurm.txt $(STAMP)
	$(PIP_INSTALL) -r environment-lock-slurm.txt -c environment-lock.txt
	touch $(SLURM_STAMP)

slurm-env: $(SLURM_STAMP)

# The environment's numba cache (<venv>/numba-cache, see workflow/rules/common.smk): the TSLIP kernels
# and the synthetic generator's integrator compiled once per environment (about 20 CPU-s), so that a
# clean build of results/ loads them. Refilled when their source changes; `rm -rf $(VENV)/numba-cache`
# makes every build compile into .numba-cache/.
NUMBA_CACHE = $(VENV)/numba-cache
NUMBA_STAMP = $(NUMBA_CACHE)/.filled
NUMBA_SOURCES = src/vprun/tslip/kernels.py src/vprun/synthetic/dop853.py src/vprun/synthetic/dynamics.py
NUMBA_FILL = from vprun.tslip.engine import compile_kernels; compile_kernels(); \
	from vprun.synthetic.dop853 import compile_kernels; compile_kernels()
$(NUMBA_STAMP): $(NUMBA_SOURCES) $(STAMP)
	@echo "== compiling the numba kernels into $(NUMBA_CACHE) (numba's cache for every build of this environment)"
	mkdir -p $(NUMBA_CACHE)
	NUMBA_CACHE_DIR="$(abspath $(NUMBA_CACHE))" $(BIN)/python -c "$(NUMBA_FILL)"
	touch $(NUMBA_STAMP)

numba-cache: $(NUMBA_STAMP)

# run: the whole workflow, then the HTML report; the last line is the reproduction summary.
run: $(STAMP) $(NUMBA_STAMP)
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/snakemake -c2 --workflow-profile workflow/profiles/default
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/snakemake -c2 --workflow-profile workflow/profiles/default --report results/report.html
	@cat results/reproduction/summary.txt

test: $(STAMP) $(NUMBA_STAMP)
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/python -m pytest

# Unit tests only: every test that runs Snakemake is marked integration, workflow or slurm.
test-fast: $(STAMP)
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/python -m pytest -m "not integration and not workflow and not slurm"

# The small configuration end to end, into results/ like `make run`.
demo: $(STAMP) $(NUMBA_STAMP)
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/snakemake -c2 --workflow-profile workflow/profiles/default \
		--configfile config/config.yaml tests/configs/small.yaml

SMK_FILES = Snakefile $(wildcard workflow/rules/*.smk)

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/snakefmt --check $(SMK_FILES)
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/snakemake --lint

report: $(STAMP) $(NUMBA_STAMP)
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/snakemake -c2 --workflow-profile workflow/profiles/default --report results/report.html

# Regenerate the pinned lock from requirements.in (needs uv: pip install uv).
lock:
	uv pip compile requirements.in --python-version 3.11 -o environment-lock.txt
	uv pip compile requirements-slurm.in -c environment-lock.txt --python-version 3.11 -o environment-lock-slurm.txt

clean:
	rm -rf results logs .snakemake .numba-cache
