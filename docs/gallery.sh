#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# docs/gallery.sh — render the gallery images (docs/gallery.md) and print a table of render times.
#
# Usage: docs/gallery.sh [BUILD_DIR]   (default: build; run ./setup.sh first)
# Renders every gallery scene at its own size with the SIMD backend on all threads into
# docs/images/NAME.png and prints a Markdown table (scene, image size, rays, render seconds,
# Mrays/s) read from each run's statistics JSON.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
bin="$build/lanecast"
scenes=(
  scenes/showcase.json
  scenes/quadrics.json
  scenes/tori.json
  scenes/polygons.json
  scenes/prisms.json
  scenes/lathes.json
  scenes/heightfield.json
  "$build/scenes/heightfield-large.json"
  scenes/sweeps.json
  scenes/patches.json
  scenes/csg.json
  "$build/scenes/csg-cheese.json"
  scenes/capped.json
  scenes/blobs.json
  scenes/implicit.json
  scenes/blobby.json
  scenes/effects/lamp.json
  scenes/effects/area-light.json
  scenes/effects/area-light-center.json
  scenes/effects/reflection.json
  scenes/effects/refraction.json
  scenes/effects/emission.json
  scenes/effects/attenuation.json
  scenes/effects/antialias.json
  scenes/effects/antialias-adaptive.json
  scenes/effects/glass-shadow.json
  scenes/effects/glass-tinted.json
  scenes/effects/glass-touching.json
  scenes/effects/glass-area-spot.json
  scenes/pov/glass-deep.json
)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
field() {  # field FILE KEY: the first numeric value of "KEY": in a statistics JSON
  tr -d '\n' <"$1" | grep -o "\"$2\" *: *[0-9.eE+-]*" | head -1 | sed 's/.*: *//'
}
echo "| scene | image | effects | rays | render s | Mrays/s |"
echo "| --- | --- | --- | --- | --- | --- |"
for scene in "${scenes[@]}"; do
  [ -f "$scene" ] || continue
  name="$(basename "${scene%.json}")"
  "$bin" render "$scene" -o "docs/images/$name.png" --stats-json "$tmp/$name.json" -q
  s="$tmp/$name.json"
  effects="$(tr -d '\n' <"$s" | grep -o '"effects" *: *\[[^]]*\]' | sed 's/.*\[//; s/\]//; s/"//g; s/ //g; s/,/, /g')"
  printf '| %s | %s x %s | %s | %s | %.3f | %.1f |\n' "$name" "$(field "$s" width)" "$(field "$s" height)" \
    "${effects:-none}" "$(field "$s" total)" "$(field "$s" render)" "$(field "$s" mrays_per_second)"
done
