#!/usr/bin/env bash
# Issue 10's speed table in one run: every ratio the issue names against its target, with the
# peer measured in the same run (MuJoCo's native stepping, built with the project; Octave with
# octave-control when installed, its rows marked "skipped" otherwise), then the two MPI rows.
#
#   scripts/build.sh && scripts/bench-table.sh [OUT_DIR]      # a few minutes; OUT_DIR: bench-table
#
# Prints a Markdown table (work, vmc, peer, ratio, target, met) and the machine it ran on; keeps
# the benchmarks' JSON and the sweeps' timings in OUT_DIR. Nothing here is a test: speed targets are
# measured, never asserted (the tests stay fast and load-independent).
#
# Parallel efficiency: T(1 rank) / (2 T(2 ranks)), wall time of whole `vmc sweep` runs (MPI start-up
# and the final merge included), best of interleaved rounds. Every rank, and the one-rank run, runs
# in a session of its own (setsid): Linux's autogroup scheduler gives each session one share of a
# loaded machine however many processes it has, so without it two ranks could never be faster than
# one while other work runs. Wall time still moves with the machine's load, so the table also gives
# the CPU-time estimate T_cpu(1 rank) / (2 max over ranks of T_cpu(rank)), what an unloaded machine
# would show (a waiting MPI rank busy-polls: its wait is CPU time too).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build}
out=${1:-bench-table}
rounds=${ROUNDS:-2}
bench=$build/benchmarks/vmc_benchmarks
vmc=$build/vmc
for f in "$bench" "$vmc"; do
  [ -x "$f" ] || { echo "bench-table: $f not built (run scripts/build.sh)" >&2; exit 2; }
done
command -v jq > /dev/null || { echo "bench-table: needs jq (scripts/install-deps.sh)" >&2; exit 2; }
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u '+%Y-%m-%d %H:%M UTC')

echo "bench-table: analysis rows (medians of 3; Octave peer if installed)" >&2
"$bench" --benchmark_min_time=0.5 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_filter='^(AnalysisChapterEightPoint|FrequencyResponseSisoClosedLoopActual|FrequencyResponseMimo12x12/24|Sigma12x12FullPipeline)$' \
  --benchmark_out="$out/analysis.json" --benchmark_out_format=json > "$out/analysis.txt"
echo "bench-table: simulation rows (work-precision, the trot's first 10 s)" >&2
"$bench" --benchmark_filter='^(WorkPrecision/(stupid-walking|trot-omni)/(mujoco-euler/dt=0.001|dirk-esdirk43/rtol=(1e-06|3e-05|0.0001|0.001),atol=[^,/]*|dirk-esdirk43/rtol=1e-06,atol=1e-08,newton=fresh|cvode-bdf/rtol=0.0001,atol=[^,/]*)|WorkPrecision/trot-omni/dirk-ark32/rtol=(0.0001|0.001),atol=[^,/]*|WorkPrecision/(stupid-walking|trot-omni)/rosw-ros34pw2/rtol=(3e-05|0.0001|0.001),atol=[^,/]*|BM_TrotOmniCvodeAgainstMujoco/.*)(/iterations:1)?$' \
  --benchmark_out="$out/simulation.json" --benchmark_out_format=json > "$out/simulation.txt"

# --- Sweeps: one rank, two ranks; wall of the whole command, CPU of each rank.
# time_sweep NAME RANKS SPEC: appends "wall cpu_total cpu_max_rank" to $out/NAME.times
time_sweep() {
  local name=$1 ranks=$2 spec=$3 csv="$out/$1.$2.csv" t="$out/$1.$2.time"
  rm -f "$csv" "$t".*
  local start end
  start=$(date +%s.%N)
  if [ "$ranks" = 1 ]; then
    setsid -w /usr/bin/time -f "%U %S" -o "$t.0" "$vmc" sweep "$spec" -j 1 --out "$csv" > /dev/null 2>&1
  else
    mpirun -np "$ranks" setsid -w sh -c '/usr/bin/time -f "%U %S" -o "$0.$OMPI_COMM_WORLD_RANK" "$@"' "$t" \
      "$vmc" sweep "$spec" -j 1 --out "$csv" > /dev/null 2>&1
  fi
  end=$(date +%s.%N)
  cat "$t".* | awk -v wall="$(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')" \
    '{c = $1 + $2; total += c; if (c > max) max = c} END {printf "%.3f %.3f %.3f\n", wall, total, max}' >> "$out/$name.$ranks.times"
}
best() { sort -n -k"$2" "$1" | head -1 | cut -d' ' -f"$2"; }  # least value of column $2

for sweep in mpi-analysis unequal-cost; do
  rm -f "$out/$sweep".*.times
  n=$rounds
  # Both sweeps take 10-13 s of one core: two rounds each, the best of each kept (one round of the
  # unequal-cost sweep read 1.19 where its next two gave 1.03 and 1.08).
  for ((r = 0; r < n; ++r)); do
    echo "bench-table: sweep $sweep, round $((r + 1)) of $n" >&2
    time_sweep "$sweep" 1 "benchmarks/sweeps/$sweep.toml"
    time_sweep "$sweep" 2 "benchmarks/sweeps/$sweep.toml"
  done
  cmp -s "$out/$sweep.1.csv" "$out/$sweep.2.csv" || { echo "bench-table: $sweep: 1 and 2 ranks wrote different files" >&2; exit 1; }
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

# --- The table.
js() { jq -r --arg n "$2" ".benchmarks[] | select(.name == \$n) | .$3 // empty" "$out/$1.json"; }
fmt() { [ -z "$1" ] && echo "–" || printf "%.3g" "$1"; }
met() { [ -z "$1" ] && echo "skipped" || (awk -v v="$1" -v t="$3" "BEGIN {exit !(v $2 t)}" && echo yes || echo no); }
row() { echo "| $1 | $2 | $3 | $4 | $5 | $6 |"; }

echo "| work | vmc | peer | ratio | target | met |"
echo "|---|---|---|---|---|---|"
# Stupid Walking: the cheapest configuration at <= 1e-4 m against MuJoCo 1 ms.
wp=WorkPrecision/stupid-walking
mj_ms=$(jq -r ".benchmarks[] | select(.name | startswith(\"$wp/mujoco-euler/dt=0.001\")) | .cpu_per_sim_s * 1000" "$out/simulation.json")
# (Not the newton=fresh row: a comparison, not a configuration a user can pick.)
read -r sw_name sw_ms sw_ratio sw_rt < <(jq -r "[.benchmarks[] | select((.name | startswith(\"$wp/\")) and (.name | test(\"mujoco|newton=fresh\") | not) and .error_m <= 1e-4)]
  | sort_by(.ratio_vs_mujoco) | .[0] | \"\(.name | sub(\"$wp/\"; \"\") | sub(\"/iterations:1\"; \"\")) \(.cpu_per_sim_s * 1000) \(.ratio_vs_mujoco) \(.faster_than_real_time)\"" "$out/simulation.json")
row "Stupid Walking, CPU ms per simulated s at ≤ 1e-4 m ($sw_name) / MuJoCo mj_step 1 ms" "$(fmt "$sw_ms")" "$(fmt "$mj_ms")" "$(fmt "$sw_ratio")" "≤ 5" "$(met "$sw_ratio" '<=' 5)"
row "same, × real time (one core)" "$(fmt "$sw_rt")" "" "" "≥ 30" "$(met "$sw_rt" '>=' 30)"
for cfg in "dirk-esdirk43/rtol=1e-06,atol=1e-08" "dirk-esdirk43/rtol=0.0001,atol=1e-06" "cvode-bdf/rtol=0.0001,atol=1e-06"; do
  n="$wp/$cfg/iterations:1"
  row "Stupid Walking, $cfg, error $(fmt "$(js simulation "$n" error_m)") m" "$(fmt "$(js simulation "$n" 'cpu_per_sim_s * 1000')")" "$(fmt "$mj_ms")" "$(fmt "$(js simulation "$n" ratio_vs_mujoco)")" "" ""
done
# The trot's 10 s with the default integrator, then with the Rosenbrock-W method at rtol 1e-4.
for trot_cfg in "default|default engine (dirk-esdirk43, rtol 1e-6)" "rosw_rtol_1e_4|rosw-ros34pw2, rtol 1e-4"; do
  trot="BM_TrotOmniCvodeAgainstMujoco/${trot_cfg%%|*}/iterations:1"
  trot_rt=$(js simulation "$trot" cvode_cpu_real_time_factor)
  row "trot-omni (18 DOF), × real time (CPU), ${trot_cfg#*|}, first 10 s; peer: MuJoCo 1 ms" "$(fmt "$trot_rt")" "$(fmt "$(js simulation "$trot" mujoco_cpu_real_time_factor)")" "$(fmt "$(js simulation "$trot" cvode_over_mujoco_cpu)") × MuJoCo" "≥ 10" "$(met "$trot_rt" '>=' 10)"
done
# The default, its variants, then the three-stage dirk-ark32 (the cheapest on the trot's first
# second with ideal actuators; scripts/trot-accuracy.sh for 10 s and other actuators).
for cfg in "dirk-esdirk43/rtol=1e-06,atol=1e-08" "dirk-esdirk43/rtol=1e-06,atol=1e-08,newton=fresh" "dirk-esdirk43/rtol=0.0001,atol=1e-06" "dirk-esdirk43/rtol=0.001,atol=1e-05" "dirk-ark32/rtol=0.0001,atol=1e-06" "dirk-ark32/rtol=0.001,atol=1e-05" "rosw-ros34pw2/rtol=0.0001,atol=1e-06"; do
  n="WorkPrecision/trot-omni/$cfg/iterations:1"
  row "trot-omni, first 1 s, $cfg, error $(fmt "$(js simulation "$n" error_m)") m, × real time" "$(fmt "$(js simulation "$n" faster_than_real_time)")" "" "$(fmt "$(js simulation "$n" ratio_vs_mujoco)") × MuJoCo" "≥ 10" "$(met "$(js simulation "$n" faster_than_real_time)" '>=' 10)"
done
# Analysis rows: microseconds of thread CPU; peer = Octave (cputime, one BLAS thread).
analysis_row() {  # label benchmark scale unit target_us ratio_target
  local n="$2_median" us peer ratio
  us=$(js analysis "$n" us_per_item)
  peer=$(js analysis "$n" peer_us)
  ratio=$(js analysis "$n" ratio_vs_peer)
  local t="≤ $(awk -v t="$5" -v s="$3" 'BEGIN {print t / s}') $4"
  local m
  m=$(met "$us" '<=' "$5")
  if [ -n "$6" ]; then t="$t, ≥ $6× Octave"; [ -n "$ratio" ] && m="$m; ratio $(met "$ratio" '>=' "$6")" || m="$m; ratio skipped"; fi
  row "$1" "$(fmt "$(awk -v v="$us" -v s="$3" 'BEGIN {print v / s}')") $4" \
    "$([ -n "$peer" ] && echo "$(fmt "$(awk -v v="$peer" -v s="$3" 'BEGIN {print v / s}')") $4" || echo "skipped (no Octave)")" "$(fmt "$ratio")" "$t" "$m"
}
analysis_row "full chapter-8 analysis, one point, 1 thread" AnalysisChapterEightPoint 1 µs 50 15
analysis_row "SISO CL′, 10⁴ frequencies" FrequencyResponseSisoClosedLoopActual 1 µs 100 ""
analysis_row "12×12 MIMO, 24 states, 10⁴ frequencies, freqresp" FrequencyResponseMimo12x12/24 1000 ms 60000 ""
analysis_row "same, sigma (response + all singular values)" Sigma12x12FullPipeline 1000 ms 150000 ""
# MPI rows.
for sweep in mpi-analysis unequal-cost; do
  w1=$(best "$out/$sweep.1.times" 1); w2=$(best "$out/$sweep.2.times" 1)
  c1=$(best "$out/$sweep.1.times" 2); c2=$(best "$out/$sweep.2.times" 3)
  eff_wall=$(awk -v a="$w1" -v b="$w2" 'BEGIN {print a / (2 * b)}')
  eff_cpu=$(awk -v a="$c1" -v b="$c2" 'BEGIN {print a / (2 * b)}')
  if [ "$sweep" = mpi-analysis ]; then
    row "sweep of $(fmt "$w1") s (800 000 analysis points), 2 MPI ranks: parallel efficiency, wall (CPU-time estimate)" \
      "$(fmt "$(awk -v e="$eff_wall" 'BEGIN {print 100 * e}')") % ($(fmt "$(awk -v e="$eff_cpu" 'BEGIN {print 100 * e}')") %)" "" "" "≥ 85 %" \
      "$(met "$eff_wall" '>=' 0.85) ($(met "$eff_cpu" '>=' 0.85))"
  else
    row "sweep of $(fmt "$w1") s, 40 knee-bend runs of 0.25–10 s simulated (cost ×40), 2 ranks: time / ideal (T₁/2), wall (CPU-time estimate)" \
      "$(fmt "$(awk -v e="$eff_wall" 'BEGIN {print 1 / e}')") ($(fmt "$(awk -v e="$eff_cpu" 'BEGIN {print 1 / e}')"))" "" "" "≤ 1.2" \
      "$(met "$(awk -v e="$eff_wall" 'BEGIN {print 1 / e}')" '<=' 1.2) ($(met "$(awk -v e="$eff_cpu" 'BEGIN {print 1 / e}')" '<=' 1.2))"
  fi
done
echo
echo "Machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores," \
  "$(awk '/MemTotal/ {printf "%.0f GB", $2 / 1048576}' /proc/meminfo); load average $load_before before, $load_after after;" \
  "octave: $(command -v octave > /dev/null && octave --version | head -1 || echo none); $started."
