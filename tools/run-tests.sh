#!/usr/bin/env bash
# All of lightpath's tests, from set-up on a fresh Debian 12 machine (README, "Build and run all
# tests"; CI runs exactly this through .ci/run):
#  1. the release build and every test (ctest labels unit, stat, regression, slow);
#  2. the sanitizer build (clang 14, AddressSanitizer + UndefinedBehaviorSanitizer, any report
#     fatal) with the unit and stat tests and the libFuzzer targets, each fuzzed for
#     LIGHTPATH_FUZZ_SECONDS (default 60) on seeds from tests/fuzz/seeds and ../shared.
# Stage 2 alone: tools/run-tests.sh --sanitizer-only.
set -euo pipefail
cd "$(dirname "$0")/.."
stages=(release sanitizer)
if [ "${1:-}" = --sanitizer-only ]; then
  stages=(sanitizer)
elif [ $# -gt 0 ]; then
  echo "usage: tools/run-tests.sh [--sanitizer-only]" >&2
  exit 2
fi

tools/install-deps.sh --sanitizer
for stage in "${stages[@]}"; do
  case $stage in
    release)
      cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
      cmake --build build -j2
      ctest --test-dir build --output-on-failure -j2
      ;;
    sanitizer)
      # -g1: line tables, enough for the reports' stack traces, and less to compile and link than -g.
      CC=clang-14 CXX=clang++-14 cmake -S . -B build-sanitizer -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
        -DLIGHTPATH_FUZZ=ON -DLIGHTPATH_FUZZ_SECONDS="${LIGHTPATH_FUZZ_SECONDS:-60}"
      cmake --build build-sanitizer -j2
      # A sanitizer report ends a process with exit code 86, not the default 1, which the
      # command-line tests would take for a refused input.
      ASAN_OPTIONS=exitcode=86 UBSAN_OPTIONS=exitcode=86:print_stacktrace=1 \
        ctest --test-dir build-sanitizer --output-on-failure -j2
      ;;
  esac
done
