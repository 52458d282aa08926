#!/usr/bin/env bash
# Set-up if needed, then the paper's experiment on the embedded COADS data into results/paper/:
# the regimes (Table III, printed) and PPO vs PPO+EWC over T1→T4 for seeds 42–46 (Table IV).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build/otec-crl -q regimes configs/paper.yaml
build/otec-crl train configs/paper.yaml --out results/paper --force
