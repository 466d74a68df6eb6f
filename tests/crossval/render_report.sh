#!/usr/bin/env bash
# Renders a case's report.html in headless Chromium and fails on any console error, a missing
# screenshot, or a page that references the network. Usage: render_report.sh STIFFX CASE WORKDIR
set -euo pipefail
if [ -n "${STIFFX_SKIP_HEAVY:-}" ]; then echo "skipped (STIFFX_SKIP_HEAVY)"; exit 0; fi
stiffx="$1"; case_file="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
"$stiffx" run "$case_file" --out "$work/out" --mesh quick >/dev/null
html=$(ls "$work"/out/*/report.html)
if grep -Eq '(src|href)="(https?:)?//' "$html"; then echo "report.html references the network"; exit 1; fi
chromium=/usr/bin/chromium
[ -x "$chromium" ] || { echo "chromium not installed at $chromium"; exit 1; }
"$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$work/profile" --window-size=1280,2400 --screenshot="$work/report.png" \
  --enable-logging=stderr --v=0 "file://$html" 2>"$work/chromium.log" || true
[ -s "$work/report.png" ] || { echo "no screenshot"; cat "$work/chromium.log"; exit 1; }
if grep -E 'CONSOLE\(|Uncaught|console\.error' "$work/chromium.log"; then
  echo "console errors while rendering $html"; exit 1
fi
echo "rendered $html -> $work/report.png"
