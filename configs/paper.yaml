# The paper's experiment on the COADS monthly SST climatology (2°, 12 months) that Debian's
# ferret-datasets package installs. Regimes chosen to match the character of Table III.
name: paper
data:
  sst: {files: /usr/share/ferret-vis/data/coads_climatology.cdf, variable: SST}
  cold_water_temperature: 4.5
features:
  window: {lat_cells: 3, lon_cells: 3, time_steps: 1, lat_stride: 1, lon_stride: 1, time_stride: 1}
  min_valid_fraction: 0.5
  standardize: per_regime
  delta_t_scale: 40.0
split: {train_fraction: 0.8}
ewc: {lambda: 5000}  # the paper's λ (Table II); the swept default of ppo_ewc is 30
# Algorithm 1 (lines 16-17): the Fisher from the task's final rollout, one action drawn per state.
cl: {task_sample: final_rollout}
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
