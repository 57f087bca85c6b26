#!/usr/bin/env bash
# A sweep spread over a Slurm job array: task I of N runs the I-th contiguous block of the grid
# (`railfmu sweep --shard I/N` writes OUT/sweep-I-of-N.csv, shard 0 with the header), and a dependent
# job concatenates the shards in order into OUT/sweep.csv, which equals the unsharded sweep's CSV
# (apart from the wall_time_s column). A task whose runs partly fail exits non-zero, so Slurm marks it
# FAILED and the merge (afterok) does not run; its CSV still holds the rows, errors in the last column.
#
#   sbatch examples/sweep_slurm.sh examples/scenarios/sweep.toml out/sweep
#
#SBATCH --job-name=railfmu-sweep
#SBATCH --array=0-3
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
set -euo pipefail
SWEEP=${1:?usage: sbatch sweep_slurm.sh SWEEP.toml OUT}
OUT=${2:?usage: sbatch sweep_slurm.sh SWEEP.toml OUT}
N=${SLURM_ARRAY_TASK_COUNT:?submit as an array job (sbatch --array=0-(N-1))}
I=${SLURM_ARRAY_TASK_ID}
railfmu sweep "$SWEEP" --out "$OUT" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$I/$N"
# Task 0 queues the merge, which starts once every task of the array has succeeded.
if [ "$I" -eq 0 ]; then
  sbatch --dependency="afterok:${SLURM_ARRAY_JOB_ID}" --job-name=railfmu-merge --wrap \
    "cat $(for i in $(seq 0 $((N - 1))); do printf '%s ' "$OUT/sweep-$i-of-$N.csv"; done) > $OUT/sweep.csv"
fi
