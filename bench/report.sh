#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# bench/report.sh — one command that regenerates docs/performance.md: builds the benchmarks, runs
# them, and formats every table and plot of the page (bench/report_tables.py), the accuracy report
# (docs/accuracy/), the peers plot (docs/images/performance-peers.png) and README.md's headline
# block (between its performance markers; without them README is left alone, with a warning).
#
# Usage: [BUILD_DIR=DIR] bench/report.sh [--quick]
#   BUILD_DIR  the build tree to use (default: build, setup.sh's); configured here (Release, the
#              benchmarks on) if it is not yet, and the targets the report runs are (re)built.
#   --quick    every section, fewer rounds and repetitions and smaller sets (~4 minutes on 2 cores,
#              against ~13 for the full run): for development and CI smoke runs, not for quoting.
# Needs what setup.sh installs (Google Benchmark, Embree, POV-Ray, gnuplot, python3).
#
# Method: each section's peers run interleaved in one process or one loop (bench_embree's methods
# round by round, POV-Ray and bench_shapes per shape per round, the effect rows row by row, scalar
# and SIMD entries at random order through Google Benchmark's interleaving), so a ratio never spans
# two runs of a drifting machine. The raw results stay in BUILD_DIR/report/ (JSON).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
mode=full
for a in "$@"; do
    case "$a" in
    --quick) mode=quick ;;
    -h | --help) sed -n '3,18p' "$0"; exit 0 ;;
    *) echo "report.sh: unknown argument '$a' (usage: [BUILD_DIR=DIR] bench/report.sh [--quick])" >&2; exit 2 ;;
    esac
done
build_dir="${BUILD_DIR:-build}"
raw="$build_dir/report"
fail() { echo "report.sh: $*" >&2; exit 1; }
for tool in cmake python3 gnuplot povray git; do
    command -v "$tool" >/dev/null || fail "$tool not found (setup.sh installs it)"
done

if [ "$mode" = quick ]; then
    kernel_min_time=0.05 kernel_reps=1 embree_reps=3 pov_rounds=1 frame_min_time=0.01 frame_reps=1
    cli_rounds=1 effect_rounds=1 accuracy_flags=(--quick)
else
    kernel_min_time=0.3 kernel_reps=5 embree_reps=11 pov_rounds=3 frame_min_time=0.3 frame_reps=3
    cli_rounds=5 effect_rounds=5 accuracy_flags=()
fi

# The commit as it is before this script writes anything (its own outputs would make it dirty).
commit="$(git rev-parse --short HEAD)"
[ -z "$(git status --porcelain)" ] || commit="$commit-dirty"
start="$(date +%s)"
step() { echo "report.sh [$(( $(date +%s) - start ))s] $*" >&2; }

# ---- build -----------------------------------------------------------------------------------
step "building in $build_dir"
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
    cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLANECAST_BUILD_BENCH=ON >/dev/null
elif ! grep -q '^LANECAST_BUILD_BENCH:BOOL=ON' "$build_dir/CMakeCache.txt"; then
    cmake -S . -B "$build_dir" -DLANECAST_BUILD_BENCH=ON >/dev/null  # keeps the tree's other settings
fi
targets=(lanecast_cli bench_kernels bench_shapes bench_frames make_terrain)
[ ! -f "$build_dir/build.ninja" ] || grep -q '^build bench_embree:' "$build_dir/build.ninja" ||
    fail "bench_embree is not configured: Embree 3 not found (apt-get install libembree-dev, then rerun)"
targets+=(bench_embree)
# The 16-lane kernel entries, where the build machine has AVX-512 (CMakeLists.txt).
[ ! -f "$build_dir/build.ninja" ] || ! grep -q '^build bench_shapes_avx512:' "$build_dir/build.ninja" ||
    targets+=(bench_shapes_avx512)
nice cmake --build "$build_dir" --target "${targets[@]}" -- -j"$(nproc)" >"$build_dir/report-build.log" 2>&1 ||
    { tail -30 "$build_dir/report-build.log" >&2; fail "build failed (log: $build_dir/report-build.log)"; }
bin="$build_dir/lanecast"
rm -rf "$raw"
mkdir -p "$raw/cli"

# ---- kernels: scalar vs SIMD -------------------------------------------------------------------
step "kernels (bench_kernels)"
"$build_dir/bench_kernels" --benchmark_min_time="$kernel_min_time" --benchmark_repetitions="$kernel_reps" \
    --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only="$([ "$kernel_reps" -gt 1 ] && echo true || echo false)" \
    --benchmark_format=json --benchmark_out="$raw/kernels.json" --benchmark_out_format=json >/dev/null

# ---- W1-W4 with Embree -----------------------------------------------------------------------
step "workloads with Embree (bench_embree --reps $embree_reps)"
"$build_dir/bench_embree" --reps "$embree_reps" --json "$raw/embree.json" >"$raw/embree.txt"

# ---- shapes with POV-Ray ---------------------------------------------------------------------
step "shapes with POV-Ray ($pov_rounds round(s))"
bench/povray_side_by_side.sh "$build_dir" "$pov_rounds" "$raw/povray.json" >"$raw/povray.md"

# ---- the height field with POV-Ray ----------------------------------------------------------
step "height field with POV-Ray ($pov_rounds round(s), 4096 x 4096)"
bench/heightfield_side_by_side.sh "$build_dir" "$pov_rounds" "$raw/heightfield.json" 4096 >"$raw/heightfield.md"

# ---- whole frames ----------------------------------------------------------------------------
step "whole frames (bench_frames, lanecast render --stats-json)"
"$build_dir/bench_frames" --benchmark_min_time="$frame_min_time" --benchmark_repetitions="$frame_reps" \
    --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only="$([ "$frame_reps" -gt 1 ] && echo true || echo false)" \
    --benchmark_format=json --benchmark_out="$raw/frames.json" --benchmark_out_format=json >/dev/null
frame_scenes=(showcase quadrics tori polygons lathes prisms blobs blobby csg heightfield patches)
for ((r = 1; r <= cli_rounds; ++r)); do
    for s in "${frame_scenes[@]}"; do
        "$bin" render "scenes/$s.json" -o "$raw/$s.png" -q --stats-json "$raw/cli/${s}_r$r.json"
    done
done

step "whole processes against POV-Ray (bench/process_cpu.sh, $cli_rounds round(s))"
bench/process_cpu.sh "$bin" "$cli_rounds" "$raw/process.json" >/dev/null

# ---- effect costs ----------------------------------------------------------------------------
step "effect costs ($effect_rounds round(s))"
bench/effect_costs.sh "$bin" scenes/showcase.json 1 "$effect_rounds" "$raw/effects.json" >"$raw/effects.md"

# ---- accuracy --------------------------------------------------------------------------------
step "accuracy report (lanecast accuracy ${accuracy_flags[*]:-})"
"$bin" accuracy "${accuracy_flags[@]}" -o docs/accuracy >"$raw/accuracy.txt"

# ---- stamp and format ------------------------------------------------------------------------
step "formatting"
compiler_path="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build_dir/CMakeCache.txt")"
python3 - "$raw/meta.json" <<EOF
import json, sys
json.dump({
    "date": "$(date -u '+%Y-%m-%d %H:%M UTC')",
    "mode": "$mode",
    "minutes": ($(date +%s) - $start) / 60,
    "full_minutes_hint": 15,
    "command": "bench/report.sh$([ "$mode" = quick ] && echo ' --quick')",
    "cpu": """$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)""".strip(),
    "cores": $(nproc),
    "kernel": "$(uname -r)",
    "compiler": """$("${compiler_path:-c++}" --version | head -1)""".strip(),
    "build_type": "$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build_dir/CMakeCache.txt")",
    "avx512_target": "$(sed -n 's/^LANECAST_AVX512:[A-Z]*=//p' "$build_dir/CMakeCache.txt")",
    "isa": "$("$build_dir/lanecast" info "$root/scenes/showcase.json" | sed -n 's/^isa  *//p')",
    "commit": "$commit",
    "kernel_repetitions": $kernel_reps,
    "kernel_min_time": $kernel_min_time,
    "accuracy_ran": True,
    "frame_scenes": "${frame_scenes[*]}".split(),
}, open(sys.argv[1], "w"), indent=1)
EOF
python3 bench/report_tables.py "$raw" "$root"
step "done: docs/performance.md, docs/images/performance-peers.png, docs/accuracy/ (raw results: $raw)"
