#!/usr/bin/env bash
# Installs the Debian 12 packages stiffx needs, when any is missing. Run as root.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsuitesparse-dev libmetis-dev libspectra-dev
  libopenblas0-pthread libopenblas-pthread-dev
  libgmsh-dev gmsh
  libvtk9-dev zlib1g-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev
  pybind11-dev python3-pybind11 python3-numpy python3-scipy python3-pytest
  calculix-ccx chromium libxml2-utils
  slurm-wlm munge
  clang-format clang-tidy ccache clang libclang-rt-14-dev bc universal-ctags
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# CHOLMOD is 5x faster with OpenBLAS than with the reference BLAS (docs/architecture.md, "Measured facts").
for alt in libblas.so.3-x86_64-linux-gnu liblapack.so.3-x86_64-linux-gnu; do
  cand=$(update-alternatives --list "$alt" 2>/dev/null | grep openblas-pthread | head -1 || true)
  [ -n "$cand" ] && update-alternatives --set "$alt" "$cand" >/dev/null 2>&1 || true
done
