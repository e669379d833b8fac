#!/usr/bin/env bash
# .ci/sanitize.sh — CI: the whole ctest suite built with GCC under AddressSanitizer and
# UndefinedBehaviorSanitizer (build-asan). Any sanitizer report aborts its test, so it fails CI.
#
# Usage: .ci/sanitize.sh [extra ctest arguments]   (run by .ci/run after the plain builds)
# -O1, not the Release -O3: GCC compiles the sanitized SIMD templates several times slower, and
# the build dominates this step on two cores; -O1 also keeps the reports close to the source.
# -g1: file and line in the stack traces. NDEBUG is not defined: assertions are checked too.
# Leak detection is on (detect_leaks=1); a leak reported from a system library would get a
# suppressions file here, with the library and the reason.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=build-asan
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLANECAST_BUILD_BENCH=OFF \
  -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1" \
  -DCMAKE_CXX_FLAGS="$sanitize" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitize" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build_dir"
ctest --output-on-failure --parallel "$(nproc)" "$@"
