#!/usr/bin/env bash
# test.sh — set up, build, and run the whole test suite with ctest (what CI runs).
#
# Usage: ./test.sh [extra ctest arguments, e.g. -L hard]
set -euo pipefail
cd "$(dirname "$0")"
./setup.sh build
cd build
ctest --output-on-failure --parallel "$(nproc)" "$@"
