# The method family on two base learners side by side (docs/sac.md): every method on PPO and on
# SAC at its swept default strength (the same config sections), PPO's single-task and multitask
# references, seeds 42-46, on the paper's regimes and protocol (configs/methods.yaml's, 3000 env
# steps per task). SAC keeps Continual World's schedule: on tasks this short every training
# action is uniform exploration (sac.start_steps 10000), and 2000 gradient steps follow
# update_after. scripts/compare_learners.sh writes results/sac_comparison/ from it.
name: sac_comparison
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
  methods: [ppo, ppo_ewc, ppo_online_ewc, ppo_l2, ppo_l2_init, ppo_mas, ppo_si, ppo_bc, ppo_agem, ppo_packnet,
            sac, sac_ewc, sac_online_ewc, sac_l2, sac_l2_init, sac_mas, sac_si, sac_bc, sac_agem, sac_packnet,
            single_task, multitask]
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
