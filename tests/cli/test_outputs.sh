#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# tests/cli/test_outputs.sh — outputs never lose data (run by ctest).
#
# Usage: test_outputs.sh LANECAST_BINARY SOURCE_DIR
# Every output (image of every format, statistics JSON) is written whole or not at all:
# - on a full disk the render exits 1 with one line on stderr, the old file stays byte-identical
#   and no temporary file is left;
# - FIFOs, /dev/stdout and "-" are written through and stay what they were; a symlink keeps
#   pointing to the file that was replaced; a 249-character file name works;
# - the same path for image and statistics, a directory as the output, a read-only directory and
#   an image size the format refuses all exit 1 before anything is rendered;
# - SIGTERM in the write phase and SIGINT during the render leave no temporary file;
# - two renders of the same scene give byte-identical png, exr and tif files;
# - without the OpenImageIO module, a non-PNG output is refused before the render and PNG works.
# Cases that need root (mounting a tmpfs) are skipped with a message where that is impossible;
# skipped cases are counted apart, never as passed.
set -u
bin="$(realpath "$1")"
src="$(realpath "$2")"
work="$(mktemp -d)"
mounts=()
cleanup() {
    for m in "${mounts[@]}"; do umount "$m" 2>/dev/null; done
    rm -rf "$work"
}
trap cleanup EXIT
failures=0
checks=0
skipped=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { checks=$((checks + 1)); }
skip() { echo "skipped: $*"; skipped=$((skipped + 1)); }

scene="$src/scenes/showcase.json"
small=(--width 32 --height 18)

# run STATUS DESCRIPTION ARGS...: the exit status and a single line on stderr when it fails.
run() {
    local want="$1" what="$2"
    shift 2
    "$bin" "$@" >"$work/stdout" 2>"$work/stderr"
    local got=$?
    if [ "$got" -ne "$want" ]; then fail "$what: exit status $got, expected $want ($(head -c 300 "$work/stderr"))"; else pass; fi
    if [ "$want" -ne 0 ] && [ "$(wc -l <"$work/stderr")" -ne 1 ]; then
        fail "$what: expected one line on stderr, got: $(cat "$work/stderr")"
    fi
}
# no_temporaries DIR DESCRIPTION
no_temporaries() {
    local left
    left="$(find "$1" -maxdepth 1 \( -name '.lc-*' -o -name '*.tmp*' \) | head -5)"
    if [ -n "$left" ]; then fail "$2: temporary files left: $left"; else pass; fi
}
# refused_first DESCRIPTION RENDER-ARGS...: the same outputs with a scene that does not exist are
# refused for the output, not the scene: outputs are checked before the scene is even read.
refused_first() {
    local what="$1"
    shift
    "$bin" render "$work/no-such-scene.json" "$@" >"$work/stdout" 2>"$work/stderr"
    local got=$?
    if [ "$got" -ne 1 ] || grep -q 'no-such-scene' "$work/stderr"; then
        fail "$what: not refused before reading the scene (status $got: $(head -c 300 "$work/stderr"))"
    else pass; fi
}

# ---- full disk ----------------------------------------------------------------------------------
full="$work/full"
mkdir -p "$full"
if mount -t tmpfs -o size=64k tmpfs "$full" 2>"$work/mount.err"; then
    mounts+=("$full")
    for ext in png exr tif json; do
        old="$full/old.$ext"
        printf 'the old %s file\n' "$ext" >"$old"
        cp "$old" "$work/expected.$ext"
    done
    dd if=/dev/zero of="$full/filler" bs=4k 2>/dev/null  # until the file system is full
    for ext in png exr tif; do
        run 1 "full disk .$ext" render "$scene" "${small[@]}" -q -o "$full/old.$ext"
        grep -q "No space left on device" "$work/stderr" && pass || fail "full disk .$ext: message: $(cat "$work/stderr")"
        cmp -s "$full/old.$ext" "$work/expected.$ext" && pass || fail "full disk .$ext: the old file changed"
    done
    rm -f "$work/elsewhere.png"
    run 1 "full disk statistics" render "$scene" "${small[@]}" -q -o "$work/elsewhere.png" --stats-json "$full/old.json"
    cmp -s "$full/old.json" "$work/expected.json" && pass || fail "full disk statistics: the old file changed"
    no_temporaries "$full" "full disk"
else
    skip "full disk: cannot mount tmpfs ($(head -c 200 "$work/mount.err"))"
fi

# finish_reader PID: a FIFO's reader ends once the writer closes; if the FIFO was replaced instead,
# the reader waits forever on the old one, so it is stopped after 10 s (a bound, not a measurement).
finish_reader() {
    for _ in $(seq 100); do
        kill -0 "$1" 2>/dev/null || break
        sleep 0.1
    done
    kill "$1" 2>/dev/null
    wait "$1" 2>/dev/null
}

# ---- FIFOs, the standard streams, symlinks, long names -------------------------------------------
out="$work/out"
mkdir -p "$out"
mkfifo "$out/stats.fifo" "$out/image.fifo.png"
cat "$out/stats.fifo" >"$work/from-fifo.json" &
reader=$!
run 0 "FIFO as --stats-json" render "$scene" "${small[@]}" -q -o "$out/a.png" --stats-json "$out/stats.fifo"
finish_reader "$reader"
grep -q '"mrays_per_second"' "$work/from-fifo.json" && pass || fail "FIFO as --stats-json: nothing read from it"
[ -p "$out/stats.fifo" ] && pass || fail "FIFO as --stats-json: no longer a FIFO"
cat "$out/image.fifo.png" >"$work/from-fifo.png" &
reader=$!
run 0 "FIFO as -o" render "$scene" "${small[@]}" -q -o "$out/image.fifo.png"
finish_reader "$reader"
cmp -s "$work/from-fifo.png" "$out/a.png" && pass || fail "FIFO as -o: the bytes read differ from the same render to a file"
[ -p "$out/image.fifo.png" ] && pass || fail "FIFO as -o: no longer a FIFO"

# "-" from inside $out: a program that took it for a file name would leave a file "-" there.
(cd "$out" && "$bin" render "$scene" "${small[@]}" -q -o "$out/b.png" --stats-json - >"$work/stdout.json" 2>"$work/stderr")
status=$?
[ "$status" -eq 0 ] && pass || fail "--stats-json -: exit status $status ($(cat "$work/stderr"))"
grep -q '"mrays_per_second"' "$work/stdout.json" && pass || fail "--stats-json -: no JSON on stdout"
[ ! -e "$out/-" ] && pass || fail "--stats-json -: wrote a file named -"
# /dev/stdout in a private mount namespace with a /dev of its own, so that a program that
# replaced /dev/stdout could not break the machine's.
if unshare --mount --propagation private true 2>/dev/null; then
    : >"$work/null"
    unshare --mount --propagation private bash -c '
        mount --bind /dev/null "$4" && mount -t tmpfs -o size=64k tmpfs /dev || exit 99
        : >/dev/null && mount --bind "$4" /dev/null || exit 99
        ln -s /proc/self/fd/1 /dev/stdout && ln -s /proc/self/fd/2 /dev/stderr
        "$0" render "$1" --width 32 --height 18 -q -o "$2" --stats-json /dev/stdout >"$3" || exit 97
        [ -L /dev/stdout ] || exit 98
        [ -z "$(ls -A /dev | grep -v -e "^null$" -e "^stdout$" -e "^stderr$")" ] || exit 96' \
        "$bin" "$scene" "$out/b.png" "$work/stdout.json" "$work/null" 2>"$work/stderr"
    status=$?
    case "$status" in
        0) pass ;;
        99) skip "--stats-json /dev/stdout: cannot set up a private /dev ($(head -c 200 "$work/stderr"))" ;;
        98) fail "--stats-json /dev/stdout: /dev/stdout was replaced" ;;
        96) fail "--stats-json /dev/stdout: files left in /dev" ;;
        *) fail "--stats-json /dev/stdout: exit status $status ($(head -c 300 "$work/stderr"))" ;;
    esac
    [ "$status" -eq 99 ] || { grep -q '"mrays_per_second"' "$work/stdout.json" && pass || fail "--stats-json /dev/stdout: no JSON on stdout"; }
else
    skip "--stats-json /dev/stdout: cannot make a private mount namespace"
fi

printf 'old\n' >"$out/target.png"
ln -s target.png "$out/link.png"
run 0 "symlink as -o" render "$scene" "${small[@]}" -q -o "$out/link.png"
[ -L "$out/link.png" ] && pass || fail "symlink as -o: the link was replaced"
cmp -s "$out/target.png" "$out/a.png" && pass || fail "symlink as -o: the file it points to was not written"

long="$(printf 'n%.0s' $(seq 245)).png"  # 249 characters
run 0 "a 249-character file name" render "$scene" "${small[@]}" -q -o "$out/$long" --stats-json "$out/${long%.png}.jsn"
[ -s "$out/$long" ] && [ -s "$out/${long%.png}.jsn" ] && pass || fail "a 249-character file name: not written"
no_temporaries "$out" "FIFOs, symlinks, long names"

# ---- refused before rendering ---------------------------------------------------------------------
cp "$out/a.png" "$out/same.png"
run 1 "-o and --stats-json name the same file" render "$scene" "${small[@]}" -o "$out/same.png" --stats-json "$out/same.png"
refused_first "same file" -o "$out/same.png" --stats-json "$out/same.png"
cmp -s "$out/same.png" "$out/a.png" && pass || fail "same file: the image was overwritten"
run 1 "-o and --stats-json name the same new file" render "$scene" "${small[@]}" -o "$out/new.png" --stats-json "$out/../out/new.png"
[ ! -e "$out/new.png" ] && pass || fail "same new file: written"
ln -s same.png "$out/same-link.png"
run 1 "--stats-json is a link to the image" render "$scene" "${small[@]}" -o "$out/same.png" --stats-json "$out/same-link.png"

mkdir -p "$out/dir.png"
run 1 "a directory as -o" render "$scene" "${small[@]}" -o "$out/dir.png"
grep -q "dir.png: error: is a directory" "$work/stderr" && pass || fail "a directory as -o: message: $(cat "$work/stderr")"
refused_first "a directory as -o" -o "$out/dir.png"
run 1 "a directory as --stats-json" render "$scene" "${small[@]}" -q -o "$out/c.png" --stats-json "$out/dir.png"
[ ! -e "$out/c.png" ] && pass || fail "a directory as --stats-json: the image was written"

# IFF refuses more than 8192 pixels a side (OpenImageIO's IFF writer); the render would take long.
run 1 "an image size the format refuses" render "$scene" --width 8193 --height 2 -o "$out/wide.iff"
grep -q "cannot take a 8193 x 2 image" "$work/stderr" && pass || fail "size refused: message: $(cat "$work/stderr")"
[ ! -e "$out/wide.iff" ] && pass || fail "size refused: file written"
# OpenImageIO's GIF writer crashes past about 2^24 pixels: refused before the render, no crash.
run 1 "a GIF too large for its writer" render "$scene" --width 4200 --height 4200 --max-rays 1e12 -o "$out/big.gif"
grep -q "gif format cannot take a 4200 x 4200 image" "$work/stderr" && pass || fail "gif size: message: $(cat "$work/stderr")"
[ ! -e "$out/big.gif" ] && pass || fail "gif size refused: file written"

# Formats other than PNG output need the OpenImageIO module (src/io/oiio_module.hpp): without it
# such an output is refused before the render, by name, and PNG is written as ever.
LANECAST_OIIO_MODULE="$work/no-such-module.so" run 1 "an EXR without the OpenImageIO module" \
    render "$scene" "${small[@]}" -o "$out/no-module.exr"
grep -q "cannot load the OpenImageIO module" "$work/stderr" && pass || fail "no module: message: $(cat "$work/stderr")"
[ ! -e "$out/no-module.exr" ] && pass || fail "no module: a file was written"
LANECAST_OIIO_MODULE="$work/no-such-module.so" run 0 "a PNG without the OpenImageIO module" \
    render "$scene" "${small[@]}" -q -o "$out/no-module.png"
[ -s "$out/no-module.png" ] && pass || fail "no module: the PNG was not written"
# A file that is not the module is refused the same way.
echo "not a shared object" >"$work/not-a-module.so"
LANECAST_OIIO_MODULE="$work/not-a-module.so" run 1 "a non-module as the OpenImageIO module" \
    render "$scene" "${small[@]}" -o "$out/bad-module.tif"
grep -q "cannot load the OpenImageIO module $work/not-a-module.so" "$work/stderr" && pass ||
    fail "bad module: message: $(cat "$work/stderr")"

readonly_dir="$work/readonly"
mkdir -p "$readonly_dir"
if mount -t tmpfs -o size=64k,ro tmpfs "$readonly_dir" 2>"$work/mount.err"; then
    mounts+=("$readonly_dir")
    run 1 "a read-only directory" render "$scene" "${small[@]}" -o "$readonly_dir/a.png"
    grep -q "Read-only file system" "$work/stderr" && pass || fail "read-only: message: $(cat "$work/stderr")"
    refused_first "a read-only directory" -o "$readonly_dir/a.png"
    run 1 "a read-only directory for --stats-json" render "$scene" "${small[@]}" -o "$out/d.png" --stats-json "$readonly_dir/s.json"
    [ ! -e "$out/d.png" ] && pass || fail "read-only --stats-json: the image was written"
else
    skip "read-only directory: cannot mount tmpfs ($(head -c 200 "$work/mount.err"))"
fi
no_temporaries "$out" "refused outputs"

# ---- signals ------------------------------------------------------------------------------------
sig="$work/signals"
mkdir -p "$sig"
printf 'old\n' >"$sig/old.png"
LANECAST_TEST_PAUSE_BEFORE_RENAME=5 "$bin" render "$scene" "${small[@]}" -q -o "$sig/old.png" 2>"$work/stderr" &
pid=$!
for _ in $(seq 100); do  # until the temporary file is complete (the hook then waits 5 s)
    [ -n "$(find "$sig" -name '.lc-*' -size +0)" ] && break
    sleep 0.1
done
[ -n "$(find "$sig" -name '.lc-*' -size +0)" ] && pass || fail "SIGTERM: no temporary file in the write phase"
kill -TERM "$pid"
wait "$pid"
status=$?
[ "$status" -eq 143 ] && pass || fail "SIGTERM in the write phase: exit status $status, expected 143"
no_temporaries "$sig" "SIGTERM in the write phase"
[ "$(cat "$sig/old.png")" = old ] && pass || fail "SIGTERM in the write phase: the old file changed"

# signal_during_render SIGNAL STATUS: a 2000 x 2000 render gets SIGNAL after a second; it must
# end with STATUS and leave neither its outputs nor a temporary file. A background job of a
# script ignores SIGINT: the default action is given back. SIGKILL (the OOM killer) cannot be
# caught: the outputs' files have no name yet (O_TMPFILE), so nothing is left all the same.
signal_during_render() {
    local signal="$1" want="$2"
    env --default-signal=INT "$bin" render "$scene" --width 2000 --height 2000 --threads 1 --max-rays 1e11 -q \
        -o "$sig/$signal.png" --stats-json "$sig/$signal.json" 2>"$work/stderr" &
    local pid=$!
    sleep 1
    if kill -0 "$pid" 2>/dev/null; then pass; else fail "SIG$signal: the render ended within a second; the case proves nothing"; fi
    kill -"$signal" "$pid"
    wait "$pid"
    local status=$?
    [ "$status" -eq "$want" ] && pass || fail "SIG$signal during the render: exit status $status, expected $want"
    no_temporaries "$sig" "SIG$signal during the render"
    [ ! -e "$sig/$signal.png" ] && [ ! -e "$sig/$signal.json" ] && pass || fail "SIG$signal during the render: outputs written"
}
signal_during_render INT 130
signal_during_render KILL 137

# ---- deterministic files --------------------------------------------------------------------------
det="$work/deterministic"
mkdir -p "$det"
for ext in png exr tif; do
    "$bin" render "$scene" "${small[@]}" -q -o "$det/first.$ext" && sleep 1.1 &&
        "$bin" render "$scene" "${small[@]}" -q -o "$det/second.$ext" && pass || fail "deterministic .$ext: render failed"
    cmp -s "$det/first.$ext" "$det/second.$ext" && pass || fail "deterministic .$ext: two renders differ"
done
SOURCE_DATE_EPOCH=1700000000 "$bin" render "$scene" "${small[@]}" -q -o "$det/dated.tif" && pass || fail "SOURCE_DATE_EPOCH: render failed"
grep -qa '2023:11:14 22:13:20' "$det/dated.tif" && pass || fail "SOURCE_DATE_EPOCH: no DateTime written"
SOURCE_DATE_EPOCH=yesterday run 1 "SOURCE_DATE_EPOCH not a number" render "$scene" "${small[@]}" -o "$det/bad.png"

echo "$checks passed, $failures failed, $skipped skipped"
[ "$failures" -eq 0 ]
