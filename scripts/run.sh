#!/usr/bin/env bash
# Builds gltutor and starts it; arguments go to gltutor (e.g. --tutor lightposition).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
exec build/gltutor "$@"
