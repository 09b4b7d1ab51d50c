#!/usr/bin/env bash
# Configures and builds gltutor into build/ (after installing what is missing).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
werror=OFF
[[ -n ${CI:-} ]] && werror=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLTUTOR_WERROR=$werror >/dev/null
cmake --build build -j"$(nproc)"
