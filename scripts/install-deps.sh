#!/usr/bin/env bash
# Installs the Debian packages vmc needs, and nothing when they are all present (idempotent).
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev                 # linear algebra
  libcli11-dev                  # command-line parsing
  nlohmann-json3-dev            # JSON output
  libtomlplusplus-dev           # TOML config files
  libgnuplot-iostream-dev libboost-iostreams-dev libboost-filesystem-dev libboost-system-dev
  gnuplot-nox fonts-dejavu-core # plots: pngcairo and svg terminals, a font for their text
  libgtest-dev libbenchmark-dev # tests and benchmarks
  libopenmpi-dev openmpi-bin    # distributed sweeps (mpirun)
  libnlopt-cxx-dev              # gain tuning
  libsundials-dev               # CVODE and ARKODE: the simulations' integrators
  libmujoco-dev                 # rigid-body dynamics behind the simulations (MJCF models)
  chromium                      # vmc report --pdf, and the test that opens the HTML report headless
  liblapacke-dev libopenblas-dev  # dqds for singular values, zgemm, dggevx: faster than Eigen (README)
  libboost-dev                  # Boost.Multiprecision: 50-digit references in the analysis tests
  jq                            # scripts/bench-table.sh reads the benchmarks' JSON
  libgoogle-perftools-dev       # tcmalloc for the vmc program: 11 % less CPU per analysis point (README)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -q
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
