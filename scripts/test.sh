#!/usr/bin/env bash
# Set-up (packages, build), then the test suite (without the paper-sized `long` runs). The
# real-Slurm test (label `slurm`) runs when Slurm is installed (scripts/setup.sh --slurm).
#   scripts/test.sh              the Release build in build/
#   scripts/test.sh --sanitize   the same suite built with AddressSanitizer + UBSan in build-sanitize/
set -euo pipefail
cd "$(dirname "$0")/.."
case "${1:-}" in
  "")
    scripts/setup.sh
    if ! command -v slurmctld >/dev/null; then
      echo "test.sh: Slurm is not installed: the real-Slurm test (label slurm) is skipped;" \
        "scripts/setup.sh --slurm installs it"
    fi
    ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long
    ;;
  --sanitize)
    BUILD_DIR=build-sanitize CMAKE_ARGS="-DOTEC_SANITIZE=ON -DOTEC_BENCHMARKS=OFF" scripts/setup.sh
    # Any sanitizer report fails the test that caused it. The `learning` tests (how well PPO
    # learns, minutes at -O1 with ASan), the comparison with the committed results/paper
    # (bytes of the -O3 build) and the real-Slurm test (it checks the script, whose binary the
    # rest of the suite covers) run in the plain suite only. Leaks inside netCDF-C
    # and HDF5 (on failed opens of corrupt files) are theirs: tests/lsan.supp.
    ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$PWD/tests/lsan.supp":print_suppressions=0 \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -LE "long|learning|slurm|paper"
    ;;
  *)
    echo "usage: scripts/test.sh [--sanitize]" >&2
    exit 2
    ;;
esac
