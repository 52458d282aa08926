#!/usr/bin/env bash
# Set-up if needed, then the paper's experiment on the embedded COADS data.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build/otec-crl regimes configs/paper.yaml --out results/paper
