#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# tests/cli/test_cpu_levels.sh — the binary on CPUs with less than this machine has (run by
# ctest): under Debian's qemu-user (qemu-x86_64 -cpu MODEL, TCG emulation of that CPU's
# instruction set), and by disassembly.
#
# Usage: test_cpu_levels.sh LANECAST_BINARY SOURCE_DIR ARCH [--no-emulation]
#   ARCH: x86-64-v3 or x86-64-v4. --no-emulation: the disassembly check only (a sanitizer build:
#   an AddressSanitizer binary does not run under qemu-user).
# - Haswell (AVX2 + FMA, no AVX-512): an x86-64-v3 build renders the showcase to the same bytes
#   as on this machine, with "isa": "avx2" in its statistics; an x86-64-v4 build refuses with
#   one line naming what it requires and exit 1, never SIGILL, and writes nothing.
# - Nehalem (no AVX): every build refuses the same way.
# - The x86-64-v3 binary holds no EVEX-encoded (AVX-512) instruction at all (objdump); the
#   detector is first shown an object compiled with -mavx512f, where it must find them.
# Without qemu-x86_64 (setup.sh installs qemu-user) the emulated cases are skipped, counted apart.
set -u
bin="$(realpath "$1")"
src="$(realpath "$2")"
arch="$3"
emulation="${4:-}"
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
# 64-bit mode is only the EVEX prefix; 0x67 and segment prefixes may precede it). Bytes objdump
# cannot decode ("(bad)": data embedded in code, such as UBSan's function signatures) are not
# instructions.
evex_count() {
    objdump -d --insn-width=16 "$1" |
        awk -F'\t' 'NF >= 3 && $3 !~ /^\(bad\)/ && $2 ~ /^((26|2e|36|3e|64|65|67) )*62 / { n++ } END { print n + 0 }'
}

# ---- disassembly -----------------------------------------------------------------------------
if command -v objdump >/dev/null && command -v c++ >/dev/null; then
    printf '#include <immintrin.h>\n__m512 f(__m512 a, __m512 b) { return _mm512_add_ps(a, b); }\n' >"$work/evex.cpp"
    if c++ -O2 -mavx512f -c "$work/evex.cpp" -o "$work/evex.o" 2>"$work/cc.err"; then
        [ "$(evex_count "$work/evex.o")" -gt 0 ] && pass || fail "the EVEX detector finds nothing in an -mavx512f object"
    else
        fail "cannot compile the EVEX probe: $(cat "$work/cc.err")"
    fi
    if [ "$arch" = x86-64-v3 ]; then
        n="$(evex_count "$bin")"
        [ "$n" -eq 0 ] && pass || fail "the x86-64-v3 binary holds $n EVEX-encoded instructions"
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
if [ "$arch" = x86-64-v3 ]; then
    emulate Haswell render "$src/scenes/showcase.json" "${small[@]}" -q -o "$work/haswell.png" --stats-json "$work/haswell.json"
    [ "$got" -eq 0 ] && pass || fail "Haswell: exit status $got: $(head -c 300 "$work/stderr")"
    cmp -s "$work/native.png" "$work/haswell.png" && pass || fail "Haswell: the image differs from this machine's"
    grep -q '"isa" : "avx2"' "$work/haswell.json" && pass || fail "Haswell: isa: $(grep isa "$work/haswell.json")"
else
    refuses Haswell "AVX-512"
fi
refuses Nehalem "$([ "$arch" = x86-64-v3 ] && echo AVX2 || echo AVX-512)"

echo "$checks passed, $failures failed, $skipped skipped"
[ "$failures" -eq 0 ]
