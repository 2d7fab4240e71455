# PPO hyperparameters, keyed by environment ID (rl-baselines3-zoo style); agents/train.py.
algo: ppo
vivgym/ConductorVIVSlowFlow-v0:
  n_envs: 8
  n_timesteps: 1200000
  policy: MlpPolicy
  normalize: true
  env_kwargs: {config: adaptive}
  eval_freq: 50000
  eval_episodes: 5
  checkpoint_freq: 100000
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  learning_rate: 3.0e-4
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [64, 64]}
vivgym/ConductorVIV-v0:
  n_envs: 8
  n_timesteps: 100000
  policy: MlpPolicy
  normalize: true
  env_kwargs: {config: adaptive}
  eval_freq: 20000
  eval_episodes: 3
  checkpoint_freq: 50000
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  learning_rate: 3.0e-4
  gamma: 0.98
  gae_lambda: 0.95
  policy_kwargs: {net_arch: [64, 64]}
