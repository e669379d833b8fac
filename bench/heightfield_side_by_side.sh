#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# bench/heightfield_side_by_side.sh — lanecast's height field against POV-Ray 3.7's height_field on the
# same large map (make_terrain's island at SIDE x SIDE 16-bit samples), per ray and in memory, in ONE
# interleaved run (a shared machine's speed drifts, so only figures measured in the same run compare).
#
# Usage: bench/heightfield_side_by_side.sh [BUILD_DIR] [ROUNDS] [JSON_OUT] [SIDE]
#        (defaults: build, 3, none, 4096; BUILD_DIR and JSON_OUT relative to the repository root)
#   Needs BUILD_DIR/make_terrain and BUILD_DIR/lanecast (ninja -C BUILD_DIR make_terrain lanecast),
#   povray (Debian package `povray`, listed in setup.sh) and python3.
#
# Method: BUILD_DIR/make_terrain writes the map; the script writes the same scene for both: the field in
# the unit box (x = i/(W-1), z = j/(D-1), y = height, the picture's bottom row at z = 0) scaled by
# <10, 2, 10> and centred, seen obliquely from above (about 80 % of the pixels hit it, the top rows
# graze its ridge), no light, ambient-only white, black background; flat (the main row) and smooth;
# and an "empty" scene (same camera, no object) for each renderer's per-ray cost that is not the
# field. Each round runs, one after the other, `povray -D -A +WT1 -F +W512 +H512` on the flat, smooth and
# empty scenes, then `lanecast trace --rays primary --threads 1 --width 512 --height 512 --repeat 5` on
# the same three. ns/ray = (field - empty) / rays: POV-Ray's seconds are its "Trace Time" CPU-seconds
# (parsing and bounding not counted), the min over rounds, over 512 x 512 rays; lanecast's the median
# of all repeat_seconds of all rounds (5 x ROUNDS), over the stats JSON's rays.primary. Ratio: POV-Ray's
# ns/ray over lanecast's (above 1: lanecast is faster). Hit check: POV-Ray's non-black pixels of a
# 64 x 64 PPM render against lanecast's primary_checksum.hits of a 64 x 64 trace, a gap over 1 point
# flagged as WARNING. Memory: the stats JSON's memory_bytes over the map's own W x D x 2 bytes, and
# each renderer's peak RSS (ru_maxrss from os.wait4 of its process), the max over the field runs.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build}"
rounds="${2:-3}"
json_out="${3:-}"
side="${4:-4096}"

fail() { echo "heightfield_side_by_side: $*" >&2; exit 1; }
command -v povray >/dev/null || fail "povray not found: apt-get install povray (setup.sh lists it)"
command -v python3 >/dev/null || fail "python3 not found"
for b in make_terrain lanecast; do
    [ -x "$build_dir/$b" ] || fail "$build_dir/$b not found: ninja -C $build_dir make_terrain lanecast"
done
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || fail "ROUNDS must be a positive integer, got '$rounds'"
[[ "$side" =~ ^[1-9][0-9]*$ ]] && ((side >= 2 && side <= 32768)) || fail "SIDE must be in 2..32768, got '$side'"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$build_dir/make_terrain" "$tmp/map.pgm" "$side" || fail "$build_dir/make_terrain failed"

python3 - "$build_dir/lanecast" "$rounds" "$tmp" "$json_out" "$side" <<'PY'
import json, math, os, re, statistics, subprocess, sys

lanecast, rounds, tmp, json_out, side = os.path.abspath(sys.argv[1]), int(sys.argv[2]), sys.argv[3], sys.argv[4], int(sys.argv[5])
W = H = 512
SMALL = 64
EYE, TARGET, FOV = (0, 3, -8), (0, 0.2, -1.5), 42  # vertical fov, degrees
kinds = ("flat", "smooth", "empty")

def write_scenes(kind):
    field = kind != "empty"
    obj = {"type": "height_field", "image": "map.pgm", "smooth": kind == "smooth", "material": "white",
           "transform": [{"scale": [10, 2, 10]}, {"translate": [-5, 0, -5]}]}
    scene = {"lanecast": 1, "image": {"width": W, "height": H},
             "camera": {"eye": list(EYE), "target": list(TARGET), "fov": FOV},
             "background": [0, 0, 0], "ambient": [1, 1, 1],
             "materials": {"white": {"color": [1, 1, 1], "ka": 1, "kd": 0}}, "objects": [obj] if field else []}
    json.dump(scene, open(f"{tmp}/{kind}.json", "w"), indent=1)
    h_fov = 2 * math.degrees(math.atan(math.tan(math.radians(FOV / 2)) * W / H))
    vec = lambda v: "<" + ", ".join(str(x) for x in v) + ">"
    pov = ["#version 3.7;", "global_settings { assumed_gamma 1.0 ambient_light 1 }",
           f"camera {{ location {vec(EYE)} look_at {vec(TARGET)} right x*{W}/{H} angle {h_fov:.6f} }}",
           "background { color rgb 0 }"]
    if field:
        pov.append(f'height_field {{ pgm "map.pgm" {"smooth " if kind == "smooth" else ""}'
                   "pigment { color rgb 1 } finish { ambient 1 diffuse 0 } scale <10, 2, 10> translate <-5, 0, -5> }")
    open(f"{tmp}/{kind}.pov", "w").write("\n".join(pov) + "\n")

def run(cmd, log):
    """Runs cmd in tmp, its output to log; returns (log text, peak RSS in MiB of that one process)."""
    with open(log, "w") as out:
        p = subprocess.Popen(cmd, cwd=tmp, stdout=out, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
    text = open(log, errors="replace").read()
    if p.returncode != 0:
        sys.exit(f"heightfield_side_by_side: {' '.join(cmd)} failed ({p.returncode}):\n{text.strip()[-600:]}")
    return text, usage.ru_maxrss / 1024

def povray(kind, tag, *opts):
    return run(["povray", f"+I{kind}.pov", "-D", "-A", "+WT1", *opts], f"{tmp}/pov-{kind}-{tag}.log")

def trace(kind, tag, w, h, repeat):
    stats = f"{tmp}/lc-{kind}-{tag}.json"
    _, rss = run([lanecast, "trace", f"{kind}.json", "--rays", "primary", "--threads", "1", "--width", str(w),
                  "--height", str(h), "--repeat", str(repeat), "--stats-json", stats, "-q"], f"{tmp}/lc-{kind}-{tag}.log")
    return json.load(open(stats)), rss

def ppm_hits(path):
    """Fraction of non-black pixels of a binary PPM (P6; POV writes '#' comment lines in the header)."""
    data, pos, fields = open(path, "rb").read(), 0, []
    while len(fields) < 4:
        m = re.compile(rb"\s*(#[^\n]*\n|\S+)").match(data, pos)
        pos = m.end()
        if not m.group(1).startswith(b"#"):
            fields.append(m.group(1))
    w, h, step = int(fields[1]), int(fields[2]), 6 if int(fields[3]) > 255 else 3
    px = data[pos + 1:]
    return sum(1 for k in range(0, w * h * step, step) if any(px[k:k + step])) / (w * h)

def trace_cpu(text):
    m = re.search(r"Trace Time:.*\n\s*using \d+ thread\(s\) with ([0-9.]+) CPU-seconds total", text)
    if not m:
        sys.exit("heightfield_side_by_side: no Trace Time CPU-seconds in POV-Ray's log")
    return float(m.group(1))

for k in kinds:
    write_scenes(k)
fields = kinds[:-1]
pov_hit, lc_hit = {}, {}
for k in fields:
    povray(k, "hit", f"+W{SMALL}", f"+H{SMALL}", "+FP", f"+O{k}-hit.ppm")
    pov_hit[k] = ppm_hits(f"{tmp}/{k}-hit.ppm")
    s, _ = trace(k, "hit", SMALL, SMALL, 1)
    lc_hit[k] = s["primary_checksum"]["hits"] / s["rays"]["primary"]

pov_cpu = {k: [] for k in kinds}
lc_sec = {k: [] for k in kinds}
pov_rss, lc_rss, lc_stats = {k: 0.0 for k in kinds}, {k: 0.0 for k in kinds}, {}
for r in range(1, rounds + 1):
    print(f"round {r}/{rounds}", file=sys.stderr)
    for k in kinds:
        text, rss = povray(k, f"r{r}", "-F", f"+W{W}", f"+H{H}")
        pov_cpu[k].append(trace_cpu(text))
        pov_rss[k] = max(pov_rss[k], rss)
    for k in kinds:
        s, rss = trace(k, f"r{r}", W, H, 5)
        lc_sec[k] += s.get("trace", {}).get("repeat_seconds") or [s["seconds"]["render"]]
        lc_rss[k] = max(lc_rss[k], rss)
        lc_stats[k] = s

map_bytes = side * side * 2
rows, notes = [], []
pov_empty, lc_empty = min(pov_cpu["empty"]), statistics.median(lc_sec["empty"])
for k in fields:
    rays = lc_stats[k]["rays"]["primary"]
    pov_ns = (min(pov_cpu[k]) - pov_empty) * 1e9 / (W * H)
    lc_ns = (statistics.median(lc_sec[k]) - lc_empty) * 1e9 / rays
    mem = lc_stats[k]["memory_bytes"]
    rows.append({"row": k, "side": side, "rounds": rounds, "povray_ns_per_ray": pov_ns, "lanecast_ns_per_ray": lc_ns,
                 "ratio": pov_ns / lc_ns if lc_ns > 0 else float("inf"),
                 "povray_hit": pov_hit[k], "lanecast_hit": lc_hit[k], "memory_bytes": mem, "map_bytes": map_bytes,
                 "memory_ratio": mem / map_bytes, "povray_peak_rss_mib": pov_rss[k], "lanecast_peak_rss_mib": lc_rss[k],
                 "povray_trace_cpu_s": min(pov_cpu[k]), "povray_empty_cpu_s": pov_empty,
                 "lanecast_render_s": statistics.median(lc_sec[k]), "lanecast_empty_s": lc_empty,
                 "povray_empty_rss_mib": pov_rss["empty"], "lanecast_empty_rss_mib": lc_rss["empty"]})
    if abs(pov_hit[k] - lc_hit[k]) > 0.01:
        notes.append(f"WARNING: {k}: POV-Ray hits {100 * pov_hit[k]:.2f} % vs lanecast {100 * lc_hit[k]:.2f} %: "
                     "the two scenes no longer trace the same field")
    if pov_ns <= 0 or lc_ns <= 0:
        notes.append(f"WARNING: {k}: field not slower than the empty scene: the noise swamps the field's cost")

print(f"| {side} x {side} map | POV-Ray ns/ray | lanecast ns/ray | POV-Ray / lanecast | hit % POV / lanecast | "
      "memory_bytes / map bytes | peak RSS POV / lanecast MiB |")
print("|---|---:|---:|---:|---:|---:|---:|")
for x in rows:
    print(f"| {x['row']} | {x['povray_ns_per_ray']:.1f} | {x['lanecast_ns_per_ray']:.1f} | {x['ratio']:.1f}x | "
          f"{100 * x['povray_hit']:.2f} / {100 * x['lanecast_hit']:.2f} | {x['memory_bytes']} / {map_bytes} = "
          f"{x['memory_ratio']:.2f}x | {x['povray_peak_rss_mib']:.0f} / {x['lanecast_peak_rss_mib']:.0f} |")
print()
print(f"{rounds} round(s), interleaved, one thread, {W} x {H} primary rays. POV-Ray: min trace CPU-seconds over rounds; "
      f"lanecast: median of {5 * rounds} repeats; both minus the empty scene ({1e9 * pov_empty / (W * H):.1f} and "
      f"{1e9 * lc_empty / lc_stats['empty']['rays']['primary']:.1f} ns/ray). Empty-scene peak RSS: "
      f"{pov_rss['empty']:.0f} / {lc_rss['empty']:.0f} MiB.")
for n in notes:
    print(n)
if json_out:
    json.dump(rows, open(json_out, "w"), indent=1)
PY
