#!/usr/bin/env bash
# Every canonical figure is byte-identical when two separate processes render it (fixed size and
# DPI, no imgui.ini, the shipped font, seeded learners).
set -uo pipefail
cli=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for run in a b; do
  "$cli" figures --out "$tmp/$run" >/dev/null 2>"$tmp/err-$run" || { echo "FAIL figures exited $? (run $run)"; cat "$tmp/err-$run"; exit 1; }
done
fail=0 count=0
for f in "$tmp"/a/*.png; do
  name=$(basename "$f")
  count=$((count + 1))
  if cmp -s "$f" "$tmp/b/$name"; then echo "ok   $name"; else echo "FAIL $name differs between two processes"; fail=1; fi
done
[ "$count" -ge 30 ] || { echo "FAIL only $count figures written"; fail=1; }
[ "$(ls "$tmp/b" | wc -l)" = "$count" ] || { echo "FAIL the two runs wrote different sets of figures"; fail=1; }
exit $fail
