name: t
data:
  sst: {files: "a*.nc", variable: sst}
split: {train_fraction: 1}
regimes:
  - {name: A, region: {lat: [5, -5], lon: [160, 200]}, time_range: ["1990-01-01", "1999-12-31"]}
experiment: {seeds: [1], methods: [ppo_ewc], lambda: [0, 1e3]}
ewc: {fisher: online, online_decay: 0.5}
