#!/bin/bash
# Merge the N shard folders of a rollrisk study array into the tables one run writes.
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID merge.sbatch RESULTS N
#
# Reads RESULTS/shard_1 … RESULTS/shard_N and writes RESULTS/merged (runs.parquet,
# cells.parquet, focusing.parquet, imo.parquet, the polar diagrams, study.json).
# rollrisk merge refuses shards of another study or engine version, a missing or
# unfinished shard, naming it; the job then fails with exit code 1.
#
# Environment: ROLLRISK_BIN, the rollrisk binary (default: rollrisk on PATH).
#SBATCH --job-name=rollrisk-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=rollrisk-merge-%j.out
set -euo pipefail

if [ "$#" -ne 2 ]; then
    echo "usage: sbatch merge.sbatch RESULTS N" >&2
    exit 2
fi
results=$1
shards=$2
rollrisk=${ROLLRISK_BIN:-rollrisk}
dirs=()
for k in $(seq 1 "$shards"); do
    dirs+=("$results/shard_$k")
done
echo "rollrisk-merge: job ${SLURM_JOB_ID:-?} on $(hostname): $shards shards of $results into $results/merged"
"$rollrisk" merge "${dirs[@]}" --out "$results/merged"
