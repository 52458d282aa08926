# The non-stationary protocols (docs/experiments.md) on the paper's regimes: PPO, PPO+EWC, PPO+L2 and
# PPO+SI at their swept default strengths, seeds 42–46. scripts/reproduce_nonstationary.sh runs
# this file once per setting (experiment.protocol gradual | cyclic, cl.consolidate detected, each
# with cl.lambda_schedule constant and shift, and the sequential protocol beside them) into
# results/nonstationary/<setting>/. Everything else is configs/methods.yaml's.
name: nonstationary
data:
  sst: {files: /usr/share/ferret-vis/data/coads_climatology.cdf, variable: SST}
  cold_water_temperature: 4.5
features:
  window: {lat_cells: 3, lon_cells: 3, time_steps: 1, lat_stride: 1, lon_stride: 1, time_stride: 1}
  min_valid_fraction: 0.5
  standardize: per_regime
  delta_t_scale: 40.0
split: {train_fraction: 0.8}
experiment:
  methods: [ppo, ppo_ewc, ppo_l2, ppo_si]
  seeds: [42, 43, 44, 45, 46]
  transition_steps: 1024  # gradual: the last third of each 3072-step task
  cycles: 3               # cyclic
cl:
  consolidate: boundary
  consolidate_every: 3072  # = a task's env steps (12 rollouts of 256)
  lambda_schedule: constant
  detector: {delta: 1.5, threshold: 200, min_gap: 512}
regimes:
  - name: T1
    description: High-temperature stable (dry-season peak)
    region: {lat: [-10, 10], lon: [90, 150]}
    reward: {flow_penalty: 0.0, pressure_penalty: 0.0}
  - name: T2
    description: Moderate, transitional (Hawaii, an OTEC site)
    region: {lat: [5, 25], lon: [-165, -145]}
    reward: {flow_penalty: 0.5, pressure_penalty: 0.0}
  - name: T3
    description: Low-temperature variable (upwelling)
    region: {lat: [-5, 5], lon: [-110, -80]}
    months: [8, 9, 10]
    reward: {flow_penalty: 0.0, pressure_penalty: 0.5}
  - name: T4
    description: Mixed / inter-annual shift
    region: {lat: [-5, 5], lon: [-110, -80]}
    reward: {flow_penalty: 0.7, pressure_penalty: 0.7}
