# The main job (README, first command): train PPO and SAC on the slow flow, find the best
# fixed absorber setting, evaluate every policy on both backends, write the report.
scenario: adaptive             # configs/envs/adaptive.yaml (why: README, "Why this scenario")
output: results/main
seed: 0                        # training seed (envs seed + i)
agents:                        # configs/agents/<name>.yaml, block of the slow-flow env
  - {config: ppo}
  - {config: sac}
best_fixed:
  episodes: 16                 # seeded episodes of the expected cost (common random numbers)
  seed: 5000
  grid: 9                      # shared frequency settings of the first stage (x 5 damping)
  budget: 120                  # cost evaluations in total (grid + Nelder-Mead)
  check_points: 11             # independent shared grid (11 x 11) that must not beat it by 1 %
evaluation:
  episodes: 10
  seed: 1000                   # episode seeds 1000, 1001, ... (different from training)
oracle:
  horizon: 2000.0
  frequency_points: 17
  damping_points: 3
