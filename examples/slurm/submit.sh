#!/bin/bash
# Submits a sweep as a job array of N shards and its merge, which starts only when every
# task of the array has succeeded (--dependency=afterok). Prints the two job ids.
#
#   examples/slurm/submit.sh SPEC.toml OUT N
#
# Extra sbatch options (partition, account, time) go in SBATCH_OPTS, e.g.
#   SBATCH_OPTS="--partition=short --time=01:00:00" examples/slurm/submit.sh ...
set -euo pipefail
SPEC=${1:?usage: submit.sh SPEC.toml OUT N}
OUT=${2:?usage: submit.sh SPEC.toml OUT N}
N=${3:?usage: submit.sh SPEC.toml OUT N}
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$OUT"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTS:-} --array="0-$((N - 1))" --chdir="$PWD" \
  --output="$OUT/sweep-%A_%a.out" "$HERE/sweep.sbatch" "$SPEC" "$OUT")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_OPTS:-} --dependency="afterok:$array" --chdir="$PWD" \
  --output="$OUT/merge-%j.out" "$HERE/merge.sbatch" "$OUT")
echo "$array ${merge%%;*}"
