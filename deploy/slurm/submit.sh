#!/bin/bash
# Submit a rollrisk study to Slurm: an array of N shard tasks and a merge job that runs
# when every task has succeeded (--dependency=afterok).
#
#   deploy/slurm/submit.sh STUDY.toml RESULTS N          # the whole study
#   deploy/slurm/submit.sh STUDY.toml RESULTS N K[,K…]   # rerun tasks K (they resume)
#
# Writes RESULTS/shard_1 … RESULTS/shard_N, RESULTS/merged (the tables) and the jobs'
# logs in RESULTS/logs. Prints "array JOBID merge JOBID".
#
# Environment: ROLLRISK_BIN, the rollrisk binary (default: rollrisk on PATH, as seen by
# the compute nodes); ROLLRISK_SBATCH_OPTS, more sbatch options for both jobs (e.g.
# "--partition=long --time=02:00:00"); ROLLRISK_ARRAY_OPTS, for the array only
# (e.g. "--cpus-per-task=8").
set -euo pipefail

if [ "$#" -lt 3 ] || [ "$#" -gt 4 ]; then
    echo "usage: $0 STUDY.toml RESULTS N [TASKS]" >&2
    exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
study=$(realpath "$1")
results=$(realpath -m "$2")
shards=$3
tasks=${4:-1-$shards}
case $shards in
    '' | *[!0-9]* | 0*)
        echo "$0: N = '$shards': must be a whole number ≥ 1" >&2
        exit 2
        ;;
esac
mkdir -p "$results/logs"
# shellcheck disable=SC2086 # the options are word-split on purpose
array=$(sbatch --parsable ${ROLLRISK_SBATCH_OPTS:-} ${ROLLRISK_ARRAY_OPTS:-} \
    --array="$tasks" --output="$results/logs/%x-%A_%a.out" \
    "$here/study_array.sbatch" "$study" "$results" "$shards")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${ROLLRISK_SBATCH_OPTS:-} --dependency="afterok:$array" \
    --output="$results/logs/%x-%j.out" "$here/merge.sbatch" "$results" "$shards")
merge=${merge%%;*}
echo "array $array merge $merge"
