#!/usr/bin/env bash
# Builds gltutor and its Debian package: build/gltutor_VERSION_ARCH.deb (CPack; the
# dependencies are the Debian runtime libraries it links, found by dpkg-shlibdeps, and
# fonts-dejavu-core). Install it with: sudo apt-get install ./build/gltutor_*.deb
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
cd build
cpack -G DEB
