#!/usr/bin/env bash
# The sanitizer build CI runs after the normal one: AddressSanitizer + UndefinedBehaviorSanitizer
# (leak detection on), -O1 without debug info, benchmarks off, in its own folder build-sanitize/,
# then the whole ctest suite against it (the CLI tests and the fuzz test run the sanitized vmc).
# LeakSanitizer suppressions (scripts/lsan-suppressions.txt) cover third-party libraries only.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Sanitize -DVMC_BUILD_BENCHMARKS=OFF
cmake --build build-sanitize -j "$(nproc)"
# halt_on_error / -fno-sanitize-recover: the first finding ends the process with a report, so
# the test that ran it fails (the fuzz test also looks for the report's text on stderr).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan-suppressions.txt:print_suppressions=0"
# OpenMPI's ranks leak at exit from plugins it has already unloaded: LeakSanitizer reports those
# frames as "<unknown module>", which no suppression can name (measured: 116 kB in 3343
# allocations per rank, none with a vmc frame). The tests that start ranks therefore run with
# ASan and UBSan on but leak detection off; every other test keeps leak detection.
mpi_tests="^SweepCommand\.(TwoThreadsAndTwoMpiRanksWriteIdenticalFiles|MpiRanksTakeChunksDynamicallyAndTheFileIsTheSame)\$"
# The quadruped's acceptance executable (label acceptance: six 80 s trots and bisections, 5 CPU
# minutes in Release under load) is left out here: its code paths are the ones the fast quadruped tests run
# under the sanitizers, and instrumented it would add a quarter of an hour to CI for no new path.
# SimTune.RobustWalkingGainsHoldOverEveryPerturbation (a tune of nine 5 s walks per evaluation, 22 s
# in Release) passes its 300 s limit only uninstrumented; its paths (sim tuning, perturbations) run
# under the sanitizers in SimTune.HeightTrackingImprovesWhileStillWalking and
# SimSweep.PerturbationsGiveTheWorstCaseOverTheirRuns.
long_tests="^SimTune\.RobustWalkingGainsHoldOverEveryPerturbation\$"
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -E "${mpi_tests}|${long_tests}" -LE acceptance
ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
  ctest --test-dir build-sanitize --output-on-failure -R "${mpi_tests}"
