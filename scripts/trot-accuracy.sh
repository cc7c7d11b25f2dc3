#!/usr/bin/env bash
# The quadruped's integrator choice, measured as the README's "Simulation work-precision" quotes it:
# 10 s of trot-omni with 2.5 s segments (in place, forward, left, yaw; the 10 s of bench-table's
# trot row), each configuration's torso position against a reference run (dirk-esdirk43 at
# rtol 1e-9, atol 1e-11), largest distance over the trace's rows (every 10 ms), and the CPU time
# (user + system) of a second run of the same command without --out.
#
#   scripts/build.sh && scripts/trot-accuracy.sh [OUT_DIR] [-- extra vmc sim options, e.g. --actuator sea]
#
# About 30 s for the reference and 3-6 s for each configuration. Nothing here is a test.
set -euo pipefail
cd "$(dirname "$0")/.."
vmc=${BUILD:-build}/vmc
[ -x "$vmc" ] || { echo "trot-accuracy: $vmc not built (run scripts/build.sh)" >&2; exit 2; }
out=${1:-trot-accuracy}
[ $# -gt 0 ] && shift
[ "${1:-}" = "--" ] && shift
extra=("$@")
mkdir -p "$out"
common=(trot-omni --t-end 10 --set segment_duration=2.5 --set settle=1.0 "${extra[@]}")

# NAME INTEGRATOR RTOL ATOL: the trace into OUT_DIR/NAME, and the CPU seconds of a second run
# without --out (whose figures would add gnuplot's time) on stdout.
run() {
  local status=0
  "$vmc" sim "${common[@]}" --integrator "$2" --rtol "$3" --atol "$4" --out "$out/$1" > /dev/null 2> "$out/$1.log" || status=$?
  # Exit status 1 is expected: the 2.5 s segments are too short for the scenario's criteria.
  [ "$status" -le 1 ] || { echo "trot-accuracy: $2 at rtol $3 failed (exit $status, $out/$1.log)" >&2; exit 1; }
  [ "$1" = reference ] && return
  /usr/bin/time -f "%U %S" -o "$out/$1.time" "$vmc" sim "${common[@]}" --integrator "$2" --rtol "$3" --atol "$4" \
    > /dev/null 2>&1 || true
  tail -1 "$out/$1.time" | awk '{printf "%.2f", $1 + $2}'
}

# Largest |torso position - reference| (m) over the rows both traces share (the same 10 ms grid).
distance() {
  awk -F, 'FNR == 1 {for (i = 1; i <= NF; ++i) if ($i == "q_root_0") c = i; next}
           NR == FNR {x[FNR] = $c; y[FNR] = $(c + 1); z[FNR] = $(c + 2); next}
           (FNR in x) {d = sqrt(($c - x[FNR])^2 + ($(c + 1) - y[FNR])^2 + ($(c + 2) - z[FNR])^2); if (d > m) m = d}
           END {printf "%.2g", m}' "$out/reference/trace.csv" "$out/$1/trace.csv"
}

echo "trot-accuracy: reference (dirk-esdirk43, rtol 1e-9, atol 1e-11)" >&2
run reference dirk-esdirk43 1e-9 1e-11
echo "| integrator | rtol | atol | distance from the reference over 10 s (m) | CPU s |"
echo "|---|---|---|---|---|"
for cfg in "dirk-esdirk43 1e-6 1e-6" "dirk-esdirk43 3e-5 1e-6" "dirk-esdirk43 1e-4 1e-6" \
           "dirk-ark32 1e-5 1e-6" "dirk-ark32 3e-5 1e-6" "dirk-ark32 1e-4 1e-6" "dirk-ark32 1e-3 1e-5" \
           "rosw-ros34pw2 3e-5 1e-6" "rosw-ros34pw2 1e-4 1e-6" "rosw-ros34pw2 1e-3 1e-5"; do
  read -r integrator rtol atol <<< "$cfg"
  name="$integrator-$rtol-$atol"
  cpu=$(run "$name" "$integrator" "$rtol" "$atol")
  echo "| $integrator | $rtol | $atol | $(distance "$name") | $cpu |"
done
