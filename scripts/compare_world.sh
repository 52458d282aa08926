#!/usr/bin/env bash
# OTEC-World (docs/benchmark.md): every method of the family, both references and the classical
# controllers on the ten tasks of configs/otec_world.yaml, seeds 42–51, into results/otec_world/;
# then the sequence twice (the cyclic protocol, as Continual World's CW20 repeats CW10) for PPO,
# PPO+EWC and PPO+PackNet on seeds 42–46 (single_task is defined for one pass only) into
# results/otec_world/twice/, and PPO with `features.standardize: global` (the absolute
# temperatures visible to the policy) into results/otec_world/global/. Each gets its report.md
# (with the Holm-corrected ranking) and significance.csv; the main one also the world map and
# the per-method bars. Extra arguments go to every `otec-crl train` (e.g. --threads 1).
# On a cluster the first, largest part is a job array (docs/benchmark.md#on-a-cluster):
#   scripts/slurm_sweep.sh -c train -n 10 -t 0:30:00 -o results/otec_world_sweep configs/otec_world.yaml
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=results/otec_world
config=configs/otec_world.yaml
start=$(date +%s%N)
elapsed() { local tenths=$((($(date +%s%N) - start) / 100000000)); echo "$((tenths / 10)).$((tenths % 10)) s"; }

# Status 1 is a run that failed (a diverging method): its row in runs.csv says so, the others are
# results; status 2 (bad input) stops the script.
train() { build/otec-crl train "$@" || [ $? -eq 1 ]; }
train "$config" --out "$out" --force "$@"
echo "compare_world: the sequence once, $(elapsed)"
train "$config" --set experiment.protocol=cyclic --methods ppo,ppo_ewc,ppo_packnet \
  --seeds 42,43,44,45,46 --out "$out/twice" --force "$@"
echo "compare_world: the sequence twice, $(elapsed)"
train "$config" --set features.standardize=global --methods ppo,single_task --out "$out/global" \
  --force "$@"
echo "compare_world: global standardization, $(elapsed)"
for dir in "$out" "$out/twice" "$out/global"; do
  build/otec-crl report "$dir"
  /usr/bin/python3 scripts/plot.py "$dir"
done
/usr/bin/python3 scripts/plot_world.py "$out"
echo "compared the methods on OTEC-World in $(elapsed) after the build; see $out/report.md"
echo "on a Slurm cluster: scripts/slurm_sweep.sh -c train -n 10 -t 0:30:00 -o results/otec_world_sweep $config" \
  "(then otec-crl report results/otec_world_sweep/merged)"
