"""Parsing the workflow stays light (issue 14, item 6: a no-op `snakemake` call in under 2 s).

Every `snakemake` call, a no-op or `--summary` included, parses the Snakefile and the rule files,
and so imports what they import at parse time. Those modules must not load the scientific stack
(pandas alone costs a quarter of a second of CPU, numba and scipy a second and more); the jobs
import it for themselves. The one exception is `vprun.io.dataset`, imported only for
``data.source: local``, whose dataset tables are read and checked at parse time.
"""

from __future__ import annotations

import re
import subprocess
import sys

from helpers.project import ROOT

#: Imported by the rule files only where the data source needs them at parse time.
LOCAL_SOURCE_ONLY = {"vprun.io.dataset"}
#: What parse time must not load (numpy is no longer here: Snakemake itself imports it).
HEAVY = ("pandas", "xarray", "scipy", "numba", "matplotlib", "ezc3d", "netCDF4", "pingouin")

_IMPORT = re.compile(r"^\s*(?:from\s+(vprun[\w.]*)\s+import|import\s+(vprun[\w.]*))", re.M)


def _parse_time_modules() -> set[str]:
    files = [ROOT / "Snakefile", *sorted((ROOT / "workflow" / "rules").glob("*.smk"))]
    modules = set()
    for path in files:
        for match in _IMPORT.finditer(path.read_text(encoding="utf-8")):
            modules.add(match.group(1) or match.group(2))
    return modules


def test_the_rule_files_import_vprun_modules_at_parse_time():
    modules = _parse_time_modules()
    # the scan finds the imports it guards (a rename of the directive would otherwise pass silently)
    assert {"vprun.config", "vprun.studies.settings", "vprun.reproduction.claims"} <= modules
    assert LOCAL_SOURCE_ONLY <= modules


def test_parse_time_imports_load_no_scientific_stack():
    modules = sorted(_parse_time_modules() - LOCAL_SOURCE_ONLY)
    code = (
        "import importlib, sys\n"
        f"for name in {modules!r}:\n"
        "    importlib.import_module(name)\n"
        f"print(' '.join(m for m in {HEAVY!r} if m in sys.modules))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == [], f"parse-time imports {modules} load {proc.stdout.split()}"
