"""CPU time of every Python process of a benchmarked build (bench_pipeline.py puts this on PYTHONPATH).

At exit each process appends one JSON line to the file named by ``VPRUN_JOB_CPU_LOG``: its
command line (the job script's name for a Snakemake job), the rule of a Snakemake script job
(``rule``, else null), start and end (epoch s), its own CPU time (user + system, s) and that of
the child processes it waited for (``children_cpu_s``: e.g. the forked workers of a job).
Without the variable it does nothing. Not part of the pipeline: only the
benchmark sets the variable, and the records go to a temporary folder.
"""

import atexit
import json
import os
import resource
import sys
import time

_START = time.time()


def _record() -> None:
    path = os.environ.get("VPRUN_JOB_CPU_LOG")
    if not path:
        return
    usage = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    job = getattr(sys.modules.get("__main__"), "snakemake", None)  # a script job's object
    line = {
        "argv": sys.argv[:2],
        "rule": getattr(job, "rule", None),
        "start": _START,
        "end": time.time(),
        "cpu_s": usage.ru_utime + usage.ru_stime,
        "children_cpu_s": children.ru_utime + children.ru_stime,
    }
    with open(path, "a", encoding="utf-8") as fh:
        fh.write(json.dumps(line) + "\n")


if os.environ.get("VPRUN_JOB_CPU_LOG"):
    atexit.register(_record)
