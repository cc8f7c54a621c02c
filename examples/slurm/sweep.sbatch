#!/bin/bash
# One shard of a sweep per task of a Slurm job array: task K of N runs
#   rocking sweep SPEC --shard K/N --out OUT/shard-K --resume
# so a task that is requeued or resubmitted completes its shard without redoing its rows.
#
#   sbatch --array=0-7 examples/slurm/sweep.sbatch SPEC.toml OUT     # 8 shards
#
# then merge them with examples/slurm/merge.sbatch after the array (submit.sh does both).
# A task exits 1 when some of its cases failed (their rows say outcome = error).
#SBATCH --job-name=rocking-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=rocking-sweep-%A_%a.out
set -euo pipefail
SPEC=${1:?usage: sbatch --array=0-(N-1) sweep.sbatch SPEC.toml OUT}
OUT=${2:?usage: sbatch --array=0-(N-1) sweep.sbatch SPEC.toml OUT}
ROCKING=${ROCKING:-rocking}            # the binary (cargo install --path crates/rocking-cli)
K=${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=0-(N-1)}
N=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX + 1))}
exec "$ROCKING" sweep "$SPEC" --shard "$K/$N" --out "$OUT/shard-$K" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --resume
