#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# tests/cli/test_inputs.sh — bounded inputs: what `lanecast` does with scenes and files that would
# block, never end, crash it or exhaust memory or time (run by ctest).
#
# Usage: test_inputs.sh LANECAST_BINARY SOURCE_DIR
# Every case must end quickly (each run is guarded by `timeout 10`, 60 for the out-of-memory
# cases that build millions of triangles first: a hang is a failure, not a stuck test) with exit status 1 (2 for a bad command line), one line on stderr naming the
# problem, and nothing written. The memory budget of these runs is what CMake sets for the tests
# (LANECAST_MAX_MEMORY) unless a case passes --max-memory itself.
set -u
bin="$1"
src="$(cd "$2" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
checks=0

skipped=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { checks=$((checks + 1)); }
# AddressSanitizer reserves terabytes of address space for its shadow memory, so `ulimit -v`
# cannot be used on a sanitized binary (the CI's Clang build): there the cases that need the
# limit to fail an allocation are skipped (the default build runs them), and the limit that
# only guards against a regression taking the machine down is left out.
sanitized=false
grep -qa "__asan_init" "$bin" && sanitized=true
skip() { echo "skipped: $* (AddressSanitizer build: ulimit -v cannot limit it)"; skipped=$((skipped + 1)); }

# expect STATUS MESSAGE DESCRIPTION ARGS...: runs lanecast ARGS under `timeout $guard` (and,
# when $vmem is set, `ulimit -v $vmem`); checks the exit status, that stderr is one line
# containing MESSAGE, and that nothing was written.
vmem=""
guard=10
expect() {
    local want="$1" message="$2" what="$3"
    shift 3
    rm -rf "$work/out" && mkdir -p "$work/out"
    (
        if [ -n "$vmem" ] && [ "$sanitized" = false ]; then ulimit -v "$vmem"; fi
        exec timeout "$guard" "$bin" "$@"
    ) >"$work/stdout" 2>"$work/stderr"
    local got=$?
    if [ "$got" -ne "$want" ]; then fail "$what: exit status $got, expected $want ($(head -c 300 "$work/stderr"))"; else pass; fi
    if ! grep -qF -- "$message" "$work/stderr"; then fail "$what: stderr lacks '$message': $(head -c 300 "$work/stderr")"; else pass; fi
    # (A bad command line gets CLI11's "Run with --help" line as well.)
    if [ "$want" -ne 2 ] && [ "$(wc -l <"$work/stderr")" -ne 1 ]; then
        fail "$what: expected one line on stderr, got: $(head -c 300 "$work/stderr")"
    else pass; fi
    if [ -n "$(ls -A "$work/out")" ]; then fail "$what left files behind: $(ls -A "$work/out")"; else pass; fi
}

# ---- scene files that are not regular files, or too large -----------------------------------
mkfifo "$work/scene.fifo"
expect 1 "scene.fifo: error: cannot open scene file: it is a FIFO" "a FIFO as the scene" \
    render "$work/scene.fifo" -o "$work/out/a.png"
expect 1 "/dev/zero: error: cannot open scene file: it is a character device" "/dev/zero as the scene" \
    render /dev/zero -o "$work/out/a.png"
expect 1 "/dev/zero: error: cannot open scene file: it is a character device" "info on /dev/zero" info /dev/zero
truncate -s 65M "$work/huge.json"
expect 1 "huge.json: error: the scene file is 65.0 MiB, over the limit of 64.0 MiB" "a 65 MiB scene file" \
    render "$work/huge.json" -o "$work/out/a.png"

# ---- mesh files --------------------------------------------------------------------------------
scene_with_mesh() {  # scene_with_mesh FILE: a scene whose one object is the mesh FILE
    cat <<EOF
{
  "lanecast": 1,
  "camera": {"eye": [0, 1, -5], "target": [0, 0, 0]},
  "materials": {"grey": {"color": [0.7, 0.7, 0.7]}},
  "lights": [{"type": "point", "position": [0, 5, -5]}],
  "objects": [
    {"type": "mesh", "material": "grey", "file": "$1"}
  ]
}
EOF
}
# assimp's own cube_binary.ply with its last 30 bytes cut: garbage face indices (a SIGSEGV in
# assimp's triangulation without validation).
cube="$(dpkg -L assimp-testmodels 2>/dev/null | grep '/cube_binary.ply$' | head -n 1)"
if [ -n "$cube" ] && [ -f "$cube" ]; then
    head -c "$(($(stat -c %s "$cube") - 30))" "$cube" >"$work/truncated.ply"
    scene_with_mesh truncated.ply >"$work/truncated.json"
    expect 1 "truncated.json:7:50: error: cannot load mesh 'truncated.ply': cannot read mesh: Validation failed:" \
        "a truncated binary PLY" render "$work/truncated.json" -o "$work/out/a.png"
else
    echo "note: assimp-testmodels not installed; the truncated-PLY case uses tests/data only (bad-scene corpus)"
fi
# A PLY header declaring 2e9 vertices in a tiny file: refused before assimp allocates 24 GB. The
# virtual-memory limit keeps a regression from taking the machine down with it.
scene_with_mesh "$src/tests/data/ply-header-2e9-vertices.ply" >"$work/huge_ply.json"
vmem=4000000
expect 1 "the PLY header declares element 'vertex' with 2000000000 rows" "a PLY header with 2e9 vertices" \
    info "$work/huge_ply.json"
vmem=""

# ---- memory budget -----------------------------------------------------------------------------
good="$src/scenes/showcase.json"
expect 2 "--max-memory" "--max-memory with a bad unit" render "$good" --max-memory 12X -o "$work/out/a.png"
expect 2 "--max-rays" "--max-rays 0" render "$good" --max-rays 0 -o "$work/out/a.png"
expect 1 "over the memory budget of 1.00 MiB (--max-memory)" "--max-memory 1M on the showcase" \
    render "$good" --max-memory 1M -o "$work/out/a.png"
# The image size given on the command line is what the framebuffer estimate uses.
expect 1 "16384 x 16384 framebuffer) needs about 4.25 GiB" "--width/--height over the budget" \
    render "$src/scenes/effects/area-light.json" --width 16384 --height 16384 --max-rays 100000000000 --max-memory 1G \
    -o "$work/out/a.png"
rm -rf "$work/out" && mkdir -p "$work/out"
if timeout 60 "$bin" render "$good" --max-memory 2G --width 64 --height 36 -q -o "$work/out/a.png" 2>"$work/stderr" &&
    [ -s "$work/out/a.png" ]; then pass; else fail "--max-memory 2G: the showcase did not render: $(head -c 300 "$work/stderr")"; fi

# ---- work budget -------------------------------------------------------------------------------
expect 1 "over the budget of 1000 (--max-rays); lower samples_per_pixel, the area lights' samples or max_depth" \
    "--max-rays 1000 on the showcase" render "$good" --max-rays 1000 -o "$work/out/a.png"

# ---- running out of memory all the same --------------------------------------------------------
# A budget above what the process may have (ulimit -v): the estimate lets the height field
# through and its tessellation fails; the failure is one line naming what was being built.
# These build millions of triangles first: a longer guard, for a loaded machine.
guard=60
cat >"$work/big_field.json" <<EOF
{
  "lanecast": 1,
  "camera": {"eye": [0.5, 2, -2], "target": [0.5, 0, 0.5]},
  "materials": {"ground": {"color": [0.6, 0.5, 0.4]}},
  "lights": [{"type": "directional", "direction": [0, -1, 1]}],
  "objects": [
    {"type": "height_field", "material": "ground", "image": "$src/tests/data/flat-height-2048.png", "smooth": true, "method": "mesh"}
  ]
}
EOF
vmem=1200000
if [ "$sanitized" = true ]; then skip "bad_alloc in a height field"; else
expect 1 "big_field.json:7:5: error: out of memory while tessellating this height field (2048 x 2048 heights) (at objects[0])" \
    "bad_alloc in a height field" render "$work/big_field.json" --max-memory 100G -o "$work/out/a.png"
fi
vmem=""

# The same for the BVH build: a flat 1024 x 1024 field loads and compiles in ~700 MB of address
# space, and its BVH (2093058 triangles) does not fit.
sed -e 's/flat-height-2048.png/flat-height-1024.png/' -e 's/"smooth": true/"smooth": false/' "$work/big_field.json" \
    >"$work/field_1024.json"
vmem=700000
if [ "$sanitized" = true ]; then skip "bad_alloc in the BVH build"; else
expect 1 "lanecast: error: out of memory while building the BVH (2093058 primitives)" "bad_alloc in the BVH build" \
    render "$work/field_1024.json" --max-memory 100G --threads 1 -o "$work/out/a.png"
fi
vmem=""
guard=10

echo "$checks passed, $failures failed, $skipped skipped"
[ "$failures" -eq 0 ]
