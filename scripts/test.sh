#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, checks the enumerator naming
# (scripts/tidy.sh, release only: one check is enough), the function-length bound in crossval/ and
# fem/ (scripts/function_lengths.sh) and runs the whole suite.
# Usage: scripts/test.sh [preset]   (release by default; asan for the sanitizer build)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
bash scripts/setup.sh
bash scripts/build.sh "$preset"
if [ "$preset" = release ]; then
  bash scripts/tidy.sh "build/$preset"
  bash scripts/function_lengths.sh 80 crossval fem  # docs/architecture.md, "Size of files and functions"
fi
ctest --preset "$preset" -j "$(nproc)" --timeout 1200
