#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# bench/process_cpu.sh — whole-process CPU time of lanecast and POV-Ray 3.7 on the same scenes,
# measured interleaved in one run: scenes/pov/{torus,csg,lathe,glass-deep}.pov beside scenes/pov/*.json (the
# same geometry, camera, light and finish) at 640 x 480, and scenes/pov/w1-sphere-grid.pov beside
# W1 (scenes/bench/w1-sphere-grid.json) at 1920 x 1080; one render thread each.
#
# Usage: bench/process_cpu.sh [LANECAST_BIN] [ROUNDS] [JSON_OUT]   (defaults: build/lanecast, 5)
#
# Method: per round and scene, `lanecast render SCENE.json --threads 1` and `povray +WW +HH
# -A -D +WT1 SCENE.pov` (W x H: the JSON scene's image), one after the other: user + sys seconds of the whole process from
# getrusage (start-up, parsing, bounding, rendering, writing the PNG), and wall seconds. Per scene the
# minimum over rounds; the ratio is POV-Ray's CPU over lanecast's (above 1: lanecast uses less).
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/lanecast}"
rounds="${2:-5}"
json_out="${3:-}"
fail() { echo "process_cpu: $*" >&2; exit 1; }
command -v povray >/dev/null || fail "povray not found (setup.sh installs it)"
[ -x "$bin" ] || fail "$bin not found"
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || fail "ROUNDS must be a positive integer, got '$rounds'"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
python3 - "$bin" "$rounds" "$tmp" "$json_out" torus csg lathe glass-deep w1-sphere-grid <<'PY'
import json, os, resource, subprocess, sys, time
bin, rounds, tmp, json_out, scenes = os.path.abspath(sys.argv[1]), int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5:]
root = os.getcwd()

def scene_json(s):
    """The lanecast scene of scenes/pov/S.pov: scenes/pov/S.json, else scenes/bench/S.json."""
    own = f"{root}/scenes/pov/{s}.json"
    return own if os.path.exists(own) else f"{root}/scenes/bench/{s}.json"

def image_size(path):
    """The scene's "image" size (the files may start with // comment lines)."""
    text = "".join(line for line in open(path) if not line.lstrip().startswith("//"))
    image = json.loads(text).get("image", {})
    return image.get("width", 640), image.get("height", 480)

size = {s: image_size(scene_json(s)) for s in scenes}

def run(cmd, cwd):
    """user + sys seconds (getrusage, microseconds) and wall seconds of one child process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    done = subprocess.run(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        sys.exit(f"process_cpu: {' '.join(cmd)} failed: {done.stderr.strip()[-400:]}")
    user, sys_ = after.ru_utime - before.ru_utime, after.ru_stime - before.ru_stime
    return {"cpu": user + sys_, "user": user, "sys": sys_, "wall": wall}

best = {}
for _ in range(rounds):
    for s in scenes:
        w, h = size[s]
        for who, cmd in (("lanecast", [bin, "render", scene_json(s), "--threads", "1", "-o",
                                       f"{tmp}/lanecast-{s}.png", "-q"]),
                         ("povray", ["povray", f"+W{w}", f"+H{h}", "-A", "-D", "+WT1", f"+O{tmp}/povray-{s}.png",
                                     f"{root}/scenes/pov/{s}.pov"])):
            m = run(cmd, tmp)
            if (who, s) not in best or m["cpu"] < best[(who, s)]["cpu"]:
                best[(who, s)] = m
rows = []
print("| scene | image | lanecast CPU s | POV-Ray CPU s | POV-Ray / lanecast | lanecast wall s | POV-Ray wall s |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: |")
for s in scenes:
    l, p = best[("lanecast", s)], best[("povray", s)]
    ratio = p["cpu"] / l["cpu"] if l["cpu"] > 0 else float("inf")
    rows.append({"scene": s, "width": size[s][0], "height": size[s][1], "lanecast": l, "povray": p, "ratio": ratio})
    print(f"| {s} | {size[s][0]} x {size[s][1]} | {l['cpu']:.3f} | {p['cpu']:.3f} | {ratio:.1f}x | {l['wall']:.3f} | "
          f"{p['wall']:.3f} |")
if json_out:
    json.dump({"rounds": rounds, "rows": rows}, open(json_out, "w"), indent=1)
PY
