#!/usr/bin/env bash
# The cluster drivers of scripts/cluster/ end to end:
#   cluster_check.sh CLI SCENARIO WORK mc-parallel|mc-slurm|frames-parallel
# mc-*: a Monte Carlo study in 2 shards (GNU parallel, or a Slurm job array through the stand-in
# sbatch of tests/cluster/fake_slurm) merged by mc-merge must equal the study run whole byte for
# byte. frames-parallel: 2 shards of render give the whole run's frame names, each frame once.
set -euo pipefail
cli="$1" scenario="$2" work="$3" mode="$4"
repo="$(cd "$(dirname "$0")/../.." && pwd)"
export VIZIR_CLI="$cli"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
mc=(--route 1 --monte-carlo 5 --seed 7)
case "$mode" in
  mc-parallel|mc-slurm)
    "$cli" simulate "$scenario" "${mc[@]}" --out "$work/whole.csv" --summary "$work/whole.json"
    if [ "$mode" = mc-parallel ]; then
      bash "$repo/scripts/cluster/mc_parallel.sh" -j 2 "$scenario" 5 2 "$work/split" --route 1 --seed 7
    else
      export FAKE_SLURM_LOG="$work/sbatch.log"
      PATH="$repo/tests/cluster/fake_slurm:$PATH" \
        bash "$repo/scripts/cluster/slurm_submit.sh" mc "$scenario" 5 2 "$work/split" --route 1 --seed 7
      grep -q "array=0-1" "$work/sbatch.log" || fail "no job array of 2 tasks submitted"
    fi
    [ -f "$work/split/shards/shard_0.csv" ] && [ -f "$work/split/shards/shard_1.csv" ] || fail "a shard is missing"
    cmp "$work/whole.csv" "$work/split/runs.csv" || fail "merged runs.csv differs from the whole study's"
    cmp "$work/whole.json" "$work/split/percentiles.json" || fail "merged percentiles differ from the whole study's"
    echo "ok: $mode: 2 shards merged equal the whole study" ;;
  frames-parallel)
    opts=(--route 1 --fps 0.5 --size 96x54)
    "$cli" render "$scenario" "${opts[@]}" --out "$work/whole" >/dev/null
    bash "$repo/scripts/cluster/frames_parallel.sh" -j 2 "$scenario" 2 "$work/split" "${opts[@]}"
    whole=$(cd "$work/whole" && ls frame_*.png | tr '\n' ' ')
    split=$(cd "$work/split" && ls frame_*.png | tr '\n' ' ')
    [ -n "$whole" ] || fail "the whole run wrote no frame"
    [ "$whole" = "$split" ] || fail "frame names differ: whole [$whole] split [$split]"
    [ "$(echo "$whole" | wc -w)" -ge 3 ] || fail "too few frames to split: $whole"
    ls "$work/split" | grep -q tmp && fail "a temporary was left"
    echo "ok: frames-parallel: $(echo "$whole" | wc -w) frames, the same names as the whole run" ;;
  *) fail "unknown mode $mode" ;;
esac
