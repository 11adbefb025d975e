#!/usr/bin/env bash
# Headless frames of `vizir-cli render` in SHARDS contiguous time ranges run by GNU parallel,
# all into OUTDIR under the names of a whole run (frame_K.png, K counted from --from).
#   scripts/cluster/frames_parallel.sh [-j JOBS] SCENARIO SHARDS OUTDIR [render options...]
# Render options (--from, --to, --fps, --size, --view, --route) must be the same for every shard
# (they are: the script passes them on); --video is refused per shard, encode afterwards:
#   ffmpeg -framerate F -i OUTDIR/frame_%05d.png -pix_fmt yuv420p out.mp4
set -euo pipefail
. "$(dirname "$0")/common.sh"
jobs=""
if [ "${1:-}" = "-j" ]; then jobs="$2"; shift 2; fi
[ $# -ge 3 ] || die "usage: frames_parallel.sh [-j JOBS] SCENARIO SHARDS OUTDIR [render options...]"
scenario="$1" shards="$2" out="$3"; shift 3
whole_number "$shards" SHARDS
command -v parallel >/dev/null || die "GNU parallel is not installed (apt-get install parallel)"
cli="$(vizir_cli)"
mkdir -p "$out"
# shellcheck disable=SC2086
parallel --will-cite --halt now,fail=1 ${jobs:+-j "$jobs"} ${PARALLEL_OPTS:-} \
  "$cli" render "$scenario" --shard {}/"$shards" "$@" --out "$out" ::: $(seq 0 $((shards - 1)))
echo "frames_parallel: $(ls "$out" | grep -c '^frame_.*\.png$') frames in $out"
