#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# test.sh — set up, build, and run the whole test suite with ctest (what CI runs).
#
# Usage: [LANECAST_ARCH=x86-64-v4] ./test.sh [extra ctest arguments, e.g. -L hard]
# LANECAST_ARCH=x86-64-v4 builds and tests the optional AVX-512 build in build-v4 (the same
# suite, with every kernel test also at 16 lanes); it needs a CPU with AVX-512 F/BW/DQ/VL.
set -euo pipefail
cd "$(dirname "$0")"
build_dir=build
[ "${LANECAST_ARCH:-x86-64-v3}" = x86-64-v3 ] || build_dir="build-${LANECAST_ARCH#x86-64-}"
./setup.sh "$build_dir"
cd "$build_dir"
ctest --output-on-failure --parallel "$(nproc)" "$@"
