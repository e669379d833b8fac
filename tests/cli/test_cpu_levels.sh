#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# tests/cli/test_cpu_levels.sh — the binary on CPUs with less than this machine has (run by
# ctest): under Debian's qemu-user (qemu-x86_64 -cpu MODEL, TCG emulation of that CPU's
# instruction set), and by disassembly.
#
# Usage: test_cpu_levels.sh LANECAST_BINARY SOURCE_DIR [--no-emulation]
#   --no-emulation: the disassembly check only (a sanitizer build: an AddressSanitizer binary
#   does not run under qemu-user).
# - Haswell (AVX2 + FMA, no AVX-512): the binary picks avx2 ("isa": "avx2" in its statistics,
#   "isa avx2" in info) and renders the showcase to the same bytes as on this machine, whatever
#   instruction set it picks here; `--isa avx512` is refused with one line and exit 1, never
#   SIGILL, and nothing is written.
# - Nehalem (no AVX): the binary refuses the same way, naming AVX2.
# - Every EVEX-encoded (AVX-512) instruction of the binary lies in a function of the avx512 copy
#   of the per-target sources (named lanecast::avx512::... or "... [clone .avx512]",
#   cmake/isolate_target.sh), and a build with that copy has some (objdump); the detector is
#   first shown an object compiled with -mavx512f, where it must find them.
# Without qemu-x86_64 (setup.sh installs qemu-user) the emulated cases are skipped, counted apart.
set -u
bin="$(realpath "$1")"
src="$(realpath "$2")"
emulation="${3:-}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
checks=0
skipped=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { checks=$((checks + 1)); }
skip() { echo "skipped: $*"; skipped=$((skipped + 1)); }
small=(--width 64 --height 36)

# evex_count FILE: the number of EVEX-encoded instructions (first opcode byte 0x62, which in
# 64-bit mode is only the EVEX prefix; 0x67 and segment prefixes may precede it). Data embedded
# in code is not instructions: bytes objdump cannot decode ("(bad)", possibly after a prefix), and
# UBSan's function signature, which -fsanitize=function places at a function's entry behind a
# two-byte `jmp` over it (eb 06, then 6 data bytes), skipped by address since objdump
# may decode them into the first real instruction.
evex_awk='
function hex(s,    i, n, c) { n = 0; s = tolower(s)
    for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)); if (c == 0) break; n = n * 16 + c - 1 }
    return n }
/^[0-9a-f]+ <.*>:$/ { fn = $0; sub(/^[0-9a-f]+ </, "", fn); sub(/>:$/, "", fn); start = hex($0); first = 1; data_end = 0; next }
NF >= 3 {
    at = $1; sub(/^ +/, "", at); at = hex(at)
    if (first && $2 ~ /^eb 06 /) data_end = at + 8
    first = 0
    if (at < data_end && at > start) next
    if ($3 !~ /\(bad\)/ && $2 ~ /^((26|2e|36|3e|64|65|67) )*62 /) n[fn]++
}'
evex_count() {
    objdump -d --insn-width=16 "$1" | awk -F'\t' "$evex_awk END { t = 0; for (f in n) t += n[f]; print t }"
}
# evex_by_function FILE: "COUNT FUNCTION" for every function holding EVEX instructions.
evex_by_function() {
    objdump -d --insn-width=16 "$1" | awk -F'\t' "$evex_awk END { for (f in n) print n[f], f }"
}

# ---- disassembly -----------------------------------------------------------------------------
if command -v objdump >/dev/null && command -v c++ >/dev/null; then
    printf '#include <immintrin.h>\n__m512 f(__m512 a, __m512 b) { return _mm512_add_ps(a, b); }\n' >"$work/evex.cpp"
    if c++ -O2 -mavx512f -c "$work/evex.cpp" -o "$work/evex.o" 2>"$work/cc.err"; then
        [ "$(evex_count "$work/evex.o")" -gt 0 ] && pass || fail "the EVEX detector finds nothing in an -mavx512f object"
    else
        fail "cannot compile the EVEX probe: $(cat "$work/cc.err")"
    fi
    evex_by_function "$bin" >"$work/evex.txt"
    grep -Ev ' (_ZN[KVRO]*8lanecast6avx512.*|.*\.avx512)$' "$work/evex.txt" >"$work/evex-outside.txt" || true
    [ ! -s "$work/evex-outside.txt" ] && pass ||
        fail "EVEX instructions outside the avx512 copy: $(head -5 "$work/evex-outside.txt" | c++filt)"
    if nm "$bin" | grep -q ' _ZN8lanecast6avx51214render_kernelsEv$'; then
        [ -s "$work/evex.txt" ] && pass || fail "the binary has an avx512 copy without EVEX instructions"
    fi
else
    skip "objdump or c++ missing: no disassembly check"
fi

# ---- emulated CPUs -----------------------------------------------------------------------------
if [ "$emulation" = --no-emulation ]; then
    skip "--no-emulation: no emulated CPU"
    echo "$checks passed, $failures failed, $skipped skipped"
    [ "$failures" -eq 0 ]
    exit
fi
if ! command -v qemu-x86_64 >/dev/null; then
    skip "qemu-x86_64 missing (apt-get install qemu-user): no emulated CPU"
    echo "$checks passed, $failures failed, $skipped skipped"
    [ "$failures" -eq 0 ]
    exit
fi
emulate() {  # emulate MODEL ARGS...: runs the binary on MODEL; status in $got, stderr in $work/stderr
    local model="$1"
    shift
    qemu-x86_64 -cpu "$model" "$bin" "$@" >"$work/stdout" 2>"$work/stderr.all"
    got=$?
    grep -v "^qemu-x86_64: warning:" "$work/stderr.all" >"$work/stderr"
}
refuses() {  # refuses MODEL WHAT: one line naming the requirement, exit 1, no image
    emulate "$1" render "$src/scenes/showcase.json" "${small[@]}" -q -o "$work/refused-$1.png"
    [ "$got" -eq 1 ] && pass || fail "$1: exit status $got (132 is SIGILL), expected 1: $(head -c 300 "$work/stderr")"
    grep -q "this CPU lacks $2" "$work/stderr" && pass || fail "$1: message: $(cat "$work/stderr")"
    [ "$(wc -l <"$work/stderr")" -eq 1 ] && pass || fail "$1: expected one line on stderr: $(cat "$work/stderr")"
    [ ! -e "$work/refused-$1.png" ] && pass || fail "$1: an image was written"
}

"$bin" render "$src/scenes/showcase.json" "${small[@]}" -q -o "$work/native.png" || fail "native render failed"
emulate Haswell render "$src/scenes/showcase.json" "${small[@]}" -q -o "$work/haswell.png" --stats-json "$work/haswell.json"
[ "$got" -eq 0 ] && pass || fail "Haswell: exit status $got: $(head -c 300 "$work/stderr")"
cmp -s "$work/native.png" "$work/haswell.png" && pass || fail "Haswell: the image differs from this machine's"
grep -q '"isa" : "avx2"' "$work/haswell.json" && pass || fail "Haswell: isa: $(grep isa "$work/haswell.json")"
emulate Haswell info "$src/scenes/showcase.json"
grep -q '^isa  *avx2$' "$work/stdout" && pass || fail "Haswell: info: $(grep isa "$work/stdout")"
# Asked for AVX-512 where there is none: one line, exit 1, no image.
emulate Haswell render "$src/scenes/showcase.json" "${small[@]}" -q --isa avx512 -o "$work/refused-avx512.png"
[ "$got" -eq 1 ] && pass || fail "Haswell --isa avx512: exit status $got (132 is SIGILL), expected 1"
grep -q "^lanecast: error: --isa avx512: this CPU lacks AVX-512" "$work/stderr" && pass ||
    fail "Haswell --isa avx512: message: $(cat "$work/stderr")"
[ "$(wc -l <"$work/stderr")" -eq 1 ] && pass || fail "Haswell --isa avx512: expected one line on stderr"
[ ! -e "$work/refused-avx512.png" ] && pass || fail "Haswell --isa avx512: an image was written"
refuses Nehalem "AVX2"

echo "$checks passed, $failures failed, $skipped skipped"
[ "$failures" -eq 0 ]
