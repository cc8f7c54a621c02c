#!/bin/bash
# Merges the shards written by sweep.sbatch into OUT/merged/results.csv (byte for byte
# the file an unsharded sweep writes). Submit it after the array:
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID examples/slurm/merge.sbatch OUT
#
# `rocking merge` checks that the shards come from one spec and version and hold every
# case exactly once.
#SBATCH --job-name=rocking-merge
#SBATCH --output=rocking-merge-%j.out
set -euo pipefail
OUT=${1:?usage: sbatch merge.sbatch OUT}
ROCKING=${ROCKING:-rocking}
exec "$ROCKING" merge "$OUT"/shard-* --out "$OUT/merged"
