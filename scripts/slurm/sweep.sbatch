#!/usr/bin/env bash
# One voxlab sweep as a Slurm job array plus a dependent merge job.
#
#   sbatch --array=0-7 scripts/slurm/sweep.sbatch CONFIG OUT [voxlab run options...]
#
# Each array task runs one shard (`--shard auto`: contiguous build groups balanced by estimated
# cost, read from SLURM_ARRAY_TASK_ID / _MIN / _COUNT) into OUT/shard-<task>; the array's first
# task submits `voxlab merge` of every shard into OUT, to start once every task has succeeded
# (afterok). A failed or cancelled task leaves its shard resumable: rerun that task with the same
# command plus --resume (sbatch --array=<task> ...), then merge by hand:
#   build/bin/voxlab merge --out OUT OUT/shard-*
# Submit from the repository root (the configs' relative paths are relative to it). Logs:
# voxlab-<job>_<task>.out and voxlab-<job>-merge.out in the submit folder (VOXLAB_SLURM_LOGS
# names another folder for the merge job's log).
#SBATCH --job-name=voxlab-sweep
#SBATCH --ntasks=1
#SBATCH --output=voxlab-%A_%a.out
set -euo pipefail
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=0-N scripts/slurm/sweep.sbatch CONFIG OUT [voxlab run options...]" >&2
  exit 2
fi
CONFIG=$1
OUT=$2
shift 2
cd "${SLURM_SUBMIT_DIR:-.}"
VOXLAB=${VOXLAB:-build/bin/voxlab}
THREADS=${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-1}}
if [ "$SLURM_ARRAY_TASK_ID" = "${SLURM_ARRAY_TASK_MIN:-0}" ]; then
  # The merge waits for the whole array and merges every shard the array made.
  sbatch --parsable --job-name=voxlab-merge --dependency="afterok:${SLURM_ARRAY_JOB_ID}" \
    --output="${VOXLAB_SLURM_LOGS:-.}/voxlab-%j-merge.out" \
    --wrap="'$VOXLAB' merge --out '$OUT' '$OUT'/shard-*"
fi
exec "$VOXLAB" run "$CONFIG" --shard auto --threads "$THREADS" --no-progress \
  --out "$OUT/shard-$SLURM_ARRAY_TASK_ID" "$@"
