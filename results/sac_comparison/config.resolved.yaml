name: "sac_comparison"
data:
  sst:
    files: "/usr/share/ferret-vis/data/coads_climatology.cdf"
    variable: "SST"
  cold_water_temperature: 4.5
  cold_water:
    files: "/usr/share/ferret-vis/data/ocean_atlas_subset.nc"
    variable: "TEMP"
    depth: 1000
    units: "degC"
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
  cold_water: false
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
  plant: "paper"
  action_map: "affine"
  pumping_loss: 0.1
plant:
  warm_flow_max: 1
  cold_flow_max: 0.7
  warm_pipe_length: 50
  warm_pipe_diameter: 0.6
  warm_static_head: 1
  cold_pipe_length: 2000
  cold_pipe_diameter: 0.5
  cold_static_head: 3
  friction_factor: 0.015
  turbine_efficiency: 0.75
  pump_efficiency: 0.8
  flash_effectiveness: 0.9
  condenser_effectiveness: 0.9
  vacuum_loss: 0.03
  density: 1025
  specific_heat: 4
  gravity: 9.81
  reward_scale_kw: 100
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
  lambda: 30
  fisher: "sum"
  estimate: "monte_carlo"
  online_decay: 1
  regularize_critic: false
online_ewc:
  lambda: 10
  decay: 0.9
  regularize_critic: false
  estimate: "monte_carlo"
l2:
  lambda: 0.1
  regularize_critic: false
  combine: "add"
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
  loss: "mse"
agem:
  memory_per_task: 256
packnet:
  retrain_fraction: 0.1
cl:
  consolidate: "boundary"
  consolidate_every: 3072
  lambda_schedule: "constant"
  task_sample: "reservoir"
  importance_sample: 2048
  detector:
    delta: 1.5
    threshold: 200
    min_gap: 512
experiment:
  protocol: "sequential"
  transition_steps: 1024
  cycles: 3
  timesteps_per_task: 3000
  seeds: [42, 43, 44, 45, 46]
  methods: [ppo, ppo_ewc, ppo_online_ewc, ppo_l2, ppo_l2_init, ppo_mas, ppo_si, ppo_bc, ppo_agem, ppo_packnet, sac, sac_ewc, sac_online_ewc, sac_l2, sac_l2_init, sac_mas, sac_si, sac_bc, sac_agem, sac_packnet, single_task, multitask]
  lambda: []
  ablation_lambda: [0, 1000, 5000, 10000]
  eval_interval: 0
  sp_alpha: 0.5
