"""Benchmark of the slow flow against the fast ROM; the same as ``vivgym bench slowflow --json``.

Run: ``python benchmarks/bench_slowflow.py``. Ratios are measured in one run.
"""

import json

from vivgym.bench import bench_slowflow

if __name__ == "__main__":
    print(json.dumps(bench_slowflow(), indent=2))
