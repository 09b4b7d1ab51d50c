#!/usr/bin/env bash
# Builds gltutor and runs every test (ctest), then runs the suite once more under
# AddressSanitizer and UndefinedBehaviorSanitizer, then each libFuzzer target for a bounded
# time on its seed corpus. Window tests each start an Xvfb of their own.
#   GLTUTOR_QUICK=1 scripts/test.sh     only the first part (a normal build and ctest)
#   GLTUTOR_FUZZ_SECONDS=N               seconds per fuzzer (default 60)
#   GLTUTOR_NO_WEB=1 scripts/test.sh     without building the web page (its test then skips)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
if [[ -z ${GLTUTOR_NO_WEB:-} ]]; then
  echo "== the web page"
  scripts/web.sh --test-deps
fi
jobs=$(nproc)
echo "== tests"
ctest --test-dir build --output-on-failure -j"$jobs" "$@"
[[ -n ${GLTUTOR_QUICK:-} ]] && exit 0

werror=OFF
[[ -n ${CI:-} ]] && werror=ON
echo "== tests under AddressSanitizer + UndefinedBehaviorSanitizer"
# -O1 -g1, as the sanitizers' manuals advise: reports keep their file:line stacks (most of the
# suite's time is in Mesa, not in our code). Built by clang, which compiles a sanitized file in
# half the time GCC takes (the first build is GCC's: two compilers' warnings, both as errors in CI).
sanitized_flags="-O1 -g1 -DNDEBUG"
# A build-asan/ configured for another compiler is configured afresh.
if [[ -f build-asan/CMakeCache.txt ]] && ! grep -q '^CMAKE_CXX_COMPILER:.*clang++' build-asan/CMakeCache.txt; then
  rm -rf build-asan
fi
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$sanitized_flags" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$sanitized_flags" -DGLTUTOR_SANITIZE=ON -DGLTUTOR_BENCH=OFF \
  -DGLTUTOR_WERROR=$werror >/dev/null
cmake --build build-asan -j"$jobs"
# Mesa's own allocations are not ours to answer for; ASan still reports every memory error.
# The web page's tests (WebPage.*) are left out here: the page is WebAssembly, built once and
# tested in the first pass; under the sanitizers they would run the same Chromium for two minutes.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -E '^WebPage\.' "$@"

echo "== fuzzers"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLTUTOR_FUZZ=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$sanitized_flags" -DCMAKE_C_FLAGS_RELWITHDEBINFO="$sanitized_flags" \
  -DGLTUTOR_TESTS=OFF -DGLTUTOR_BENCH=OFF >/dev/null
cmake --build build-fuzz -j"$jobs" --target fuzz_state fuzz_obj fuzz_glsl
seconds=${GLTUTOR_FUZZ_SECONDS:-60}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/state" "$work/obj" "$work/glsl"
cp tests/fuzz/corpus/state/* "$work/state/"
cp tests/fuzz/corpus/obj/* tests/data/bad_obj/* "$work/obj/"
cp tests/fuzz/corpus/glsl/* "$work/glsl/"
# A budget per input, not only crashes: one input may take 2 s and the process 1 GB (ASan's
# quarantine included; a 60 s run peaks near 500 MB). Before the nesting limit a 16 KB state of
# 8 000 nested brackets took 2.9 s and 290 MB here, so a regression of that kind fails as a
# timeout or an out-of-memory, not only as a crash.
for f in state obj glsl; do
  echo "-- fuzz_$f for ${seconds}s"
  build-fuzz/fuzz_$f -max_total_time="$seconds" -max_len=16384 -timeout=2 -rss_limit_mb=1024 \
    -print_final_stats=1 "$work/$f" 2>&1 |
    grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb)|ERROR|SUMMARY" || true
  # libFuzzer exits non-zero on a crash; PIPESTATUS keeps that.
  [[ ${PIPESTATUS[0]} -eq 0 ]] || { echo "fuzz_$f found a crash"; exit 1; }
done
echo "== all tests passed"
