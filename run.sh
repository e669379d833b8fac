#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# run.sh — the main job: set up, build, render the showcase and print the statistics.
#
# Usage: ./run.sh [SCENE] [OUTPUT]   (defaults: scenes/showcase.json, out/showcase.png)
set -euo pipefail
cd "$(dirname "$0")"
./setup.sh build
scene="${1:-scenes/showcase.json}"
output="${2:-out/$(basename "${scene%.*}").png}"
mkdir -p "$(dirname "$output")"
./build/lanecast render "$scene" -o "$output" --stats --stats-json "${output%.*}.stats.json"
echo "run: image in $output, statistics in ${output%.*}.stats.json"
