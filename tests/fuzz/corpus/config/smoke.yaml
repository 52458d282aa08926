# A seconds-long experiment for integration tests: the COADS data, small regimes, a small
# network and few steps. Not for results.
name: smoke
data:
  sst: {files: /usr/share/ferret-vis/data/coads_climatology.cdf}
features:
  window: {lat_cells: 2, lon_cells: 2}
regimes:
  - {name: T1, description: warm stable, region: {lat: [-4, 4], lon: [130, 140]}}
  - {name: T2, description: transitional, region: {lat: [15, 21], lon: [-160, -154]}, reward: {flow_penalty: 0.5}}
  - {name: T3, description: upwelling, region: {lat: [-3, 3], lon: [-100, -90]}, months: [8, 9, 10, 11], reward: {pressure_penalty: 0.5}}
  - {name: T4, description: mixed, region: {lat: [-3, 3], lon: [-100, -90]}, reward: {flow_penalty: 0.7, pressure_penalty: 0.7}}
network: {hidden: [16, 16]}
ppo: {n_steps: 32, batch_size: 8, n_epochs: 2}
experiment: {timesteps_per_task: 64, seeds: [1, 2]}
