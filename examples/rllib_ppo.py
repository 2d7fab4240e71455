"""Train Ray RLlib PPO on the vivgym environments with remote env runners.

Each env runner is a separate process that never imported vivgym, so the environments are
registered with Ray Tune through :func:`vivgym.workers.register_rllib_envs` (an env creator
that imports vivgym in the worker) instead of being passed to RLlib as plain Gymnasium IDs.

Needs Ray RLlib: ``pip install "vivgym[ray]"``. Run::

    python examples/rllib_ppo.py --iterations 2 --env-runners 1
    python examples/rllib_ppo.py --env-id vivgym/ConductorVIVSlowFlow-v0 --config adaptive
"""

from __future__ import annotations

import argparse
import time

from vivgym import ENV_IDS
from vivgym.workers import register_rllib_envs


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=2, help="PPO iterations per env")
    parser.add_argument("--env-runners", type=int, default=1,
                        help="remote env-runner processes (0: sample in the driver)")
    parser.add_argument("--env-id", nargs="+", default=list(ENV_IDS), choices=ENV_IDS,
                        help="environments to train on (default: both)")
    parser.add_argument("--config", default=None,
                        help='env config file or name under configs/envs/, e.g. "adaptive"')
    parser.add_argument("--episode-steps", type=int, default=50,
                        help="decisions per episode (short, so that returns show up early)")
    parser.add_argument("--batch", type=int, default=400, help="train batch size per learner")
    parser.add_argument("--seed", type=int, default=0)
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> None:
    args = parse_args(argv)
    try:
        import ray
        from ray.rllib.algorithms.ppo import PPOConfig
    except ImportError as exc:
        raise SystemExit('This example needs Ray RLlib: pip install "vivgym[ray]"') from exc

    ray.init(num_cpus=max(2, args.env_runners + 1), include_dashboard=False,
             log_to_driver=False)
    register_rllib_envs(args.env_id)  # Tune names = the plain IDs
    env_config: dict[str, object] = {"episode_steps": args.episode_steps}
    if args.config is not None:
        env_config["config"] = args.config
    try:
        for env_id in args.env_id:
            config = (PPOConfig()
                      .environment(env_id, env_config=env_config)
                      .env_runners(num_env_runners=args.env_runners)
                      .training(train_batch_size_per_learner=args.batch,
                                minibatch_size=min(128, args.batch), num_epochs=2)
                      .debugging(seed=args.seed))
            algo = config.build_algo()
            try:
                for i in range(1, args.iterations + 1):
                    start = time.perf_counter()
                    runners = algo.train()["env_runners"]
                    ret = runners.get("episode_return_mean", float("nan"))
                    print(f"{env_id}  iteration {i}: episode_return_mean {ret:9.3f}  "
                          f"env steps {int(runners.get('num_env_steps_sampled_lifetime', 0)):6d}  "
                          f"({time.perf_counter() - start:.1f} s)", flush=True)
            finally:
                algo.stop()
    finally:
        ray.shutdown()


if __name__ == "__main__":
    main()
