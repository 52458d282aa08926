name: "paper"
data:
  sst:
    files: "/usr/share/ferret-vis/data/coads_climatology.cdf"
    variable: "SST"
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
    description: "High-temperature stable (dry-season peak)"
    region:
      lat: [-10, 10]
      lon: [90, 150]
    months: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
    time_range: []
    reward:
      flow_penalty: 0
      pressure_penalty: 0
  - name: "T2"
    description: "Moderate, transitional (Hawaii, an OTEC site)"
    region:
      lat: [5, 25]
      lon: [-165, -145]
    months: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
    time_range: []
    reward:
      flow_penalty: 0.5
      pressure_penalty: 0
  - name: "T3"
    description: "Low-temperature variable (upwelling)"
    region:
      lat: [-5, 5]
      lon: [-110, -80]
    months: [8, 9, 10]
    time_range: []
    reward:
      flow_penalty: 0
      pressure_penalty: 0.5
  - name: "T4"
    description: "Mixed / inter-annual shift"
    region:
      lat: [-5, 5]
      lon: [-110, -80]
    months: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
    time_range: []
    reward:
      flow_penalty: 0.7
      pressure_penalty: 0.7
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
  lambda: 5000
  fisher: "sum"
  online_decay: 1
  regularize_critic: false
online_ewc:
  lambda: 10
  decay: 0.9
  regularize_critic: false
l2:
  lambda: 0.1
  regularize_critic: false
l2_init:
  lambda: 0.001
  regularize_critic: false
mas:
  lambda: 1
  regularize_critic: false
si:
  lambda: 100
  damping: 0.1
  regularize_critic: false
bc:
  lambda: 0.01
  memory_per_task: 256
agem:
  memory_per_task: 256
packnet:
  retrain_fraction: 0.1
experiment:
  timesteps_per_task: 3000
  seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109]
  methods: [ppo_l2_init]
  lambda: [0, 1e-05, 1e-04, 0.001, 0.01, 0.1, 1, 10]
  ablation_lambda: [0, 1000, 5000, 10000]
  eval_interval: 0
  sp_alpha: 0.5
