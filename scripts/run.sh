#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, reproduces every case into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh release
if [ -x build/release/crossval/stiffx ]; then
  exec build/release/crossval/stiffx "$@"
else
  # Until the cross-validation CLI exists, the main job runs the beam examples.
  exec build/release/fem/stiffx_beam_examples "$@"
fi
