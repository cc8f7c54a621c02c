#!/usr/bin/env bash
# The same analyses in OpenSees (an openseespy harness of the paper's A-frame: `run.py`
# with model A, fixed base, and model B, free to uplift) and in `rocking`, one after the
# other in one run: whole-process wall times (median and minimum of REPS runs of OpenSees
# and of 5·REPS runs of `rocking`, each spawned and timed from Python) and their ratios.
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

# Median and minimum wall time [s] of N runs of a command, output discarded: each run
# spawned by Python's `subprocess` (vfork and exec) and timed by its monotonic clock, the
# same way for both programs. Timed from bash instead, every run would include bash
# forking itself, which adds 0.5 to 0.7 ms here: nothing beside OpenSees' 0.5 s, but a
# fifth of a `rocking` run. The median is what a run usually takes, the minimum the time
# without the other jobs of a shared machine, which only ever add to it. A run that fails
# stops the script.
timed() {
  "$py" -c '
import subprocess, sys, time
n, cmd = int(sys.argv[1]), sys.argv[2:]
times = []
for _ in range(n):
    t0 = time.perf_counter()
    status = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    times.append(time.perf_counter() - t0)
    if status != 0:
        sys.exit(f"peers.sh: {cmd[0]} exited with status {status}")
times.sort()
print(times[(n - 1) // 2], times[0])
' "$@"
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
  local out
  out=$(cd "$harness" && timed "$reps" "$py" run.py "${ops_args[@]}")
  read -r ops ops_min <<<"$out"
  out=$(timed $((5 * reps)) "$bin" "${rk_args[@]}")
  read -r rk rk_min <<<"$out"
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
