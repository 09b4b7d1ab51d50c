#!/usr/bin/env bash
# Installs the Debian packages gltutor builds, runs, tests and packages (dpkg-dev: CPack's
# dpkg-shlibdeps) with, when any is missing.
# Uses sudo when not root. Safe to run again: it does nothing when all are present.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libglfw3-dev libimgui-dev libglm-dev libosmesa6-dev
  libtinyobjloader-dev nlohmann-json3-dev libcli11-dev libstb-dev
  libpng-dev libgtest-dev libbenchmark-dev fonts-dejavu-core
  freeglut3-dev libglu1-mesa-dev xvfb xauth xdotool xclip x11-utils imagemagick
  clang libclang-rt-14-dev help2man
  strace dpkg-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]} == 0)) && exit 0
echo "gltutor: installing ${missing[*]}" >&2
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
