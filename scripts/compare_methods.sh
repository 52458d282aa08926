#!/usr/bin/env bash
# The method family side by side (docs/methods.md): every method of configs/methods.yaml at its own
# swept default strength, the single-task and multitask references, seeds 42–46, on the paper's
# regimes, into results/methods/ — the CSVs (continual_metrics.csv and task_metrics.csv with A,
# forgetting and forward transfer against single_task), report.md with the methods table and
# the figures. Extra arguments go to `otec-crl train` (e.g. --threads 1, --seeds 42,43).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=results/methods
start=$(date +%s%N)
build/otec-crl train configs/methods.yaml --out "$out" --force "$@"
build/otec-crl report "$out"
/usr/bin/python3 scripts/plot.py "$out"
tenths=$((($(date +%s%N) - start) / 100000000))
echo "compared the methods in $((tenths / 10)).$((tenths % 10)) s after the build; see $out/report.md"
