# Default environment of vivgym/ConductorVIV-v0 and vivgym/ConductorVIVSlowFlow-v0.
# Every key is checked (vivgym/envs/config.py); keyword arguments of gym.make merge over it.
description: >-
  Paper Fig. 8 conductor (s = 2, two linear absorbers at xi = 0.1 and 0.9, epsilon = 0.01)
  in a wind whose speed drifts by a few per cent (log-OU), so that the shedding frequency
  sweeps across the lock-in band of the first mode.
parameters: paper/fig8          # the parameter set (configs/paper/fig8.yaml)
overrides: {}                   # dotted parameter overrides, e.g. {absorbers.gamma: 10}
detuning: 0.0                   # sigma_0: reference shedding frequency omega_y + eps^2 sigma_0
decision_interval: 50.0         # tau between decisions (about 94 shedding periods); [1, 1e4]
warmup_time: 5000.0             # vibration with the nominal absorbers before the first decision; [0, 1e5]
episode_steps: 200              # decisions per episode (registered max_episode_steps); [1, 1e5]
observation: sensor             # sensor | full
amplitude_scale: auto           # a_ref: nominal steady sensor amplitude at the reference wind
amplitude_limit: 10.0           # terminate above this many a_ref; (1, 1e3]
lift_scales_with_speed: false   # lift (f_L) proportional to u^2
sensor:
  position: 0.5                 # xi of the displacement sensor
  frequency_noise: 5.0e-4       # relative std of the measured shedding frequency
  frequency_range: 0.1          # frequency sensor half-range (relative)
actuation:
  shared: false                 # one (frequency, damping) pair for all absorbers
  mode: setting                 # setting (rate-limited target) | increment
  frequency_range: 0.15         # absorber frequency within +-15 % of nominal
  damping_min: 0.0              # c_p range, multiples of nominal
  damping_max: 3.0
  rate_limit: 0.25              # largest change of a normalised setting per decision
reward:                         # each weight in [0, 1e6]: |reward| <= 1e9 + 4e6, always finite
  amplitude: 1.0
  effort: 0.05
wind:
  kind: ou
  speed: 1.0
  std: 0.03                     # std of log u (3 %)
  correlation_time: 2000.0      # tau (40 decisions)
integrator:
  method: etd                   # slow flow: etd (ETDRK4, beat exact) | rosenbrock (adaptive)
  step_phase: 1.0               # etd: largest turn (rad) of the fastest rate per step
  rtol: 1.0e-4                  # rosenbrock tolerances
  atol: 1.0e-8
  steps_per_period: 20          # ROM (Lawson); [8, 1000]
  precision: float64            # ROM vector envs: float64 | float32
