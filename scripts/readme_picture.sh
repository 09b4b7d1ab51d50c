#!/usr/bin/env bash
# Draws docs/gltutor.png, the README's picture: the window as it opens (a fresh session), at
# 1280x800, under an X server of its own. Run it after a change to what the window draws:
# Window.TheReadmePictureIsWhatTheWindowDrawsToday fails until the picture is made again.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
config=$(mktemp -d)
trap 'rm -rf "$config"' EXIT
XDG_CONFIG_HOME=$config xvfb-run -a -s "-screen 0 1280x800x24" \
  build/gltutor --fresh --window-size 1280x800 --screenshot docs/gltutor.png --frames 3
echo "docs/gltutor.png"
