#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# tests/check_includes.sh — ctest's layers.includes_flow_one_way: includes flow one way, data ->
# kernels -> acceleration -> shading -> scene description/compile -> render -> API -> CLI. A
# file of the library (soa/, src/, include/) may include a header of its own layer or of a layer
# below it, never one above: a kernel that included the renderer could not be tested, reused or
# reasoned about without it. The layers are the table below (the first line with a matching prefix wins); a file
# under no prefix of the table fails too, so a new directory gets a layer before it gets code.
# A shape's binding header (src/shapes/<shape>.hpp: its description struct and the kinds it
# emits) sits with the kernels, because the kind list the tracers iterate is assembled from the
# bindings; the bindings' parsers and compile steps (src/shapes/*.cpp) sit with the scene.
# Tests, benchmarks, generators and tools sit above every layer and are not checked.
#
# Usage: check_includes.sh SOURCE_DIR
set -euo pipefail
cd "$1"

# rank  layer      path prefixes
layers='
0 data       soa/ include/lanecast/ src/internal_api.hpp src/version.hpp
1 platform   src/platform/ src/io/
5 scene      src/shapes/row_sink.hpp
2 kernels    src/geometry/ src/shapes/*.hpp
3 accel      src/accel/
4 shading    src/shading/
5 scene      src/scene/ src/shapes/
6 render     src/render/
7 api        src/api/
8 cli        src/cli/
'

# rank_of PATH: prints "rank layer" of PATH, nothing if no prefix matches.
rank_of() {
  local path=$1 rank name prefixes p
  while read -r rank name prefixes; do
    [ -n "$rank" ] || continue
    for p in $prefixes; do
      # shellcheck disable=SC2254  # a prefix may be a glob (src/shapes/*.hpp)
      case "$path" in $p*) echo "$rank $name"; return ;; esac
    done
  done <<<"$layers"
}

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  list() { git ls-files --cached --others --exclude-standard -- soa src include; }
else
  list() { find soa src include -type f | sed 's|^\./||'; }
fi

checked=0 bad=()
while IFS= read -r f; do
  [ -f "$f" ] || continue  # deleted in the work tree
  case "$f" in *.hpp | *.cpp | *.h | *.hpp.in) ;; *) continue ;; esac
  read -r own own_name <<<"$(rank_of "$f")" || true
  if [ -z "${own:-}" ]; then
    bad+=("$f: in no layer of tests/check_includes.sh")
    continue
  fi
  checked=$((checked + 1))
  # Project includes only: "soa/...", "src/...", "lanecast/..." (<lanecast/...> too).
  while IFS= read -r inc; do
    case "$inc" in
    soa/* | src/*) target=$inc ;;
    lanecast/*) target=include/$inc ;;
    *) continue ;;
    esac
    read -r r r_name <<<"$(rank_of "$target")" || true
    if [ -z "${r:-}" ]; then
      bad+=("$f: includes $inc, in no layer")
    elif [ "$r" -gt "$own" ]; then
      bad+=("$f ($own_name) includes $inc ($r_name, a layer above)")
    fi
    unset r r_name
  done < <(sed -nE 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*["<]([^">]+)[">].*/\1/p' "$f")
  unset own own_name
done < <(list)

if [ "${#bad[@]}" -gt 0 ]; then
  echo "check_includes: ${#bad[@]} includes run against the layer order (of $checked files):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_includes: $checked files, every include flows one way"
