#!/usr/bin/env bash
# Fuzzes a parser with libFuzzer + AddressSanitizer + UBSan for a bounded time.
# Usage: scripts/fuzz.sh [SECONDS=60] [TARGET=scenario_fuzzer] [extra libFuzzer options...]
#   scenario_fuzzer:  the scenario parser, seeded from tests/data (valid and malformed scenarios);
#   telemetry_fuzzer: the telemetry readers (CCSDS KVN and XML, telemetry CSV), seeded from
#                     tests/data/telemetry and, when present, ../shared/data/ccsds.
# Builds build-fuzz/ with clang (-DVIZIR_FUZZ=ON), keeps the corpus in build-fuzz/corpus-TARGET
# between runs and writes any crashing input to build-fuzz/artifacts/. Exit status: 0 no crash,
# non-zero otherwise (libFuzzer's).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
[ $# -gt 0 ] && shift
target=scenario_fuzzer
if [ $# -gt 0 ] && [[ "$1" == *_fuzzer ]]; then target="$1"; shift; fi
case "$target" in
  scenario_fuzzer|telemetry_fuzzer) ;;
  *) echo "fuzz.sh: unknown target $target (scenario_fuzzer, telemetry_fuzzer)" >&2; exit 2 ;;
esac

builddir=build-fuzz
cmake -S . -B "$builddir" -G Ninja -DVIZIR_GUI=OFF -DVIZIR_FUZZ=ON \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build "$builddir" --target "$target" -j 2

corpus="$builddir/corpus-$target"
mkdir -p "$corpus" "$builddir/artifacts"
if [ "$target" = scenario_fuzzer ]; then
  find tests/data -name '*.json' -exec cp {} "$corpus/" \;
else
  cp tests/data/telemetry/* "$corpus/"
  if [ -d ../shared/data/ccsds ]; then
    find ../shared/data/ccsds -type f ! -name '*.md' -size -64k -exec cp {} "$corpus/" \;
  fi
fi
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
exec "$builddir/tests/fuzz/$target" "$corpus" \
     -max_total_time="$seconds" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
     -artifact_prefix="$builddir/artifacts/" -print_final_stats=1 "$@"
