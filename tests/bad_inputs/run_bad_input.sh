#!/usr/bin/env bash
# One bad-input test: `stiffx run FILE` must exit 1 (not crash, not hang, not 0) with the error its
# .expect file states (file:line, field path and a phrase), and write no output at all.
# Usage: run_bad_input.sh STIFFX FILE.yaml WORKDIR
set -uo pipefail
stiffx="$1" file="$2" work="$3"
expect="${file%.yaml}.expect"
line=$(sed -n 's/^line: //p' "$expect")
field=$(sed -n 's/^field: //p' "$expect")
phrase=$(sed -n 's/^phrase: //p' "$expect")
rm -rf "$work" && mkdir -p "$work"
# 60 s: every refusal comes from the loader, before any model is built (measured: < 0.1 s each).
timeout -s KILL 60 "$stiffx" run "$file" --out "$work/out" --models analytic \
  >"$work/stdout" 2>"$work/stderr"
rc=$?
fail() { echo "FAIL $(basename "$file"): $*"; echo "--- stderr:"; cat "$work/stderr"; exit 1; }
[ "$rc" -eq 137 ] && fail "hang (killed after 60 s)"
[ "$rc" -ge 128 ] && fail "crash (signal $((rc - 128)))"
[ "$rc" -eq 1 ] || fail "exit status $rc, expected 1"
grep -q "internal error" "$work/stderr" && fail "an input mistake reported as an internal error"
grep -q "runtime error\|AddressSanitizer\|LeakSanitizer" "$work/stderr" && fail "sanitizer report"
place="$file"
[ "$line" != "0" ] && place="$place:$line"
place="$place: "
[ "$field" != "-" ] && place="${place}field '$field': "
grep -qF -- "error: $place" "$work/stderr" || fail "expected the place '$place'"
grep -qF -- "$phrase" "$work/stderr" || fail "expected the phrase '$phrase'"
if [ -e "$work/out" ] && [ -n "$(ls -A "$work/out")" ]; then fail "partial output: $(ls -A "$work/out")"; fi
echo "ok $(basename "$file"): $(grep '^error: ' "$work/stderr" | head -1)"
