"""Where the time of a slow-flow vector env step goes: decisions, resets, Python.

Run: ``python benchmarks/profile_vector_env.py [--copies 1024]``; prints JSON
(:func:`vivgym.bench.profile_vector_env` documents the parts). One run, best of several
repeats of each part (the machines are noisy).
"""

import argparse
import json

from vivgym.bench import profile_vector_env

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--copies", type=int, default=1024)
    args = parser.parse_args()
    print(json.dumps(profile_vector_env(args.copies), indent=2))
