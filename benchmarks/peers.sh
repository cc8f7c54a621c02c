#!/usr/bin/env bash
# The same analyses in OpenSees (an openseespy harness of the paper's A-frame: `run.py`
# with model A, fixed base, and model B, free to uplift) and in `rocking`, one after the
# other in one run: whole-process wall times (median and minimum of REPS runs of OpenSees
# and of 5·REPS runs of `rocking`) and their ratios.
#
# Usage: benchmarks/peers.sh HARNESS_DIR PYTHON [REPS]
#   HARNESS_DIR  the folder holding the harness's run.py
#   PYTHON       an interpreter that imports openseespy
#   ROCKING_RECORDS_DIR must name the folder holding elCentro.AT2.
#   ROCKING_LINK=dynamic times the binary of `cargo build --release` (default: static).
set -euo pipefail
cd "$(dirname "$0")/.."
harness="$(cd "${1:?usage: peers.sh HARNESS_DIR PYTHON [REPS]}" && pwd)"
py="${2:?usage: peers.sh HARNESS_DIR PYTHON [REPS]}"
reps="${3:-5}"
records="${ROCKING_RECORDS_DIR:?set ROCKING_RECORDS_DIR to the folder holding elCentro.AT2}"
# The binary as it is distributed on Linux: linked statically (`cargo build-static`, see
# .cargo/config.toml), which starts 0.3 to 0.6 ms sooner than the dynamically linked one of
# `cargo build --release`. ROCKING_LINK=dynamic times the latter instead.
link="${ROCKING_LINK:-static}"
if [ "$link" = static ] && [ "$(uname -s)" = Linux ] && ldd --version 2>&1 | grep -qi 'gnu\|glibc'; then
  cargo --quiet build-static
else
  link=dynamic
  cargo build --release -q -p rocking-cli
fi
bin="$PWD/target/release/rocking"
echo "rocking: $bin, linked $link"
echo

# Wall time [s] of one run of a command, output discarded, by bash's own clock (no `date`
# process inside the timed span).
once() {
  local t0=$EPOCHREALTIME
  "$@" >/dev/null 2>&1
  echo "$EPOCHREALTIME - $t0" | bc -l
}

# Median and minimum of a list of times: the median as usual, the minimum as the time
# without the other jobs of a shared machine, which only ever add to it.
med_min() {
  printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)], a[1]}'
}

ec="$records/elCentro.AT2"
printf '| analysis | OpenSees [s]: median, min | rocking [s]: median, min | ratio of medians | ratio of minima |\n| --- | --- | --- | --- | --- |\n'
# One row: REPS runs of OpenSees, then 5·REPS runs of `rocking` (which take a hundredth of
# the time), each side warm. Interleaved one by one, the first `rocking` run after each
# OpenSees run would start with caches that a 0.5 s Python process has just filled, and
# take up to twice as long as the next.
row() {
  local name="$1" ops ops_min rk rk_min
  shift
  local split
  for ((split = 1; split <= $#; split++)); do [ "${!split}" = "--" ] && break; done
  local ops_args=("${@:1:split-1}") rk_args=("${@:split+1}")
  local ops_t=() rk_t=()
  for _ in $(seq "$reps"); do ops_t+=("$(cd "$harness" && once "$py" run.py "${ops_args[@]}")"); done
  for _ in $(seq $((5 * reps))); do rk_t+=("$(once "$bin" "${rk_args[@]}")"); done
  read -r ops ops_min < <(med_min "${ops_t[@]}")
  read -r rk rk_min < <(med_min "${rk_t[@]}")
  printf '| %s | %.3f, %.3f | %.4f, %.4f | %.0f | %.0f |\n' "$name" "$ops" "$ops_min" "$rk" "$rk_min" \
    "$(echo "$ops / $rk" | bc -l)" "$(echo "$ops_min / $rk_min" | bc -l)"
}
h="0.2 3 53.7"
rk_h=(simulate --preset paper-model --harmonic 0.2,3,53.7 --duration 53.7 --dt 0.0025)
row "harmonic 0.2 g, 3 Hz, 53.7 s: fixed base (OpenSees model A)" --model A --harmonic $h --dt 0.0025 -- "${rk_h[@]}" --kind fixed
row "harmonic: flexible rocking (model B)" --model B --harmonic $h --dt 0.0025 -- "${rk_h[@]}" --kind flexible
row "harmonic: rigid rocking (rocking only; against model B)" --model B --harmonic $h --dt 0.0025 -- "${rk_h[@]}" --kind rigid
ops_ec=(--record "$ec" --time-compress 8 --pga 0.34 --tail 2 --dt 0.0025)
rk_ec=(simulate --preset paper-model --record "$ec" --time-scale 0.125 --pga 0.34 --tail 2 --dt 0.0025)
row "El Centro ×8 at 0.34 g: fixed base (model A)" --model A "${ops_ec[@]}" -- "${rk_ec[@]}" --kind fixed
row "El Centro: flexible rocking (model B)" --model B "${ops_ec[@]}" -- "${rk_ec[@]}" --kind flexible
row "El Centro: rigid rocking (rocking only; against model B)" --model B "${ops_ec[@]}" -- "${rk_ec[@]}" --kind rigid
