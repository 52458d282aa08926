#!/usr/bin/env bash
# The sweep behind configs/plant_life.yaml's PPO settings: `life --set experiment.methods=[ppo]`
# over the discount, the exploration, the rollout length, the network, the steps per task and the
# meaning of the cleaning action (life.cleaning_action), seeds 100-109 (never the reporting seeds 42-51), the whole protocol
# (the four seasons twice), beside the best classical controller (esc_schedule) and the
# hindsight bound of the same seeds. Criterion: PPO's annual net MWh on the evaluation year.
# Writes OUT/<setting>/ (life_annual.csv, life_scores.csv, config.resolved.yaml) and
# OUT/sweep.csv, OUT/sweep.md (scripts/summarize_life_sweep.py); a setting already in OUT is kept.
#   scripts/sweep_life_ppo.sh [OUT]        (default results/plant_life_sweep)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/plant_life_sweep}
scripts/setup.sh >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
start=$(date +%s)
# cleaning action, γ, log σ at the start, rollout steps, minibatch, hidden layers, steps per task
settings=(
  "threshold 0.998 -1 2048 256 64,64 125000"
  "threshold 0.9995 -1 2048 256 64,64 125000"
  "interval 0.998 -1 2048 256 64,64 125000"
  "interval 0.9995 -1 2048 256 64,64 125000"
  "interval 0.998 -0.5 2048 256 64,64 125000"
  "interval 0.998 -1 8192 512 64,64 125000"
  "interval 0.998 -1 16384 1024 64,64 125000"
  "interval 0.999 -1 8192 512 64,64 125000"
  "interval 0.998 -1 8192 512 128,128 125000"
  "interval 0.998 -1 8192 512 64,64 250000"
  "threshold 0.998 -1 8192 512 64,64 125000"
)
for s in "${settings[@]}"; do
  read -r action gamma log_std n_steps batch hidden steps <<<"$s"
  name="${action}_g${gamma}_ls${log_std}_n${n_steps}"
  [ "$hidden" = 64,64 ] || name="${name}_h${hidden/,/x}"
  [ "$steps" = 125000 ] || name="${name}_t${steps}"
  # A setting already in OUT is kept: an interrupted sweep goes on where it stopped.
  if [ -f "$out/$name/life_annual.csv" ]; then echo "== $name (kept)"; continue; fi
  echo "== $name"
  build/otec-crl -q life configs/plant_life.yaml --out "$work/$name" --force \
    --set "experiment.methods=[ppo]" --set "experiment.seeds=[100,101,102,103,104,105,106,107,108,109]" \
    --set "life.controllers=[esc_schedule]" --set "life.trace_methods=[]" \
    --set life.cleaning_action="$action" --set ppo.gamma="$gamma" --set network.log_std_init="$log_std" \
    --set ppo.n_steps="$n_steps" --set ppo.batch_size="$batch" --set "network.hidden=[$hidden]" \
    --set experiment.timesteps_per_task="$steps" >/dev/null
  mkdir -p "$out/$name"
  cp "$work/$name/life_annual.csv" "$work/$name/life_scores.csv" "$work/$name/config.resolved.yaml" \
    "$work/$name/machine.yaml" "$out/$name/"
done
/usr/bin/python3 scripts/summarize_life_sweep.py "$out"
machine=$(find "$out" -mindepth 2 -name machine.yaml | sort | head -1)
[ -z "$machine" ] || cp "$machine" "$out/machine.yaml"
echo "swept in $(($(date +%s) - start)) s; see $out/sweep.md"
