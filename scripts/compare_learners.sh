#!/usr/bin/env bash
# The method family on PPO beside the same family on SAC (docs/sac.md#side-by-side): every method
# of configs/sac_comparison.yaml, seeds 42–46, on the paper's regimes, into
# results/sac_comparison/ — the CSVs, significance.csv with each method against PPO and each SAC
# method against the same method on PPO (Holm-corrected per family), report.md and the figures.
# Extra arguments go to `otec-crl train` (e.g. --threads 1, --seeds 42,43).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=results/sac_comparison
start=$(date +%s%N)
build/otec-crl train configs/sac_comparison.yaml --out "$out" --force "$@"
build/otec-crl report "$out"
/usr/bin/python3 scripts/plot.py "$out"
tenths=$((($(date +%s%N) - start) / 100000000))
echo "compared the learners in $((tenths / 10)).$((tenths % 10)) s after the build; see $out/report.md"
