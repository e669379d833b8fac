#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# bench/compiled_out.sh — does an effect the scene does not use cost anything? Renders a scene
# with only local Phong shading with two builds side by side: the full one and one configured
# with -DLANECAST_EFFECTS=local (area lights, emission, reflection/refraction, anti-aliasing
# compiled out), interleaved round by round so load drifts hit both alike; prints the median
# render time of each and their ratio, and checks the images are bit-identical.
#
# Usage: bench/compiled_out.sh FULL_LANECAST LOCAL_LANECAST [SCENE] [THREADS] [ROUNDS]
#   e.g. cmake -S . -B build-local -G Ninja -DLANECAST_EFFECTS=local && ninja -C build-local lanecast_cli
#        bench/compiled_out.sh build/lanecast build-local/lanecast
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
full="$1"
local_bin="$2"
scene="${3:-$here/scenes/effects/local-only.json}"
threads="${4:-1}"
rounds="${5:-9}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

render_seconds() {  # BINARY OUTPUT
    "$1" render "$scene" -o "$2" --threads "$threads" -q --stats-json "$work/s.json"
    python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["seconds"]["render"])' "$work/s.json"
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

tf=() tl=()
for ((r = 0; r < rounds; ++r)); do
    tf+=("$(render_seconds "$full" "$work/full.exr")")
    tl+=("$(render_seconds "$local_bin" "$work/local.exr")")
done
mf="$(printf '%s\n' "${tf[@]}" | median)"
ml="$(printf '%s\n' "${tl[@]}" | median)"
same="$(cmp -s <(idiff -fail 0 -warn 0 "$work/full.exr" "$work/local.exr" >/dev/null 2>&1 && echo yes || echo no) <(echo yes) && echo "bit-identical" || echo "DIFFERENT")"
echo "| build | median render s ($rounds rounds, $threads thread(s), $(basename "$scene")) |"
echo "| --- | ---: |"
echo "| full (all effects compiled in) | $mf |"
echo "| -DLANECAST_EFFECTS=local | $ml |"
awk -v f="$mf" -v l="$ml" -v s="$same" 'BEGIN { printf "\nfull / local = %.3f; images %s\n", f / l, s }'
