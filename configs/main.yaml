# The main job (README, first command): find the best fixed absorber setting, train PPO and
# SAC on the slow flow over several training seeds, evaluate every policy on both backends,
# write the report (IQM, bootstrap intervals, probability of improvement; agents/report.py).
scenario: adaptive             # configs/envs/adaptive.yaml (why: README, "Why this scenario")
output: results/main
seeds: [0, 1, 2, 3, 4]         # training seeds of every agent, trained in lockstep
agents:                        # algo: ppo | sac; settings: agents/lockstep/{ppo,sac}.py
  - algo: ppo
    settings:                  # 2M steps per seed; 128 copies per seed, 32 steps per update
      n_timesteps: 2000000
      n_envs: 128
      n_steps: 32
      n_epochs: 2
      batch_size: 1024
      learning_rate: 1.0e-3
      gamma: 0.9               # decisions ~10 ahead: the wind's drift, not its whole episode
      net_arch: [32, 32]
  - algo: sac
    settings:
      n_timesteps: 24000
      n_envs: 8
      gradient_steps: 4
      learning_starts: 2000
      batch_size: 128
      gamma: 0.9
      net_arch: [32, 32]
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
statistics:                    # stratified bootstrap of the IQM (agents/statistics.py)
  level: 0.95
  resamples: 2000
  seed: 0
