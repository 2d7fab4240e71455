"""``vivgym bench rom|slowflow|env|train|multimode``: integrator, environment and training
throughput, measured in one run."""

from __future__ import annotations

import argparse

from vivgym.cli.args import int_in, print_json

__all__ = ["add_parser"]


def _run(args: argparse.Namespace) -> int:
    from vivgym.bench import bench_rom

    if args.target == "slowflow":
        return _run_slowflow(args)
    if args.target == "env":
        return _run_env(args)
    if args.target == "train":
        return _run_train(args)
    if args.target == "multimode":
        return _run_multimode(args)
    result = bench_rom(repeats=args.repeats)
    if args.json:
        print_json(result, indent=2)
        return 0
    print(f"ROM integration throughput ({result['config']}, γ = k, simulated shedding "
          f"periods per wall-clock second, best of {args.repeats}):")
    print(f"  (a) solve_ivp RK45 rtol=1e-6      {result['naive_periods_per_s']:>14,.0f}")
    print(f"  (b) Lawson, one trajectory        {result['single_periods_per_s']:>14,.0f}"
          f"   {result['single_speedup']:8.0f}x (a)")
    print(f"  (c) Lawson, batch of {result['batch_size']:<4d} float32 "
          f"{result['batch_periods_per_s']:>14,.0f}   {result['batch_speedup']:8.0f}x (a)")
    print(f"      Lawson, batch of {result['batch_size']:<4d} float64 "
          f"{result['batch_float64_periods_per_s']:>14,.0f}   "
          f"{result['batch_float64_speedup']:8.0f}x (a)")
    return 0


def _run_slowflow(args: argparse.Namespace) -> int:
    from vivgym.bench import bench_slowflow

    result = bench_slowflow(repeats=args.repeats)
    if args.json:
        print_json(result, indent=2)
        return 0
    print(f"Slow flow against the fast ROM integrator, τ = {result['span']:g} "
          f"(best of {args.repeats}):")
    print(f"  ROM (Lawson, one trajectory)  {result['rom_seconds'] * 1e3:10.2f} ms")
    print(f"  slow flow (Rosenbrock)        {result['slow_flow_seconds'] * 1e3:10.3f} ms   "
          f"{result['slow_flow_speedup']:8.0f}x faster, {result['slow_flow_steps']} steps, "
          f"rtol {result['slow_flow_rtol']:g}")
    print(f"    error of a(τ) against a tight reference: {result['slow_flow_max_error']:.1e} "
          f"(largest, relative to its peak), {result['slow_flow_final_error']:.1e} (final)")
    print(f"  frequency-response curve: {result['frc_points']} points with stability in "
          f"{result['frc_seconds']:.3f} s")
    return 0


def _run_env(args: argparse.Namespace) -> int:
    from vivgym.bench import bench_env

    print("timing CartPole-v1 and the environments (about 40 s)...", flush=True)
    r = bench_env()
    if args.json:
        print_json(r, indent=2)
        return 0
    cart = r["cartpole_steps_per_s"]
    print("Environment throughput (random actions; best of three windows; one run):")
    print(f"  CartPole-v1 (gym.make)                 {cart:>12,.0f} steps/s   (yardstick)")
    print(f"  ConductorVIVSlowFlow-v0 (gym.make)     {r['slow_single_steps_per_s']:>12,.0f} "
          f"steps/s   {r['slow_single_vs_cartpole']:.2f}x CartPole (target >= 0.5x)")
    print(f"  ConductorVIV-v0 (gym.make)             {r['rom_single_steps_per_s']:>12,.0f} "
          f"steps/s")
    print(f"  SlowFlow vector, {r['copies']} copies          "
          f"{r['slow_vector_steps_per_s']:>12,.0f} env-steps/s (target >= 1,000,000)")
    print(f"  ROM vector, {r['rom_copies']} copies ({r['rom_precision']})      "
          f"{r['rom_vector_steps_per_s']:>12,.0f} env-steps/s = "
          f"{r['rom_vector_periods_per_s']:,.0f} simulated periods/s "
          f"({r['periods_per_decision']:.1f} per decision)")
    return 0


def _run_train(args: argparse.Namespace) -> int:
    from vivgym.agents.bench_training import bench_training

    print("timing PPO training: stable-baselines3 and the lockstep PPO (about 90 s)...",
          flush=True)
    r = bench_training()
    if args.json:
        print_json(r, indent=2)
        return 0
    sb3 = r["sb3_ppo_steps_per_s"]
    print("PPO training throughput on ConductorVIVSlowFlow-v0 (env steps/s, one run):")
    print(f"  stable-baselines3 PPO, 8 copies (DummyVecEnv)   {sb3:>10,.0f}")
    print(f"  lockstep PPO, 1 seed x 128 copies              "
          f"{r['lockstep_ppo_1_seed_steps_per_s']:>10,.0f}   {r['ratio_1_seed']:.1f}x")
    print(f"  lockstep PPO, 5 seeds x 128 copies (all seeds) "
          f"{r['lockstep_ppo_5_seeds_steps_per_s']:>10,.0f}   {r['ratio_5_seeds']:.1f}x")
    return 0


def _run_multimode(args: argparse.Namespace) -> int:
    from vivgym.lines.bench import bench_multimode

    r = bench_multimode(repeats=args.repeats)
    if args.json:
        print_json(r, indent=2)
        return 0
    print(f"Multi-mode model against the single-mode ROM (batch of {r['batch_size']}, float64, "
          f"simulated shedding periods per wall-clock second, best of {args.repeats}):")
    print(f"  single-mode ROM (paper Fig. 8)        {r['single_mode_periods_per_s']:>14,.0f}")
    print(f"  {r['modes']}-mode ROM (Drake, 300 m, 3 m/s)      "
          f"{r['multimode_periods_per_s']:>14,.0f}   ratio {r['ratio']:.3f} "
          f"(target >= {r['target_ratio']:.3f})")
    print(f"  {r['modes']}-mode ROM, with damper (matched)     "
          f"{r['multimode_damper_periods_per_s']:>14,.0f}   ratio {r['ratio_damper']:.3f}")
    print(f"  {r['modes']}-mode ROM, damper on coupled modes  "
          f"{r['multimode_coupled_damper_periods_per_s']:>14,.0f}   "
          f"ratio {r['ratio_coupled_damper']:.3f}")
    print(f"  {r['modes']}-mode slow flow at 5 m/s (target: a steady state in <= 10 ms):")
    for label, key in ((f"every single-frequency state by Newton ({r['slowflow_stable_states']} "
                        "stable)", "slowflow_states_s"),
                       ("from 5 m/s at 5.05 m/s (a sweep's step)", "slowflow_follow_s"),
                       ("from rest (integrated from the seed)", "slowflow_steady_s")):
        print(f"    {label:<50} {1e3 * r[key]:8.1f} ms")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the ``bench`` subcommand."""
    parser = sub.add_parser("bench", help="benchmarks", description=__doc__)
    parser.add_argument("target", choices=["rom", "slowflow", "env", "train", "multimode"],
                        help="what to benchmark")
    parser.add_argument("--repeats", type=int_in(1, 100), default=3,
                        help="timed repeats, 1 to 100 (best kept)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.set_defaults(run=_run)
