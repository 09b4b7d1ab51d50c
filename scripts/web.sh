#!/usr/bin/env bash
# Builds the web page into build-web/ (gltutor.html, gltutor.js, gltutor.wasm, gltutor.data)
# with Debian's emscripten, installing what is missing as scripts/deps.sh does. Serve it with
#   python3 -m http.server -d build-web 8000      then open http://localhost:8000/gltutor.html
# Any static host serves it the same way: the four files are the whole page.
#   scripts/web.sh --test-deps    also installs what the page's test needs (Debian's chromium,
#                                 and puppeteer-core from tests/web/package-lock.json)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
SUDO=""
[[ $(id -u) -ne 0 ]] && SUDO="sudo"
packages=(emscripten fonts-dejavu-core libglm-dev nlohmann-json3-dev libstb-dev libtinyobjloader-dev dpkg-dev cmake)
[[ ${1:-} == --test-deps ]] && packages+=(chromium nodejs npm)
need=()
for p in "${packages[@]}"; do
  # npm: any npm will do (Node.js from elsewhere brings its own)
  [[ $p == npm || $p == nodejs ]] && command -v "$p" >/dev/null && continue
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if ((${#need[@]})); then
  echo "gltutor web: installing ${need[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
if [[ ${1:-} == --test-deps ]]; then
  (cd tests/web && npm ci --no-audit --no-fund --loglevel=error)
fi

# Dear ImGui's sources, of the very version libimgui-dev is (Debian's source package), fetched
# with apt into build-web/_deps without touching the system's apt sources: a deb-src entry for
# the archive libimgui-dev comes from, in a private apt state.
imgui_version=$(dpkg-query -W -f='${source:Version}' libimgui-dev 2>/dev/null || apt-cache show libimgui-dev | sed -n 's/^Source: imgui (\(.*\))/\1/p;s/^Version: //p' | head -1)
deps=$root/build-web/_deps
imgui=$deps/imgui-$imgui_version
if [[ ! -f $imgui/imgui.cpp ]]; then
  apt_dir=$deps/apt
  rm -rf "$apt_dir" && mkdir -p "$apt_dir/sources" "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial"
  # The archive and suite that apt takes libimgui-dev from.
  read -r uri suite < <(apt-cache policy libimgui-dev | awk '/^ +[0-9]+ http/ {split($3, s, "/"); print $2, s[1]; exit}')
  cat >"$apt_dir/sources/src.sources" <<SRC
Types: deb-src
URIs: $uri
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  apt_opts=(-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$apt_dir/sources"
            -o Dir::State::Lists="$apt_dir/lists" -o Dir::Cache="$apt_dir/cache" -o Debug::NoLocking=1
            -o APT::Sandbox::User=root)
  apt-get "${apt_opts[@]}" update -qq
  (cd "$deps" && apt-get "${apt_opts[@]}" source --download-only -qq "imgui=${imgui_version}" &&
     dpkg-source -x --no-check imgui_*.dsc "$imgui" >/dev/null)
fi

# Debian's nodejs finds node-acorn (emscripten's JS optimiser) in /usr/share/nodejs; another
# Node.js on the PATH does not look there.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
werror=OFF
[[ -n ${CI:-} ]] && werror=ON  # as scripts/build.sh: CI treats the page's warnings as errors too
emcmake cmake -S . -B build-web -DCMAKE_BUILD_TYPE=Release -DGLTUTOR_IMGUI_SOURCE_DIR="$imgui" \
  -DGLTUTOR_WERROR=$werror >/dev/null
cmake --build build-web -j"${GLTUTOR_WEB_JOBS:-$(nproc)}"
ls -l build-web/gltutor.{html,js,wasm,data} | awk '{print $5, $9}'
