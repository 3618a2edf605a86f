#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and passes the tests: installs the
# packages, builds Release and runs every test, then builds again with
# AddressSanitizer + UndefinedBehaviorSanitizer and runs the same tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh  # apt-get install of the missing Debian packages
jobs=$(nproc 2>/dev/null || echo 2)

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSTPLAN_WERROR=ON  # warnings are errors here
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
bash python/run_tests.sh build  # the Python package's pytest suite, with Debian's /usr/bin/python3
bash scripts/ci-stress.sh build  # 300 seeded random fields; fails on any collision or disagreement (~1 min)

cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTPLAN_SANITIZE=ON -DSTPLAN_BUILD_BENCH=OFF
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE no_sanitizer

# Fuzz every libFuzzer target of fuzz/ for 60 s (clang 14, ASan + UBSan).
bash scripts/fuzz.sh 60
