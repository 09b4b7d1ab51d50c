#!/usr/bin/env bash
# Builds gltutor, its web page and their packages:
#   build/gltutor_VERSION_ARCH.deb   the program (CPack; the dependencies are the Debian runtime
#                                    libraries it links, found by dpkg-shlibdeps, and
#                                    fonts-dejavu-core), with the web page in share/gltutor/web
#   build/gltutor-web-VERSION.tar.gz the web page alone: gltutor-web-VERSION/ holding the four
#                                    files a static web host serves and lessons/lecture11.json,
#                                    the built-in lesson as a file of the site (docs/web.md)
# Install the program with: sudo apt-get install ./build/gltutor_*.deb
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
scripts/web.sh
scripts/build.sh
version=$(sed -n 's/^project(gltutor VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
web=gltutor-web-$version
rm -rf "build/$web" && mkdir -p "build/$web"
cp build-web/gltutor.{html,js,wasm,data} "build/$web/"
# The built-in lesson as the program itself writes it (never a copy that could go stale): a
# template for a course's own lessons/week3.json, and what ?lesson=lecture11 opens.
mkdir -p "build/$web/lessons"
build/gltutor lesson show lecture11 --format source >"build/$web/lessons/lecture11.json"
tar -C build --owner=0 --group=0 -czf "build/$web.tar.gz" "$web"
rm -rf "build/$web"
cmake -S . -B build -DGLTUTOR_WEB_PAGE_DIR="$root/build-web" >/dev/null
cd build
cpack -G DEB
echo "gltutor: $PWD/$web.tar.gz:" && tar -tzvf "$web.tar.gz"
