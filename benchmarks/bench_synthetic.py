"""Generation time of the synthetic dataset (issue 14, item 4: the generator leads the clean build).

Usage: .venv/bin/python benchmarks/bench_synthetic.py [paper|small] [out_dir]
Prints the CPU and wall time, the 1-minute load average before and after (the machine is shared;
CPU time is the figure that load changes least), a SHA-256 digest of the folder (file names and
bytes: two runs, or the compiled and the reference path, must give the same digest) and the
generator's summary (R^2 range of the noise-free lines, largest LS-VP residual of the shaped
scatter). The first run in a fresh NUMBA_CACHE_DIR includes compiling the stance right-hand side.
"""

import hashlib
import os
import sys
import tempfile
import time
from pathlib import Path

from vprun.synthetic import SyntheticSettings, generate_dataset


def folder_digest(root: Path) -> str:
    """SHA-256 over the relative path and bytes of every file under ``root``, in sorted order."""
    h = hashlib.sha256()
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        h.update(path.relative_to(root).as_posix().encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def main() -> None:
    scale = sys.argv[1] if len(sys.argv) > 1 else "paper"
    out = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="vprun_synthetic_")
    load0 = os.getloadavg()[0]
    cpu0, start = time.process_time(), time.perf_counter()
    summary = generate_dataset(out, settings=SyntheticSettings(scale=scale))
    cpu, elapsed = time.process_time() - cpu0, time.perf_counter() - start
    print(
        f"scale={scale} out={out} cpu_s={cpu:.1f} wall_s={elapsed:.1f} "
        f"load_1min={load0:.2f}->{os.getloadavg()[0]:.2f}"
    )
    print(f"  digest = {folder_digest(Path(out))}")
    for key, value in summary.items():
        print(f"  {key} = {value}")


if __name__ == "__main__":
    main()
