#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang 14, ASan + UBSan) in build-fuzz
# and runs each for N seconds (default 60; first argument overrides).
# Fails on any crash, leak, timeout (10 s for one input) or out-of-memory
# (2 GiB); a finding is left as build-fuzz/findings/<target>/crash-* etc.
#   bash scripts/fuzz.sh        # 60 s per target, as CI does
#   bash scripts/fuzz.sh 600    # ten minutes per target
# Corpora grow in build-fuzz/corpus/<target> (seeded from fuzz/corpus/),
# so a second run continues where the first stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"

missing=()
for p in clang-14 libfuzzer-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "fuzz: installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSTPLAN_FUZZ=ON -DSTPLAN_BUILD_TESTS=OFF -DSTPLAN_BUILD_BENCH=OFF
cmake --build build-fuzz -j"$(nproc 2>/dev/null || echo 2)" --target fuzz_all

targets=(fuzz_scenario fuzz_plan fuzz_check fuzz_planner)
status=0
for t in "${targets[@]}"; do
  corpus="build-fuzz/corpus/$t"
  findings="build-fuzz/findings/$t"
  mkdir -p "$corpus" "$findings"
  cp -n fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null || true
  dict=()
  [ -f "fuzz/dict/$t.dict" ] && dict=(-dict="fuzz/dict/$t.dict")
  echo "fuzz: $t for ${seconds} s"
  # -max_len keeps one input small enough to run in milliseconds; the
  # readers' size limits are tested in tests/hardening, not here.
  if ! ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
      "build-fuzz/fuzz/$t" "$corpus" "${dict[@]}" -max_total_time="$seconds" \
      -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=8192 \
      -artifact_prefix="$findings/" -print_final_stats=1 2>"build-fuzz/$t.log"; then
    echo "fuzz: $t FAILED (see build-fuzz/$t.log and $findings/)"
    tail -n 40 "build-fuzz/$t.log"
    status=1
  else
    grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb)|#[0-9]+ *DONE" "build-fuzz/$t.log" || true
  fi
done
exit "$status"
