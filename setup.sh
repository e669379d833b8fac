#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# setup.sh — install what lanecast needs (Debian 12 packages) and build it in Release.
#
# Usage: ./setup.sh [BUILD_DIR]   (default: build)
# Installs only missing packages (apt-get, as root or through sudo), then configures with CMake
# and builds every target. run.sh and test.sh call this first; .ci/run calls test.sh.
# The build holds AVX2 and AVX-512 code and picks one at run time (docs/design.md).
set -euo pipefail
cd "$(dirname "$0")"
build_dir="${1:-build}"

packages=(
  g++ cmake ninja-build pkg-config
  libxsimd-dev                     # SIMD lanes (soa/lanes.hpp only)
  libpng-dev libdeflate-dev        # PNG output
  libopenimageio-dev openimageio-tools  # every other image format (a module loaded on first use); idiff
  libjsoncpp-dev                   # scene files with per-value source positions
  libtbb-dev                       # tile scheduling
  libcli11-dev                     # the command line
  libassimp-dev assimp-testmodels  # mesh import; W4's 2CylinderEngine.glb
  doctest-dev                      # tests
  libbenchmark-dev                 # bench/
  libembree-dev                    # bench/: the comparison peer (optional for the build)
  povray                           # bench/povray_side_by_side.sh: the POV-Ray peer (bench only)
  qemu-user                        # tests/cli/test_cpu_levels.sh: the CLI on emulated older CPUs
  gnuplot-nox                      # the plots of bench/report.sh and the accuracy report
  python3                          # bench/effect_costs.sh writes scene variants
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
