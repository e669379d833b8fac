#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# tests/cli/test_cli.sh — the lanecast command as a user meets it (run by ctest).
#
# Usage: test_cli.sh LANECAST_BINARY SOURCE_DIR
# 1. Every scene of the bad-scene corpus (tests/bad_scenes, expectations in expected.txt) makes
#    `lanecast render` exit with status 1, print the expected file:line:column message on
#    stderr, and leave no image, no statistics file and no temporary file behind.
# 2. Bad command lines exit with status 2; bad output paths exit 1 with nothing written.
# 3. A good render writes the image and a statistics JSON with every documented field.
# 4. `lanecast accuracy --quick` writes the report, and every kernel's default variant meets its
#    accuracy bar there (no hit/miss disagreement over 1e-5 outside the stated bands; the timing
#    bar is not checked: timings on a shared machine are noise at this size).
set -u
bin="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
checks=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { checks=$((checks + 1)); }

expect_nothing_written() {
    local what="$1"
    if [ -n "$(ls -A "$work/out")" ]; then fail "$what left files behind: $(ls -A "$work/out")"; else pass; fi
}

# ---- 1. the bad-scene corpus ----------------------------------------------------------------
listed=0
while IFS=$'\t' read -r file expected; do
    case "$file" in ''|'#'*) continue ;; esac
    listed=$((listed + 1))
    rm -rf "$work/out" && mkdir -p "$work/out"
    "$bin" render "$src/tests/bad_scenes/$file" -o "$work/out/image.png" --stats-json "$work/out/stats.json" -q \
        >"$work/stdout" 2>"$work/stderr"
    status=$?
    if [ "$status" -ne 1 ]; then fail "$file: exit status $status, expected 1"; else pass; fi
    if ! grep -qF -- "$file$expected" "$work/stderr"; then
        fail "$file: stderr lacks '$file$expected': $(cat "$work/stderr")"
    else pass; fi
    if [ "$(wc -l <"$work/stderr")" -ne 1 ]; then fail "$file: expected one line on stderr, got: $(cat "$work/stderr")"; else pass; fi
    expect_nothing_written "$file"
done <"$src/tests/bad_scenes/expected.txt"
[ "$listed" -ge 25 ] || fail "only $listed bad scenes listed"

# ---- 2. bad command lines and outputs -------------------------------------------------------
good="$src/scenes/showcase.json"
run_expect() {  # run_expect STATUS DESCRIPTION ARGS...
    local want="$1" what="$2"
    shift 2
    rm -rf "$work/out" && mkdir -p "$work/out"
    "$bin" "$@" >"$work/stdout" 2>"$work/stderr"
    local got=$?
    if [ "$got" -ne "$want" ]; then fail "$what: exit status $got, expected $want ($(head -c 300 "$work/stderr"))"; else pass; fi
    expect_nothing_written "$what"
}
run_expect 2 "no subcommand"
run_expect 2 "unknown option" render "$good" --frobnicate -o "$work/out/a.png"
run_expect 2 "width 0" render "$good" --width 0 -o "$work/out/a.png"
run_expect 2 "unknown backend" render "$good" --backend gpu -o "$work/out/a.png"
run_expect 2 "unknown --isa" render "$good" --isa avx1024 -o "$work/out/a.png"
LANECAST_ISA=avx1024 run_expect 2 "unknown LANECAST_ISA" render "$good" -o "$work/out/a.png"
grep -q "^lanecast: error: LANECAST_ISA=avx1024: expected auto, avx512, avx2 or scalar$" "$work/stderr" && pass ||
    fail "unknown LANECAST_ISA: message: $(cat "$work/stderr")"
run_expect 1 "missing scene file" render "$work/does-not-exist.json" -o "$work/out/a.png"
run_expect 1 "unknown image extension" render "$good" -o "$work/out/a.notaformat" -q
run_expect 1 "missing output directory" render "$good" -o "$work/out/missing/a.png" -q
run_expect 1 "missing statistics directory" render "$good" -o "$work/out/a.png" --stats-json "$work/out/missing/s.json" -q

# ---- 3. a good render -----------------------------------------------------------------------
rm -rf "$work/out" && mkdir -p "$work/out"
if "$bin" render "$good" --width 160 --height 90 -o "$work/out/showcase.png" --stats-json "$work/out/stats.json" -q; then pass
else fail "good render failed"; fi
# Every instruction set renders the same bytes, and the statistics name the one used
# (LANECAST_ISA, then --isa over it).
for isa in avx2 scalar; do
    LANECAST_ISA=avx512 "$bin" render "$good" --width 160 --height 90 --isa "$isa" -o "$work/isa-$isa.png" \
        --stats-json "$work/isa-$isa.json" -q 2>/dev/null
    cmp -s "$work/out/showcase.png" "$work/isa-$isa.png" && pass || fail "--isa $isa: the image differs"
    grep -q "\"isa\" : \"$isa\"" "$work/isa-$isa.json" && pass || fail "--isa $isa: $(grep isa "$work/isa-$isa.json")"
done
[ -s "$work/out/showcase.png" ] && pass || fail "no image written"
for field in '"version"' '"scene"' '"backend"' '"threads"' '"width"' '"height"' '"samples_per_pixel"' '"effects"' \
             '"rays"' '"primary"' '"shadow"' '"primary_checksum"' '"hits"' '"sum_t"' '"seconds"' '"load"' '"build"' \
             '"render"' '"write"' '"total"' '"mrays_per_second"'; do
    grep -q "$field" "$work/out/stats.json" && pass || fail "statistics JSON lacks $field"
done
for ext in exr tif jpg; do
    "$bin" render "$good" --width 32 --height 18 -o "$work/out/small.$ext" -q && [ -s "$work/out/small.$ext" ] && pass \
        || fail "cannot write .$ext"
done
[ -z "$(ls -A "$work/out" | grep tmp)" ] && pass || fail "temporary files left: $(ls -A "$work/out")"
"$bin" info "$good" >"$work/info.txt" && grep -q "sphere" "$work/info.txt" && grep -q "effects" "$work/info.txt" && pass \
    || fail "info failed: $(cat "$work/info.txt")"
"$bin" info "$src/scenes/effects/area-light.json" >"$work/info-lights.txt" && grep -q "^  rect  *1$" "$work/info-lights.txt" \
    && grep -q "^  disc  *1$" "$work/info-lights.txt" && pass || fail "info lacks the rect and disc lights: $(cat "$work/info-lights.txt")"

# ---- 4. the accuracy report ------------------------------------------------------------------
# (run from the source tree: the report's image rows read scenes/ relative to it)
if (cd "$src" && "$bin" accuracy --quick -o "$work/accuracy") >"$work/accuracy.log" 2>&1; then pass; else fail "accuracy --quick failed: $(cat "$work/accuracy.log")"; fi
for f in README.md kernels.csv images.csv; do
    [ -s "$work/accuracy/$f" ] && pass || fail "accuracy report lacks $f"
done
bars="$(grep -c 'worst disagreement rate .* <= 1e-5: \*\*met\*\*' "$work/accuracy/README.md")"
[ "$bars" -ge 4 ] && pass || fail "accuracy report: $bars kernels meet the disagreement bar, expected 4"
if grep -q '> 1e-5: \*\*not met\*\*' "$work/accuracy/README.md"; then
    fail "accuracy report: $(grep '> 1e-5: \*\*not met\*\*' "$work/accuracy/README.md")"
else pass; fi

echo "$checks passed, $failures failed"
[ "$failures" -eq 0 ]
