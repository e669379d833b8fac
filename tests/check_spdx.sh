#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# tests/check_spdx.sh — ctest's license.spdx_lines: every source file of the tree carries the
# SPDX line `SPDX-License-Identifier: Apache-2.0` in its first two lines (line 2 after a
# shebang). Source files: *.hpp, *.cpp, *.sh, *.cmake, *.in, CMakeLists.txt and extension-less
# scripts starting with #!. Files come from git (tracked and untracked, not ignored) in a git
# checkout, else from find without the build directories.
#
# Usage: check_spdx.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  list() { git ls-files --cached --others --exclude-standard; }
else
  list() { find . -path ./.git -prune -o -path './build*' -prune -o -type f -print | sed 's|^\./||'; }
fi
checked=0 missing=()
while IFS= read -r f; do
  [ -f "$f" ] || continue  # deleted in the work tree
  case "${f##*/}" in
  *.hpp | *.cpp | *.sh | *.cmake | *.in | CMakeLists.txt) ;;
  *.*) continue ;;
  *) head -c 2 "$f" | grep -q '^#!' || continue ;;  # an extension-less script
  esac
  checked=$((checked + 1))
  head -n 2 "$f" | grep -q 'SPDX-License-Identifier: Apache-2.0' || missing+=("$f")
done < <(list)
if [ "${#missing[@]}" -gt 0 ]; then
  echo "check_spdx: ${#missing[@]} of $checked source files lack the SPDX line:" >&2
  printf '  %s\n' "${missing[@]}" >&2
  exit 1
fi
[ "$checked" -gt 100 ] || { echo "check_spdx: only $checked source files found in $PWD" >&2; exit 1; }
echo "check_spdx: $checked source files carry the SPDX line"
