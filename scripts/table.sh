#!/usr/bin/env bash
# Prints table N (3–7) of the paper in Markdown, ours beside the published values, from the
# CSVs in results/paper/ (RESULTS=dir for another), running train/ablate first if they are missing.
#   scripts/table.sh 4
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-}
case "$n" in 3 | 4 | 5 | 6 | 7) ;; *)
  echo "usage: scripts/table.sh N   (N = 3..7, the paper's result tables)" >&2
  exit 2
  ;;
esac
results=${RESULTS:-results/paper}
[ -x build/otec-crl ] || scripts/setup.sh >&2
if [ ! -f "$results/rewards.csv" ]; then
  build/otec-crl -q train configs/paper.yaml --out "$results" --force >&2
fi
if [ "$n" = 5 ] && [ ! -f "$results/ablation/rewards.csv" ]; then
  build/otec-crl -q ablate configs/paper.yaml --out "$results/ablation" --force >&2
fi
build/otec-crl -q report "$results" --table "$n"
