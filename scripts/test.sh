#!/usr/bin/env bash
# Builds gltutor and runs every test (ctest). Window tests run under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
