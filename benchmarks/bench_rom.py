"""Benchmark of the ROM integrators; the same as ``vivgym bench rom --json``.

Run: ``python benchmarks/bench_rom.py``. Ratios are measured in one run (the machines are noisy).
"""

import json

from vivgym.bench import bench_rom

if __name__ == "__main__":
    print(json.dumps(bench_rom(), indent=2))
