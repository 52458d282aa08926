#!/usr/bin/env bash
# The non-stationary protocols (docs/experiments.md) on the paper's regimes, seeds 42–46: PPO, PPO+EWC,
# PPO+L2 and PPO+SI under the sequential protocol, under gradual shifts, over three cycles of the
# task list, and with boundaries found by the Page–Hinkley detector (PPO has no regularizer, so
# the detector changes nothing for it: its sequential runs stand for it), each at the methods'
# constant λ; PPO+EWC also with the shift schedule under each protocol, and under `gradual` at
# fixed λ = 3 and 300 beside its default 30, for the stability–plasticity plane. One results
# directory per setting under results/nonstationary/ (the CSVs, report.md with the stream table,
# stream_curves.png), then comparison.md across them. Extra arguments go to every
# `otec-crl train` (e.g. --seeds 42,43; --threads N gives each of the two queues N threads).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=results/nonstationary
config=configs/nonstationary.yaml
start=$(date +%s%N)
# The sequential reference consolidates every 3072 env steps, i.e. at the task ends: the same
# runs as `boundary` (a test holds them equal), with the stream's online metrics written.
sequential="--set cl.consolidate=interval"
shift="--methods ppo_ewc --set cl.lambda_schedule=shift"
# Two queues of settings, one per core, each `train` on one thread: the settings balance out
# (cyclic, three times the tasks, against the rest), which a single two-thread `train` per setting
# does not at its last few runs. Every run is single-threaded either way: the same bytes.
queue_a=(
  "cyclic|--set experiment.protocol=cyclic"
  "gradual_lambda|--set experiment.protocol=gradual --methods ppo_ewc --lambda 3,300"
  "detected_shift|--set cl.consolidate=detected $shift"
)
queue_b=(
  "sequential|$sequential"
  "gradual|--set experiment.protocol=gradual"
  "cyclic_shift|--set experiment.protocol=cyclic $shift"
  "detected|--set cl.consolidate=detected --methods ppo_ewc,ppo_l2,ppo_si"
  "gradual_shift|--set experiment.protocol=gradual $shift"
)
run_queue() {
  for setting in "$@"; do
    name=${setting%%|*}
    # shellcheck disable=SC2086
    build/otec-crl -q train "$config" ${setting#*|} --out "$out/$name" --force "${threads[@]}" "${extra[@]}" > /dev/null
    build/otec-crl -q report "$out/$name"
    /usr/bin/python3 scripts/plot.py "$out/$name" --figures stream_curves > /dev/null
    echo "wrote $out/$name"
  done
}
extra=("$@")
threads=(--threads 1)
for arg in "$@"; do [[ $arg == --threads* ]] && threads=(); done
mkdir -p "$out"
run_queue "${queue_a[@]}" &
queue_a_pid=$!
run_queue "${queue_b[@]}" || { kill "$queue_a_pid" 2> /dev/null; exit 1; }
wait "$queue_a_pid"
/usr/bin/python3 scripts/compare_streams.py "$out" > "$out/comparison.md"
tenths=$((($(date +%s%N) - start) / 100000000))
echo "reproduced $out in $((tenths / 10)).$((tenths % 10)) s after the build; see $out/comparison.md"
