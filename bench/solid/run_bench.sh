#!/usr/bin/env bash
# stiffx vs CalculiX on tet10 rod meshes from ~3e4 to ~7.5e5 dofs (issue 3 benchmark).
# Usage: bench/solid/run_bench.sh BUILD_DIR [OUT_DIR]
#   BUILD_DIR holds bench/solid/solid_bench (Release). Results: OUT_DIR/results.jsonl (one JSON
#   object per mesh) and OUT_DIR/summary.md. ccx runs 6 steps (the 6×6 compliance) up to 2e5
#   dofs, and a single step at every size. Takes ~30 min and ~9 GB at the largest size.
set -euo pipefail
build=${1:?usage: run_bench.sh BUILD_DIR [OUT_DIR]}
out=${2:-/tmp/stiffx_solid_bench}
bin=$build/bench/solid/solid_bench
mkdir -p "$out"
: > "$out/results.jsonl"
# Mesh sizes [m] of a D = 50 mm, L = 500 mm rod: ~3e4, 1e5, 2e5, 4e5, 7.5e5 dofs.
sizes=(${STIFFX_BENCH_SIZES:-0.0098 0.0066 0.0052 0.0042 0.0034})
for h in "${sizes[@]}"; do
  "$bin" mesh --size "$h" --out "$out/rod_$h.msh" >> "$out/meshes.jsonl"
done
for h in "${sizes[@]}"; do
  n=$(grep -c . "$out/rod_$h.msh" || true)
  # 6 ccx steps while the mesh is at most ~2e5 dofs (~70k nodes), a single step above.
  nodes=$(grep -o '"n_nodes": [0-9]*' "$out/meshes.jsonl" | sed -n "$(( $(printf '%s\n' "${sizes[@]}" | grep -n "^$h$" | cut -d: -f1) ))p" | grep -o '[0-9]*$')
  if [ "$nodes" -le 70000 ]; then steps=(--ccx-steps 6 --ccx-single); else steps=(--ccx-steps 1); fi
  echo "bench: h = $h m, $nodes nodes, ccx ${steps[*]}" >&2
  "$bin" solve "$out/rod_$h.msh" "${steps[@]}" --threads 2 --workdir "$out" | tr -d '\n' >> "$out/results.jsonl"
  echo >> "$out/results.jsonl"
  : "$n"
done
"$build/bench/solid/solid_bench_summary" "$out/results.jsonl" > "$out/summary.md" || true
echo "bench: results in $out/results.jsonl, table in $out/summary.md" >&2
