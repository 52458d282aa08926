name: "small"
data:
  sst:
    files: "/usr/share/ferret-vis/data/coads_climatology.cdf"
    variable: ""
  cold_water_temperature: 4.5
features:
  window:
    lat_cells: 3
    lon_cells: 3
    time_steps: 1
    lat_stride: 1
    lon_stride: 1
    time_stride: 1
  min_valid_fraction: 0.5
  standardize: "per_regime"
  delta_t_scale: 40
split:
  train_fraction: 0.8
regimes:
  - name: "T1"
    description: "warm"
    region:
      lat: [-4, 4]
      lon: [130, 140]
    months: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
    time_range: []
    reward:
      flow_penalty: 0
      pressure_penalty: 0
  - name: "T2"
    description: "cool, windy"
    region:
      lat: [15, 21]
      lon: [-160, -154]
    months: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
    time_range: []
    reward:
      flow_penalty: 0
      pressure_penalty: 0
env:
  action_map: "affine"
  pumping_loss: 0.1
network:
  hidden: [256, 256]
  activation: "relu"
  log_std_init: 0
ppo:
  learning_rate: 3e-04
  n_steps: 256
  batch_size: 64
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  vf_coef: 0.5
  ent_coef: 0
  max_grad_norm: 0.5
  adam_eps: 1e-05
ewc:
  fisher: "sum"
  online_decay: 1
  regularize_critic: false
experiment:
  timesteps_per_task: 3000
  seeds: [1, 2]
  methods: [ppo, ppo_ewc]
  lambda: [5000]
  ablation_lambda: [0, 1000, 5000, 10000]
  eval_interval: 0
  sp_alpha: 0.5
