#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# bench/effect_costs.sh — what each effect costs on the showcase, as a Markdown table.
#
# Usage: bench/effect_costs.sh [LANECAST] [SCENE] [THREADS] [REPEAT] [JSON_OUT]
#   LANECAST  the lanecast binary (default build/lanecast)
#   SCENE     default scenes/showcase.json
#   THREADS   render threads (default 1: least noise on a shared machine)
#   REPEAT    renders per row; the median render time is reported (default 3)
#   JSON_OUT  also write the rows (name, render seconds per round, rays) there, for bench/report.sh
#
# Method: the baseline is the scene with every effect switched off (render.disable_effects)
# except local diffuse + ambient shading; each row switches ONE more effect on and reports its
# median render time, the difference to the baseline and the rays it traced. Effects that only
# act together with another are measured with it (adaptive_aa needs supersampling; area lights
# without shadows only cost their N light evaluations). The last row is the scene as written
# (everything on). The rows run interleaved (row after row, REPEAT rounds) so machine load
# drifts hit every row alike. Needs python3 (to write the scene variants).
set -euo pipefail

here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$here/build/lanecast}"
scene="${2:-$here/scenes/showcase.json}"
threads="${3:-1}"
repeat="${4:-3}"
json_out="${5:-}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

all="shadows spot_cones specular attenuation area_lights emission emitters reflection refraction supersampling adaptive_aa"
# name|effects kept on besides diffuse and ambient ("*" = the scene as written)
rows=(
  "local diffuse + ambient (baseline)|"
  "shadows|shadows"
  "spot_cones|spot_cones"
  "specular|specular"
  "attenuation|attenuation"
  "area_lights (no shadows)|area_lights"
  "area_lights + shadows|area_lights shadows"
  "emission|emission"
  "emitters|emitters"
  "reflection|reflection"
  "refraction|refraction"
  "supersampling|supersampling"
  "supersampling + adaptive_aa|supersampling adaptive_aa"
  "everything (the scene as written)|*"
)

# Write one scene variant per row: the scene with render.disable_effects set.
python3 - "$scene" "$work" "$all" "${rows[@]}" <<'EOF'
import json, sys
scene, work, all_effects, rows = sys.argv[1], sys.argv[2], sys.argv[3].split(), sys.argv[4:]
# The scene format allows // and /* */ comments; drop them (strings here hold no slashes).
text, out, i = open(scene).read(), [], 0
while i < len(text):
    if text.startswith('//', i):
        i = text.find('\n', i)
        i = len(text) if i < 0 else i
    elif text.startswith('/*', i):
        i = text.find('*/', i) + 2
    else:
        out.append(text[i]); i += 1
base = json.loads(''.join(out))
for k, row in enumerate(rows):
    keep = row.split('|', 1)[1].split()
    d = json.loads(json.dumps(base))
    if keep != ['*']:
        d.setdefault('render', {})['disable_effects'] = [e for e in all_effects if e not in keep]
    json.dump(d, open(f'{work}/row{k}.json', 'w'))
EOF

declare -A times rays
for ((r = 0; r < repeat; ++r)); do
  for k in "${!rows[@]}"; do
    "$bin" render "$work/row$k.json" -o "$work/out.png" --threads "$threads" -q --stats-json "$work/s.json"
    read -r t n < <(python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print(s["seconds"]["render"], s["rays"]["total"])' "$work/s.json")
    times[$k]="${times[$k]:-} $t"
    rays[$k]="$n"
  done
done

if [ -n "$json_out" ]; then
  for k in "${!rows[@]}"; do echo "${rows[$k]%%|*}|${times[$k]}|${rays[$k]}"; done |
    python3 -c 'import json, sys
rows = [dict(zip(("name", "seconds", "rays"), l.rstrip("\n").split("|"))) for l in sys.stdin]
for r in rows: r["seconds"], r["rays"] = [float(x) for x in r["seconds"].split()], int(r["rays"])
json.dump({"scene": sys.argv[2], "threads": int(sys.argv[3]), "repeat": int(sys.argv[4]), "version": sys.argv[5],
           "rows": rows}, open(sys.argv[1], "w"), indent=1)' "$json_out" "$(basename "$scene")" "$threads" "$repeat" "$("$bin" --version)"
fi

median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

echo "Showcase effect costs: $(basename "$scene"), $("$bin" --version), $threads thread(s), median of $repeat renders"
echo
echo "| effect switched on | render s | vs baseline | rays |"
echo "| --- | ---: | ---: | ---: |"
base_t="$(echo "${times[0]}" | median)"
for k in "${!rows[@]}"; do
  name="${rows[$k]%%|*}"
  t="$(echo "${times[$k]}" | median)"
  awk -v n="$name" -v t="$t" -v b="$base_t" -v r="${rays[$k]}" \
    'BEGIN { d = t - b; printf "| %s | %.3f | %s%.3f s (%+.0f%%) | %d |\n", n, t, (d >= 0 ? "+" : ""), d, 100 * d / b, r }'
done
