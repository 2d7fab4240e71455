"""Where the time of a slow-flow vector env step goes: decisions, resets, Python.

Run: ``python benchmarks/profile_vector_env.py [--copies 1024]``. One run, best of several
repeats of each part (the machines are noisy); prints JSON. The parts, per step of the vector
env with random actions for every copy:

- ``decisions_ms``: the compiled decision of every copy (``engine._decide``);
- ``step_ms``: a whole ``VectorEnv.step`` without resets; ``python_ms`` is the difference;
- ``reset_ms``: resetting every copy (wind and noise draws, warm-up), and
  ``reset_per_step_ms`` that cost spread over an episode (``episode_steps + 1`` steps, as the
  copies reset together at the ``NEXT_STEP`` autoreset).
"""

import argparse
import json
import time

import gymnasium as gym
import numpy as np

import vivgym


def _best(fn, repeats: int) -> float:
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return float(best)


def profile(copies: int = 1024, seed: int = 0) -> dict[str, float]:
    vec = gym.make_vec(vivgym.ENV_IDS[1], num_envs=copies,
                       vectorization_mode="vector_entry_point")
    engine = vec.engine
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1.0, 1.0, (20, copies, engine.mapping.action_size))
    actions32 = actions.astype(np.float32)
    vec.reset(seed=seed)
    for a in actions32[:5]:  # compile, and leave the warm-up state
        vec.step(a)
    rows = np.arange(copies)

    def decisions() -> None:
        for a in actions:
            engine._decide(a)

    def steps() -> None:
        for a in actions32:
            vec.step(a)

    decide = _best(decisions, 7) / len(actions)
    reset = _best(lambda: engine.reset(rows, vec._rngs), 5)
    engine.reset(rows, vec._rngs)
    step = _best(steps, 7) / len(actions)
    per_episode = engine.config.episode_steps + 1
    total = step + reset / per_episode
    return {
        "copies": copies,
        "decisions_ms": 1e3 * decide,
        "step_ms": 1e3 * step,
        "python_ms": 1e3 * (step - decide),
        "reset_ms": 1e3 * reset,
        "reset_per_step_ms": 1e3 * reset / per_episode,
        "estimated_env_steps_per_s": copies / total,
    }


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--copies", type=int, default=1024)
    args = parser.parse_args()
    print(json.dumps(profile(args.copies), indent=2))
