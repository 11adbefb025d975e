#!/usr/bin/env bash
# Submits a Vizir job to Slurm as a job array, one task a shard, and for a Monte Carlo study a
# merge job that runs when every shard has succeeded (--dependency=afterok).
#   scripts/cluster/slurm_submit.sh mc SCENARIO RUNS SHARDS OUTDIR [simulate options...]
#   scripts/cluster/slurm_submit.sh frames SCENARIO SHARDS OUTDIR [render options...]
# Extra sbatch options (partition, account, time) through SBATCH_OPTS. OUTDIR must be on a file
# system the nodes share; so must vizir-cli (VIZIR_CLI) and the scenario.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/common.sh"
command -v sbatch >/dev/null || die "sbatch not found: run this on a Slurm login node"
cli="$(vizir_cli)"
kind="${1:-}"; shift || true
case "$kind" in
  mc)
    [ $# -ge 4 ] || die "usage: slurm_submit.sh mc SCENARIO RUNS SHARDS OUTDIR [simulate options...]"
    scenario="$1" runs="$2" shards="$3" out="$4"; shift 4
    whole_number "$runs" RUNS; whole_number "$shards" SHARDS
    mkdir -p "$out/shards"
    # shellcheck disable=SC2086
    array=$(VIZIR_CLI="$cli" VIZIR_CLUSTER_DIR="$here" sbatch --parsable --export=ALL ${SBATCH_OPTS:-} \
              --array=0-$((shards - 1)) "$here/vizir_array.sbatch" mc "$scenario" "$runs" "$out" "$@")
    array="${array%%;*}"
    # shellcheck disable=SC2086
    merge=$(sbatch --parsable ${SBATCH_OPTS:-} --dependency=afterok:"$array" --job-name=vizir-merge \
              --output="$out/merge.log" --wrap="'$cli' mc-merge '$out'/shards/shard_*.csv --out '$out/runs.csv' --summary '$out/percentiles.json'")
    echo "slurm_submit: array job ${array} ($shards shards), merge job ${merge%%;*} -> $out/runs.csv" ;;
  frames)
    [ $# -ge 3 ] || die "usage: slurm_submit.sh frames SCENARIO SHARDS OUTDIR [render options...]"
    scenario="$1" shards="$2" out="$3"; shift 3
    whole_number "$shards" SHARDS
    mkdir -p "$out"
    # shellcheck disable=SC2086
    array=$(VIZIR_CLI="$cli" VIZIR_CLUSTER_DIR="$here" sbatch --parsable --export=ALL ${SBATCH_OPTS:-} \
              --array=0-$((shards - 1)) "$here/vizir_array.sbatch" frames "$scenario" "$out" "$@")
    echo "slurm_submit: array job ${array%%;*} ($shards shards) -> $out/frame_*.png" ;;
  *) die "usage: slurm_submit.sh mc|frames ... (see the script's header)" ;;
esac
