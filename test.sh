#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# test.sh — set up, build, and run the whole test suite with ctest (what CI runs).
#
# Usage: ./test.sh [extra ctest arguments, e.g. -L hard]
# On a CPU with AVX-512 the suite tests both instruction sets: the bit-identity tests run under
# each, and the kernel tests run once more compiled for AVX-512 ("avx512: ..."); elsewhere AVX2.
set -euo pipefail
cd "$(dirname "$0")"
build_dir=build
./setup.sh "$build_dir"
cd "$build_dir"
ctest --output-on-failure --parallel "$(nproc)" "$@"
