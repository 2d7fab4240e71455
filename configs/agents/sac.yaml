# SAC hyperparameters, keyed by environment ID (rl-baselines3-zoo style); agents/train.py.
algo: sac
vivgym/ConductorVIVSlowFlow-v0:
  n_envs: 1
  n_timesteps: 40000
  policy: MlpPolicy
  normalize: true
  env_kwargs: {config: adaptive}
  eval_freq: 10000
  eval_episodes: 5
  checkpoint_freq: 20000
  learning_rate: 1.0e-3
  buffer_size: 100000
  batch_size: 256
  learning_starts: 2000
  gamma: 0.98
  tau: 0.01
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: {net_arch: [64, 64]}
