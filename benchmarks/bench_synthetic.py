"""Generation time of the synthetic dataset (issue 14, item 4: the generator leads the clean build).

Usage: .venv/bin/python benchmarks/bench_synthetic.py [paper|small] [out_dir] [--workers N]
Prints the CPU time (this process and its workers), the wall time, the 1-minute load average
before and after (the machine is shared; CPU time is the figure that load changes least), a
SHA-256 digest of the folder (file names and bytes: two runs, and any number of workers, must
give the same digest) and the generator's summary (R^2 range of the noise-free lines, largest
LS-VP residual of the shaped scatter). The first run in a fresh NUMBA_CACHE_DIR includes
compiling the stance integrator (its time is printed as ``first_stance_s``). ``--workers``
defaults to 2, the ``threads`` of rule generate_synthetic.
"""

import argparse
import hashlib
import os
import resource
import tempfile
import time
from pathlib import Path


def folder_digest(root: Path) -> str:
    """SHA-256 over the relative path and bytes of every file under ``root``, in sorted order."""
    h = hashlib.sha256()
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        h.update(path.relative_to(root).as_posix().encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def _cpu_s() -> float:
    """CPU time (s) of this process and of its finished children (the forked workers)."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scale", nargs="?", default="paper", choices=("paper", "small"))
    parser.add_argument("out_dir", nargs="?", default=None)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    out = args.out_dir or tempfile.mkdtemp(prefix="vprun_synthetic_")
    load0 = os.getloadavg()[0]
    cpu0, start = _cpu_s(), time.perf_counter()
    from vprun.synthetic import SyntheticSettings, generate_dataset
    from vprun.synthetic.dop853 import compile_kernels

    imported = time.perf_counter()
    compile_kernels()
    compiled = time.perf_counter()
    summary = generate_dataset(
        out, settings=SyntheticSettings(scale=args.scale), workers=args.workers
    )
    cpu, elapsed = _cpu_s() - cpu0, time.perf_counter() - start
    print(
        f"scale={args.scale} workers={args.workers} out={out} cpu_s={cpu:.1f} wall_s={elapsed:.1f} "
        f"(imports {imported - start:.1f} s, first_stance_s {compiled - imported:.1f}) "
        f"load_1min={load0:.2f}->{os.getloadavg()[0]:.2f}"
    )
    print(f"  digest = {folder_digest(Path(out))}")
    for key, value in summary.items():
        print(f"  {key} = {value}")


if __name__ == "__main__":
    main()
