#!/usr/bin/env bash
# Set-up if needed, then every table and figure of the paper on the embedded COADS data,
# into results/paper/: the regimes (Table III), PPO vs PPO+EWC over T1→T4 for seeds 42–46
# (Tables IV, VI, VII), the λ ablation (Table V, in results/paper/ablation/), the figures
# (Figs. 6–9) and report.md with the paper's numbers beside ours.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
start=$(date +%s%N)
build/otec-crl -q regimes configs/paper.yaml
build/otec-crl train configs/paper.yaml --out results/paper --force
build/otec-crl ablate configs/paper.yaml --out results/paper/ablation --force
build/otec-crl report results/paper
/usr/bin/python3 scripts/plot.py results/paper
tenths=$((($(date +%s%N) - start) / 100000000))
echo "reproduced results/paper in $((tenths / 10)).$((tenths % 10)) s after the build; see results/paper/report.md"
