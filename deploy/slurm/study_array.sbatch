#!/bin/bash
# One task of a rollrisk study as a Slurm job array: task K runs shard K of N.
#
#   sbatch --array=1-N study_array.sbatch STUDY.toml RESULTS N
#
# Task K writes RESULTS/shard_K (part files and manifest.json). It always runs with
# --resume, so a task resubmitted alone (sbatch --array=K ... same arguments) keeps the
# cells its shard had finished and runs the rest. The array must be 1-based
# (--array=1-N, or any subset of 1-N to rerun tasks): rollrisk's --shard auto/N takes
# K = SLURM_ARRAY_TASK_ID and refuses an array holding task 0 or tasks beyond N.
# submit.sh submits this array and the merge job (merge.sbatch) in one go.
#
# Environment: ROLLRISK_BIN, the rollrisk binary (default: rollrisk on PATH).
# Threads: the task's CPUs (--cpus-per-task, below or on the sbatch command line).
#SBATCH --job-name=rollrisk-study
#SBATCH --cpus-per-task=1
#SBATCH --output=rollrisk-study-%A_%a.out
set -euo pipefail

if [ "$#" -ne 3 ]; then
    echo "usage: sbatch --array=1-N study_array.sbatch STUDY.toml RESULTS N" >&2
    exit 2
fi
study=$1
results=$2
shards=$3
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-$shards}"
rollrisk=${ROLLRISK_BIN:-rollrisk}
out="$results/shard_$SLURM_ARRAY_TASK_ID"
mkdir -p "$results"
echo "rollrisk-study: job ${SLURM_ARRAY_JOB_ID:-?}_$SLURM_ARRAY_TASK_ID on $(hostname): shard $SLURM_ARRAY_TASK_ID/$shards of $study into $out"
"$rollrisk" run "$study" --shard "auto/$shards" --out "$out" --resume --quiet \
    --threads "${SLURM_CPUS_PER_TASK:-1}"
echo "rollrisk-study: shard $SLURM_ARRAY_TASK_ID/$shards done: $(grep -o '"cells_done": *[0-9]*' "$out/manifest.json")"
