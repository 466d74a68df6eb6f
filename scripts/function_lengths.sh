#!/usr/bin/env bash
# Lists the functions longer than a bound (80 lines by default) in the given folders (crossval
# and fem by default), from Universal Ctags' `end` field. Exit status 1 when there is one.
# Usage: scripts/function_lengths.sh [max_lines] [folder...]
set -euo pipefail
cd "$(dirname "$0")/.."
max="${1:-80}"
shift || true
dirs=("$@")
[ "${#dirs[@]}" -gt 0 ] || dirs=(crossval fem)
over=$(find "${dirs[@]}" -name '*.cpp' -print0 |
  xargs -0 ctags-universal -x --fields=+ne --c++-kinds=f --_xformat='%F %n %{end} %N' 2>/dev/null |
  awk -v max="$max" '$3 != "" { n = $3 - $2 + 1; if (n > max) print n, $1 ":" $2, $4 }' | sort -rn)
if [ -n "$over" ]; then
  echo "functions over $max lines:"
  echo "$over"
  exit 1
fi
echo "no function over $max lines in ${dirs[*]}"
