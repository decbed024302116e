"""Generation time of the synthetic dataset (target: paper scale well under a minute on one core).

Usage: .venv/bin/python benchmarks/bench_synthetic.py [paper|small] [out_dir]
Prints the wall time and the generator's summary (R^2 range of the noise-free
lines, largest LS-VP residual of the shaped scatter).
"""

import sys
import tempfile
import time

from vprun.synthetic import SyntheticSettings, generate_dataset


def main() -> None:
    scale = sys.argv[1] if len(sys.argv) > 1 else "paper"
    out = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="vprun_synthetic_")
    start = time.perf_counter()
    summary = generate_dataset(out, settings=SyntheticSettings(scale=scale))
    elapsed = time.perf_counter() - start
    print(f"scale={scale} out={out} time_s={elapsed:.1f}")
    for key, value in summary.items():
        print(f"  {key} = {value}")


if __name__ == "__main__":
    main()
