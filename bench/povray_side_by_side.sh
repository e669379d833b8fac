#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# bench/povray_side_by_side.sh — lanecast's quadric, torus, polygon, lathe, sor, prism (straight,
# curved, conic), blob, poly, patch, cylinder, cone, disc and CSG kernels
# against POV-Ray 3.7 in ONE run on this machine (a shared machine's speed drifts, so only figures
# measured interleaved in the same run compare).
#
# Usage: bench/povray_side_by_side.sh [BUILD_DIR] [ROUNDS] [JSON_OUT]   (defaults: build, 3; BUILD_DIR
#        relative to the repository root; JSON_OUT: also write the figures there for bench/report.sh)
#   Needs BUILD_DIR/bench_shapes (ninja -C BUILD_DIR bench_shapes), povray (Debian package
#   `povray`, listed in setup.sh) and python3. Takes about a minute per round.
#   LANECAST_POV_SHAPES="sor spline_prism": only those shapes (default: every one).
#
# Method (POV-Ray's own cost per ray-object pair, as its micro-benchmarks measure it: the trace time
# of N copies minus that of one, over N - 1): `bench_shapes --write-pov` writes, per shape, POV scenes of
# bench_shapes' image set (same camera window, same geometry) with K = 1 and K = N staggered
# copies (N = 33 quadrics, polygon, lathe, prism, blob and CSG, 17 torus, 5 poly), no light, ambient-only finish.
# Each round, per shape, runs POV at K = 1 and K = N (512 x 512 camera rays, no AA, automatic bounding off, one
# thread) and then bench_shapes' image entries at every lane type of the build (3 repetitions):
# float, floatv and floatv_pair, and where the build has BUILD_DIR/bench_shapes_avx512 (an
# AVX-512 build machine) that program's floatv16 and floatv16_pair too; interleaved so POV and
# lanecast see the same machine state. POV ns per ray-object pair = (CPU(N) - CPU(1)) / (262144 (N - 1)), each
# CPU POV's trace CPU-seconds, the min over rounds; lanecast ns per test = 1e9 / items_per_second,
# the median over all repetitions of all rounds. The hit rates are the check that both trace the
# same thing: POV's is counted on a 64 x 64 render of the K = 1 scene (lanecast's exact ray set),
# lanecast's is bench_shapes' hit_rate counter; a gap over 1 point is flagged under the table.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build}"
rounds="${2:-3}"
json_out="${3:-}"
bench="$build_dir/bench_shapes"
[ ! -x "$build_dir/bench_shapes_avx512" ] || bench="$build_dir/bench_shapes_avx512"

fail() { echo "povray_side_by_side: $*" >&2; exit 1; }
command -v povray >/dev/null || fail "povray not found: apt-get install povray (setup.sh lists it)"
command -v python3 >/dev/null || fail "python3 not found"
[ -x "$bench" ] || fail "$bench not found: build it with ninja -C $build_dir bench_shapes"
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || fail "ROUNDS must be a positive integer, got '$rounds'"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$bench" --write-pov "$tmp" >"$tmp/manifest" || fail "$bench --write-pov failed (an older build? rebuild bench_shapes)"
if [ -n "${LANECAST_POV_SHAPES:-}" ]; then
    grep -E "^($(echo "$LANECAST_POV_SHAPES" | tr -s ' ' '|')) " "$tmp/manifest" >"$tmp/manifest.some" ||
        fail "no shape of LANECAST_POV_SHAPES='$LANECAST_POV_SHAPES' in the manifest"
    mv "$tmp/manifest.some" "$tmp/manifest"
fi

# povray SCENE LOG [options...]: one render, its log kept; fails loudly if POV does.
povray_run() {
    local scene="$1" log="$2"
    shift 2
    povray +I"$scene" -D -A -MB +WT1 "$@" >"$log" 2>&1 || { tail -20 "$log" >&2; fail "povray failed on $scene"; }
}
# The trace CPU-seconds of a POV log ("Trace Time: ... using 1 thread(s) with X CPU-seconds total").
trace_cpu() {
    grep -A1 'Trace Time' "$1" | sed -n 's/.*with \([0-9.]*\) CPU-seconds total.*/\1/p'
}

while read -r shape copies prefix; do
    povray_run "$tmp/${shape}_K1.pov" "$tmp/${shape}_hit.log" +W64 +H64 +FP +O"$tmp/${shape}_hit.ppm"
done <"$tmp/manifest"

for ((r = 1; r <= rounds; ++r)); do
    echo "round $r/$rounds" >&2
    while read -r shape copies prefix; do
        for k in 1 "$copies"; do
            log="$tmp/${shape}_K${k}_r${r}.log"
            povray_run "$tmp/${shape}_K${k}.pov" "$log" -F +W512 +H512
            cpu="$(trace_cpu "$log")"
            [ -n "$cpu" ] || fail "no trace CPU time in $log"
            echo "$cpu" >>"$tmp/${shape}_K${k}.cpu"
        done
        "$bench" --benchmark_filter="^${prefix}/float(|v|v_pair|v16|v16_pair)/image/now\$" --benchmark_repetitions=3 \
            --benchmark_format=json >"$tmp/${shape}_r${r}.json" 2>/dev/null || fail "$bench failed for $shape"
    done <"$tmp/manifest"
done

python3 - "$tmp" "$rounds" "$json_out" <<'EOF'
import json, os, re, statistics, sys

tmp, rounds, json_out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
figures = []
rays = 512 * 512

def ppm_hit_fraction(path):
    # Binary PPM (P6) with POV's comment lines; a hit pixel is any non-black one (background black).
    # Counted from the image, not POV's "Succeeded" counter: for a clipped_by object that counts
    # the quadric's hits before the clip (76 % vs the visible 54 % for the clipped cylinder).
    data = open(path, "rb").read()
    tokens, i = [], 0
    while len(tokens) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            i = data.index(b"\n", i)
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        tokens.append(data[i:j])
        i = j
    w, h, step = int(tokens[1]), int(tokens[2]), 3 * (2 if int(tokens[3]) > 255 else 1)
    px = data[i + 1:]
    return sum(1 for k in range(0, w * h * step, step) if any(px[k:k + step])) / (w * h)

def pov_tests(log, copies):
    # POV's primitive counter (Quadric, Torus, Polygon, Prism, Lathe, Blob, Quartic/Poly, Cone/Cylinder, Disc) per ray-object pair: < 1 where its
    # bbox check rejected.
    for line in open(log, errors="replace"):
        m = re.match(r"(Quadric|Torus|Polygon|Prism|Lathe|Blob|Quartic/Poly|Cone/Cylinder|Disc)\s+(\d+)\s+(\d+)", line)
        if m:
            return int(m.group(2)) / (rays * copies)
    return float("nan")

# The packet lane types, in column order, and how the table names them (soa/lanes.hpp).
lane_types = [("floatv", "8"), ("floatv_pair", "8x2"), ("floatv16", "16"), ("floatv16_pair", "16x2")]
ns_rows, ratio_rows, notes, tests, counts = [], [], [], [], []
present = []
for line in open(os.path.join(tmp, "manifest")):
    shape, copies, prefix = line.split()
    copies = int(copies)
    counts.append(f"{shape} {copies}")
    cpu1 = min(float(x) for x in open(os.path.join(tmp, f"{shape}_K1.cpu")))
    cpun = min(float(x) for x in open(os.path.join(tmp, f"{shape}_K{copies}.cpu")))
    pov_ns = (cpun - cpu1) * 1e9 / (rays * (copies - 1))
    pov_hit = ppm_hit_fraction(os.path.join(tmp, f"{shape}_hit.ppm"))
    runs = {"float": []}
    runs.update({t: [] for t, _ in lane_types})
    hit = float("nan")
    for r in range(1, rounds + 1):
        for b in json.load(open(os.path.join(tmp, f"{shape}_r{r}.json")))["benchmarks"]:
            if b.get("run_type", "iteration") != "iteration":
                continue
            kind = b["name"].split("/")[1]
            runs[kind].append(b["items_per_second"])
            hit = b["hit_rate"]
    present = [(t, label) for t, label in lane_types if runs[t]]
    scalar_ns = 1e9 / statistics.median(runs["float"])
    simd_ns = [1e9 / statistics.median(runs[t]) for t, _ in present]
    ns_rows.append(f"| {shape} | {pov_ns:.1f} | {100 * pov_hit:.2f} | {100 * hit:.2f} | {scalar_ns:.2f} | "
                   + " | ".join(f"{x:.2f}" for x in simd_ns) + " |")
    ratio_rows.append(f"| {shape} | " + " | ".join(f"{scalar_ns / x:.1f}x" for x in simd_ns) + " | "
                      + " | ".join(f"{pov_ns / x:.1f}x" for x in simd_ns) + " |")
    if abs(pov_hit - hit) > 0.01:
        notes.append(f"WARNING: {shape}: POV hits {100 * pov_hit:.2f}% vs lanecast {100 * hit:.2f}%: the scenes "
                     "no longer trace the same geometry (bench_quadric.cpp pov_cases vs bench_shapes_cases.hpp)")
    log = os.path.join(tmp, f"{shape}_K{copies}_r1.log")
    counted = pov_tests(log, copies)  # nan for CSG: POV counts its children, not the object
    tests.append(f"{shape} {counted:.2f}" if counted == counted else f"{shape} n/a")
    figures.append({"shape": shape, "copies": copies, "povray_ns": pov_ns, "povray_hit": pov_hit,
                    "lanecast_hit": hit, "scalar_ns": scalar_ns,
                    "simd_ns": {label: x for (_, label), x in zip(present, simd_ns)},
                    "povray_tests_per_pair": counted if counted == counted else None})

labels = [label for _, label in present]
print("| shape | POV-Ray ns/pair | POV hit % | lanecast hit % | lanecast scalar ns/test | "
      + " | ".join(f"SIMD{l} ns/test" for l in labels) + " |")
print("|---|---|---|---|---|" + "---|" * len(labels))
print("\n".join(ns_rows))
print()
print("| shape | " + " | ".join(f"SIMD{l} / scalar" for l in labels) + " | "
      + " | ".join(f"POV / SIMD{l}" for l in labels) + " |")
print("|---|" + "---|" * (2 * len(labels)))
print("\n".join(ratio_rows))
print()
print(f"{rounds} round(s), interleaved. POV-Ray 3.7: min trace CPU of K = 1 and K = N copies (N: "
      + ", ".join(counts) + f"), 512x512 rays, -MB, 1 thread. lanecast: median of {3 * rounds} repetitions, "
      "4096 rays x 16 copies. SIMD8: floatv, 8 lanes (AVX2); SIMD8x2: floatv_pair, two floatv packets in "
      "lockstep; SIMD16 and SIMD16x2: floatv16 (AVX-512) and floatv16_pair, bench_shapes_avx512 only.")
print("POV hit % from a 64x64 render (lanecast's exact rays). POV's counted tests per ray-object pair: "
      + ", ".join(tests) + ".")
for n in notes:
    print(n)
if json_out:
    json.dump({"rounds": rounds, "repetitions": 3 * rounds, "rays": rays, "shapes": figures, "notes": notes},
              open(json_out, "w"), indent=1)
EOF
