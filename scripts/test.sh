#!/usr/bin/env bash
# Set-up (packages, build), then the test suite (without the paper-sized `long` runs).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long
