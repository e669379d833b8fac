#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# .ci/fuzz.sh — CI: the Clang build (build-fuzz, -O1, coverage + ASan + UBSan on every target):
# the ctest suite built with Clang, then the libFuzzer harnesses of tests/fuzz (README.md there):
# every corpus input replayed, then each harness fuzzed for a bounded time.
#
# Usage: .ci/fuzz.sh            (run by .ci/run; LANECAST_FUZZ_SEED=N picks another mutation sequence)
# The bounded fuzzing is reproducible: a fixed seed and a fixed number of runs per harness (about
# 40 s each on CI's two cores), so what passes on one machine passes on the next, and a finding
# is a regression of the code, not of the dice. Open-ended fuzzing, where new findings come
# from, is the long run of tests/fuzz/README.md.
# Corpus: the seeds below, gathered from the tree and the assimp-testmodels package at run time,
# plus tests/fuzz/corpus/<harness>/, which holds only inputs the fuzzers found (each one a
# regression: it must pass the replay). New inputs go to a scratch directory, never into the
# tree; a finding fails CI and is kept in build-fuzz/findings/<harness>/, whose path is printed.
# tests/fuzz/corpus/mesh/crash-truncated-binary-ply (cube_binary.ply without its last 30 bytes)
# passes only while mesh_import validates assimp's data structure before triangulating:
# without that, assimp's triangulation reads past the truncated faces.
set -euo pipefail
shopt -s nullglob  # an empty or missing corpus directory contributes no inputs
cd "$(dirname "$0")/.."
src="$PWD"
build_dir="$src/build-fuzz"
fuzz_seed="${LANECAST_FUZZ_SEED:-1}"
# Runs per harness (about 40 s each here: assimp under ASan is slow, ~2 inputs a second).
declare -A fuzz_runs=([fuzz_scene]=4000 [fuzz_mesh]=80 [fuzz_height_map]=800)
harnesses=(fuzz_scene fuzz_mesh fuzz_height_map)
limits=(-rss_limit_mb=2048 -timeout=10)
scratch="$(mktemp -d "${TMPDIR:-/tmp}/lanecast-ci-fuzz-XXXXXX")"
trap 'rm -rf "$scratch"' EXIT

step() { echo "ci-fuzz: $*"; }

# ---- 1. the Clang build and its ctest run ---------------------------------------------------
step "building with Clang in $build_dir"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1" -DLANECAST_BUILD_BENCH=OFF -DLANECAST_FUZZ=ON >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
# intercept_tls_get_addr=0: Clang 14's runtime misreads glibc 2.36's dynamic TLS vector once the
# OpenImageIO module's libraries take dynamic TLS blocks (LeakSanitizer's tracer then dies of
# SIGSEGV at exit, "DTLS 7 at 0x29af-..."); static TLS and every stack and heap are still scanned.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:intercept_tls_get_addr=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Leaks inside system libraries' error paths are suppressed (the file names each library and why).
export LSAN_OPTIONS="suppressions=$src/tests/fuzz/lsan.supp"
step "ctest (Clang, ASan + UBSan)"
(cd "$build_dir" && ctest --output-on-failure --parallel "$(nproc)")

# ---- 2. seeds -----------------------------------------------------------------------------
# The mesh and height-map harnesses read their first byte as the file extension's index
# (tests/fuzz/fuzz_mesh.cpp, fuzz_height_map.cpp): seed files get that byte in front.
with_extension_byte() {  # INDEX FILE OUT
  { printf "\\x$(printf %02x "$1")"; cat "$2"; } >"$3"
}
mkdir -p "$scratch/seeds/fuzz_scene" "$scratch/seeds/fuzz_mesh" "$scratch/seeds/fuzz_height_map"
# Scenes: every scene of the tree but the benchmark workloads (their meshes are large), and the
# bad-scene corpus.
find scenes tests/bad_scenes -name '*.json' -not -path 'scenes/bench/*' | while read -r f; do
  cp "$f" "$scratch/seeds/fuzz_scene/$(echo "$f" | tr / _)"
done
# Meshes: small files of each format from assimp-testmodels (extension order: fuzz_mesh.cpp).
models=/usr/share/assimp/models
mesh_seeds=(
  0:PLY/cube.ply 0:PLY/cube_binary.ply 0:PLY/cube_uv.ply 0:PLY/float-color.ply 0:PLY/points.ply 0:PLY/issue623.ply
  1:OBJ/box.obj 1:OBJ/concave_polygon.obj 1:OBJ/number_formats.obj 1:OBJ/point_cloud.obj 1:OBJ/testmixed.obj
  1:OBJ/cube_with_vertexcolors.obj 1:OBJ/box_UTF16BE.obj 1:invalid/malformed.obj
  2:STL/triangle.stl 2:STL/triangle_with_two_solids.stl 2:STL/triangle_with_empty_solid.stl
  3:OFF/Cube.off
  4:glTF2/BoxTextured-glTF-Binary/BoxTextured.glb 4:glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb
  4:glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb
  5:glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf 5:glTF2/IndexOutOfRange/IndexOutOfRange.gltf
  5:glTF2/RecursiveNodes/RecursiveNodes.gltf 5:glTF2/TestNoRootNode/NoScene.gltf
)
for seed in "${mesh_seeds[@]}"; do
  with_extension_byte "${seed%%:*}" "$models/${seed#*:}" "$scratch/seeds/fuzz_mesh/$(echo "${seed#*:}" | tr / _)"
done
# Height maps (extension order: fuzz_height_map.cpp): the tree's PGM and its smallest PNG, and an
# 8 x 8 ramp in every format, written by oiiotool.
with_extension_byte 1 scenes/terrain.pgm "$scratch/seeds/fuzz_height_map/terrain.pgm"
with_extension_byte 0 docs/images/antialias-adaptive.png "$scratch/seeds/fuzz_height_map/antialias-adaptive.png"
index=0
for ext in png pgm exr tif; do
  oiiotool --pattern fill:topleft=0:topright=0.5:bottomleft=0.5:bottomright=1 8x8 1 -o "$scratch/ramp.$ext"
  with_extension_byte "$index" "$scratch/ramp.$ext" "$scratch/seeds/fuzz_height_map/ramp.$ext"
  index=$((index + 1))
done

# ---- 3. replay: every seed and every committed finding runs once ----------------------------
# fuzz_scene runs in scenes/: the meshes and height maps a scene names resolve there.
run_dir() { [ "$1" = fuzz_scene ] && echo "$src/scenes" || echo "$src"; }
# fuzz_height_map: OpenImageIO's leak is matched by a frame past libstdc++ (no frame pointers),
# so its allocations are unwound the slow way.
asan_options() { [ "$1" = fuzz_height_map ] && echo "$ASAN_OPTIONS:fast_unwind_on_malloc=0" || echo "$ASAN_OPTIONS"; }
failed=()
for h in "${harnesses[@]}"; do
  name="${h#fuzz_}"
  inputs=("$scratch/seeds/$h"/*)
  [ -d "tests/fuzz/corpus/$name" ] && inputs+=("$src/tests/fuzz/corpus/$name"/*)
  mkdir -p "$build_dir/findings/$h" "$scratch/passing/$h"
  step "replaying ${#inputs[@]} inputs through $h"
  for input in "${inputs[@]}"; do
    if (cd "$(run_dir "$h")" && ASAN_OPTIONS="$(asan_options "$h")" "$build_dir/$h" "${limits[@]}" -artifact_prefix="$build_dir/findings/$h/" "$input") \
         >"$scratch/replay.log" 2>&1; then
      cp "$input" "$scratch/passing/$h/"
    else
      cat "$scratch/replay.log"
      failed+=("$h: $input")
    fi
  done
done

# ---- 4. bounded fuzzing from the inputs that passed -------------------------------------------
for h in "${harnesses[@]}"; do
  mkdir -p "$scratch/new/$h"
  extra=()
  [ "$h" = fuzz_scene ] && extra=(-dict="$src/tests/fuzz/scene.dict")
  step "fuzzing $h: ${fuzz_runs[$h]} runs from seed $fuzz_seed"
  touch "$scratch/started.$h"
  if ! (cd "$(run_dir "$h")" && ASAN_OPTIONS="$(asan_options "$h")" "$build_dir/$h" "${limits[@]}" "${extra[@]}" -seed="$fuzz_seed" -runs="${fuzz_runs[$h]}" -max_total_time=300 \
          -print_final_stats=1 -artifact_prefix="$build_dir/findings/$h/" "$scratch/new/$h" "$scratch/passing/$h") \
        >"$scratch/fuzz.log" 2>&1; then
    tail -n 60 "$scratch/fuzz.log"
    failed+=("$h: fuzzing found $(find "$build_dir/findings/$h" -type f -newer "$scratch/started.$h" | tr '\n' ' ')")
  else
    grep -E '^stat::number_of_executed_units|^#[0-9]+ *DONE' "$scratch/fuzz.log" | tail -n 2 || true
  fi
done

if [ "${#failed[@]}" -gt 0 ]; then
  echo "ci-fuzz: FAILED — reproducers (rerun one with: cd $src[/scenes] && $build_dir/HARNESS FILE):"
  printf '  %s\n' "${failed[@]}"
  exit 1
fi
step "no findings"
