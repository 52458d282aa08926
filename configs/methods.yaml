# The continual-learning method family (docs/methods.md) on the paper's regimes: every method at its
# own swept default strength, both references, seeds 42–46. scripts/compare_methods.sh runs it
# into results/methods/. Everything but the methods is configs/paper.yaml's; ppo_ewc runs at its
# swept λ = 30 here (results/paper has it at the paper's 5000).
name: methods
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
  methods: [ppo, ppo_ewc, ppo_online_ewc, ppo_l2, ppo_l2_init, ppo_mas, ppo_si, ppo_bc, ppo_agem, single_task, multitask]
  seeds: [42, 43, 44, 45, 46]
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
