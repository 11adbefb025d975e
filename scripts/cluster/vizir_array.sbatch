#!/usr/bin/env bash
# One task of a Slurm job array (submitted by slurm_submit.sh): shard SLURM_ARRAY_TASK_ID of
# SLURM_ARRAY_TASK_COUNT of a Monte Carlo study or of a frame range.
#   vizir_array.sbatch mc SCENARIO RUNS OUTDIR [simulate options...]
#   vizir_array.sbatch frames SCENARIO OUTDIR [render options...]
#SBATCH --job-name=vizir
#SBATCH --cpus-per-task=1
#SBATCH --output=vizir-%A_%a.log
set -euo pipefail
. "${VIZIR_CLUSTER_DIR:-$(dirname "$0")}/common.sh"
: "${SLURM_ARRAY_TASK_ID:?run through sbatch --array (slurm_submit.sh)}"
: "${SLURM_ARRAY_TASK_COUNT:?run through sbatch --array (slurm_submit.sh)}"
cli="$(vizir_cli)"
shard="$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
kind="$1"; shift
case "$kind" in
  mc)
    scenario="$1" runs="$2" out="$3"; shift 3
    exec "$cli" simulate "$scenario" --monte-carlo "$runs" --shard "$shard" --threads "${SLURM_CPUS_PER_TASK:-1}" \
      "$@" --out "$out/shards/shard_$SLURM_ARRAY_TASK_ID.csv" --summary "$out/shards/shard_$SLURM_ARRAY_TASK_ID.json" ;;
  frames)
    scenario="$1" out="$2"; shift 2
    exec "$cli" render "$scenario" --shard "$shard" "$@" --out "$out" ;;
  *) die "unknown kind '$kind' (mc or frames)" ;;
esac
