#!/usr/bin/env bash
# Fuzzes the scenario parser with libFuzzer + AddressSanitizer + UBSan for a bounded time.
# Usage: scripts/fuzz.sh [SECONDS=60] [extra libFuzzer options...]
# Builds build-fuzz/ with clang (-DVIZIR_FUZZ=ON), seeds the corpus from tests/data (valid and
# malformed scenarios) into build-fuzz/corpus (kept between runs), and writes any crashing input
# to build-fuzz/artifacts/. Exit status: 0 no crash, non-zero otherwise (libFuzzer's).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
[ $# -gt 0 ] && shift

builddir=build-fuzz
cmake -S . -B "$builddir" -G Ninja -DVIZIR_GUI=OFF -DVIZIR_FUZZ=ON \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build "$builddir" --target scenario_fuzzer -j 2

mkdir -p "$builddir/corpus" "$builddir/artifacts"
find tests/data -name '*.json' -exec cp {} "$builddir/corpus/" \;
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
exec "$builddir/tests/fuzz/scenario_fuzzer" "$builddir/corpus" \
     -max_total_time="$seconds" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
     -artifact_prefix="$builddir/artifacts/" -print_final_stats=1 "$@"
