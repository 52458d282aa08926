# The plant's life (docs/plant_life.md): the closed-cycle plant of configs/closed_cycle.yaml run
# hour by hour at Kumejima, Okinawa, through the year's four seasons twice (life.tasks: the
# chlorination fails in summer, the warm sensor is faulty in autumn), each task 125,000 hourly
# steps of simulated plant. Every method of the family, the two references and the classical
# controllers, seeds 42-51. scripts/reproduce_plant_life.sh runs it into results/plant_life/.
name: plant_life
data:
  sst: {files: /usr/share/ferret-vis/data/coads_climatology.cdf, variable: SST}
env: {plant: closed_cycle}
# PPO for a control problem: discounted (γ 0.998, a horizon of weeks, as long as a cleaning
# takes to pay off), rollouts of 16384 steps (98 days) in minibatches of 1024, SB3's default
# 64 × 64 networks, the squashed Gaussian from log σ = −1; the cleaning action is the run
# between cleanings (life.cleaning_action: interval, the default). Chosen by
# scripts/sweep_life_ppo.sh on seeds 100-109 (results/plant_life_sweep, docs/plant_life.md).
network: {hidden: [64, 64], distribution: tanh_gaussian, log_std_init: -1.0}
ppo: {gamma: 0.998, n_steps: 16384, batch_size: 1024}
experiment:
  timesteps_per_task: 125000
  methods: [ppo, ppo_ewc, ppo_online_ewc, ppo_l2, ppo_l2_init, ppo_mas, ppo_si, ppo_bc, ppo_agem, ppo_packnet,
            single_task, multitask]
  seeds: [42, 43, 44, 45, 46, 47, 48, 49, 50, 51]
