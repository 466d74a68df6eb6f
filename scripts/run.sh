#!/usr/bin/env bash
# The README's main job: installs what is missing, builds the stiffx target alone (tests and
# benchmarks are scripts/test.sh's), reproduces every case in cases/ into out/ and prints the
# summary table. Arguments go to the stiffx CLI (`bash scripts/run.sh run cases/x.yaml --out out`
# runs one case).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh release stiffx
exec build/release/crossval/stiffx "$@"
