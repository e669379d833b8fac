#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# tests/consumer/run.sh — ctest's consumer tests: install the current build into a temporary
# prefix and use it from outside, as an embedder does.
#
# Usage: run.sh MODE BUILD_DIR SOURCE_DIR CXX [EXTRA_FLAGS]
#   MODE headers       compile each installed include/lanecast/*.hpp alone: -std=c++20
#                      -march=x86-64 (no AVX), only the prefix's include/ on the path
#   MODE find_package  configure and build tests/consumer/ with CMake (find_package(lanecast
#                      CONFIG REQUIRED)) and run the program
#   MODE pkg_config    build the same main.cpp with `pkg-config --cflags --libs` and run it
# CXX is the main build's compiler; EXTRA_FLAGS go to every compile and link (the sanitizer
# build passes its -fsanitize flags, which its static libraries need at the final link).
set -euo pipefail
mode="$1" build_dir="$2" src="$3" cxx="$4" extra="${5:-}"
work="$(mktemp -d "${TMPDIR:-/tmp}/lanecast-consumer-XXXXXX")"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; exit 1; }
libdir="$(dirname "$(find "$prefix" -name lanecast.pc -print -quit)")/.."
read -r -a extra_flags <<<"$extra"

case "$mode" in
headers)
  headers=("$prefix"/include/lanecast/*.hpp)
  [ "${#headers[@]}" -ge 7 ] || { echo "consumer: only ${#headers[@]} headers installed" >&2; exit 1; }
  status=0
  # Only the standard library and lanecast's own headers (tbb.hpp, the oneTBB bridge, also TBB):
  # a standard header's name has no '/' and no '.'.
  for h in "${headers[@]}"; do
    allowed='^#include ("lanecast/[a-z_]+\.hpp"|<[a-z_]+>)$'
    [ "$(basename "$h")" = tbb.hpp ] && allowed='^#include ("lanecast/[a-z_]+\.hpp"|<[a-z_]+>|<oneapi/tbb/[a-z_]+\.h>)$'
    if grep -E '^#include' "$h" | grep -Ev "$allowed"; then
      echo "consumer: FAIL: $(basename "$h") includes a header beyond the standard library" >&2
      status=1
    fi
  done
  for h in "${headers[@]}"; do
    name="lanecast/$(basename "$h")"
    printf '#include <%s>\n' "$name" >"$work/one.cpp"
    if ! "$cxx" -std=c++20 -march=x86-64 -Wall -Wextra -Wpedantic -Werror -fsyntax-only \
         -I"$prefix/include" "$work/one.cpp"; then
      echo "consumer: FAIL: <$name> does not compile alone" >&2
      status=1
    fi
  done
  [ "$status" -eq 0 ] && echo "consumer: ${#headers[@]} headers compile alone without AVX"
  exit "$status"
  ;;
find_package)
  cmake -S "$src/tests/consumer" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_CXX_FLAGS="$extra" -DCMAKE_EXE_LINKER_FLAGS="$extra" >"$work/configure.log" ||
    { cat "$work/configure.log"; exit 1; }
  cmake --build "$work/build"
  program="$work/build/consumer"
  ;;
pkg_config)
  export PKG_CONFIG_PATH="$libdir/pkgconfig"
  flags="$(pkg-config --cflags --libs lanecast lanecast-scene-json)"  # fails on a missing .pc
  read -r -a pc_flags <<<"$flags"
  "$cxx" -std=c++20 -O2 "${extra_flags[@]}" "$src/tests/consumer/main.cpp" "${pc_flags[@]}" -pthread \
    -o "$work/consumer"
  program="$work/consumer"
  ;;
*)
  echo "usage: run.sh headers|find_package|pkg_config BUILD_DIR SOURCE_DIR CXX [EXTRA_FLAGS]" >&2
  exit 2
  ;;
esac
# A shared build's libraries are found in the prefix, not in the build tree.
LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$program"
