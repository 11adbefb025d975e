#!/usr/bin/env bash
# A Monte Carlo study in SHARDS shards run by GNU parallel (one machine or several, with
# parallel's --sshlogin), merged by `vizir-cli mc-merge`: the merged files equal those of the
# study run whole, byte for byte (runs are drawn from seed S + k whatever the shard).
#   scripts/cluster/mc_parallel.sh [-j JOBS] SCENARIO RUNS SHARDS OUTDIR [simulate options...]
# Writes OUTDIR/shards/shard_I.{csv,json}, then OUTDIR/runs.csv and OUTDIR/percentiles.json.
# Extra options (--seed, --route, --step, spreads, ...) go to every shard. Other parallel
# options (e.g. --sshlogin) through PARALLEL_OPTS.
set -euo pipefail
. "$(dirname "$0")/common.sh"
jobs=""
if [ "${1:-}" = "-j" ]; then jobs="$2"; shift 2; fi
[ $# -ge 4 ] || die "usage: mc_parallel.sh [-j JOBS] SCENARIO RUNS SHARDS OUTDIR [simulate options...]"
scenario="$1" runs="$2" shards="$3" out="$4"; shift 4
whole_number "$runs" RUNS; whole_number "$shards" SHARDS
command -v parallel >/dev/null || die "GNU parallel is not installed (apt-get install parallel)"
cli="$(vizir_cli)"
mkdir -p "$out/shards"
# shellcheck disable=SC2086
parallel --will-cite --halt now,fail=1 ${jobs:+-j "$jobs"} ${PARALLEL_OPTS:-} \
  "$cli" simulate "$scenario" --monte-carlo "$runs" --shard {}/"$shards" --threads 1 "$@" \
  --out "$out/shards/shard_{}.csv" --summary "$out/shards/shard_{}.json" \
  ::: $(seq 0 $((shards - 1)))
"$cli" mc-merge "$out"/shards/shard_*.csv --out "$out/runs.csv" --summary "$out/percentiles.json"
echo "mc_parallel: $runs runs in $shards shards: $out/runs.csv, $out/percentiles.json"
