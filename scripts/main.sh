#!/usr/bin/env bash
# The main job of the README: installs, builds, and reproduces with the built-in defaults the
# thesis's chapter 8 example (Figures 6-3 and 8-1 to 8-4, into results/chapter8/) and its
# simulations: the chapter-4 foot, Spring Turkey's knee bends and Stupid Walking (chapter 9),
# walking with speed control, and the quadruped trot of Zhang et al. 2016 with its searches (into
# results/sim/; the searches take tens of minutes). Exits non-zero if a scenario fails its criteria.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
out=results/chapter8
mkdir -p "$out"
for wv in 5 10 25; do   # Figures 8-1, 8-2, 8-3: w_v = w_n/6, w_n/3, 5 w_n/6
  echo "== vmc analyze --wv $wv"
  build/vmc analyze --wv "$wv" --out "$out/analyze-wv$wv"
done
echo "== vmc locus (Figure 8-4: w_v from 1 to 60 rad/s)"
build/vmc locus --out "$out/locus-wv"
echo "== vmc saturation single-leg (section 6.1: largest vertical force against knee angle)"
build/vmc saturation single-leg --out results/saturation-single-leg
echo "== vmc forces dual-leg and trot-support (chapter 3, Zhang 2016) on example configurations"
build/vmc forces dual-leg --joints=-0.3,0.9,0.2,0.25,0.7,-0.4 --wrench=0,98.1,0
build/vmc forces trot-support
status=0
for scenario in foot-vmc foot-ik knee-bends stupid-walking walking; do
  echo "== vmc sim $scenario"
  build/vmc sim "$scenario" --out "results/sim/$scenario" || status=1
done
echo "== vmc sim stupid-walking --engine both (MuJoCo's own stepping as a second opinion)"
build/vmc sim stupid-walking --engine both --out results/sim/stupid-walking-both-engines || status=1
echo "== vmc sim trot-omni --engine both (Zhang 2016 section 6.1, Figure 7; MuJoCo's stepping beside)"
build/vmc sim trot-omni --engine both --out results/sim/trot-omni || status=1
for scenario in trot-terrain trot-impact; do  # Zhang 2016 sections 6.2 (Figure 9) and 6.3 (Figure 11)
  echo "== vmc sim $scenario"
  build/vmc sim "$scenario" --out "results/sim/$scenario" || status=1
done
echo "== vmc validate knee-bends (issue 12: the linear certificate against the nonlinear Spring Turkey)"
build/vmc validate knee-bends --out results/validate-knee-bends || status=1
echo "== beyond the paper: the largest lateral impulse survived, the top forward speed, the slowest actuator"
build/vmc sim trot-impact --search --out results/sim/trot-impact-search || status=1
build/vmc sim trot-speed --search --out results/sim/trot-speed-search || status=1
build/vmc sim trot-omni --search --engine mujoco --out results/sim/trot-omni-bandwidth-search-mujoco || status=1
build/vmc sim trot-omni --search --out results/sim/trot-omni-bandwidth-search || status=1
echo "== vmc report: one self-contained HTML page of the runs above"
build/vmc report "$out/analyze-wv5" "$out/analyze-wv10" "$out/analyze-wv25" "$out/locus-wv" \
  results/sim/foot-vmc results/sim/foot-ik results/sim/knee-bends results/sim/stupid-walking results/sim/walking \
  results/sim/stupid-walking-both-engines results/sim/trot-omni results/sim/trot-terrain results/sim/trot-impact --out results/report.html
echo
echo "main: the report of every run is $(pwd)/results/report.html"
echo "main: simulation traces, figures and summaries are in $(pwd)/results/sim"
echo "main: saturation plot in $(pwd)/results/saturation-single-leg"
echo "main: results and plots (CSV, PNG, SVG, gnuplot scripts) are in $(pwd)/$out"
exit $status
