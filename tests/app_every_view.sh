#!/usr/bin/env bash
# Every view on every shipped map, at 1600x1000 and at 1024x700: the app exits 0 and its
# screenshot is not blank (many colours in all, and in the view area at the right).
set -uo pipefail
app=$1
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
maps=$(ls "$root/assets/maps" | sed 's/\.map$//')
views=$("$app" --help | sed -n 's/.*the view to show: \([a-z, ]*\).*/\1/p' | tr -d ',')
[ -n "$views" ] || { echo "FAIL cannot read the views from --help"; exit 1; }
for size in 1600x1000 1024x700; do
  w=${size%x*} h=${size#*x}
  for map in $maps; do
    for view in $views; do
      shot="$tmp/$map-$view-$size.png"
      "$app" --map "$map" --view "$view" --width "$w" --height "$h" --frames 4 --screenshot "$shot" >"$tmp/out" 2>"$tmp/err"
      rc=$?
      if [ $rc != 0 ] || [ ! -s "$shot" ]; then
        echo "FAIL $map $view $size: exit $rc"; cat "$tmp/err"; fail=1
        continue
      fi
      read -r pw ph all right < <(python3 "$root/tests/png_stats.py" "$shot" 0.45)
      if [ "$pw" != "$w" ] || [ "$ph" != "$h" ] || [ "$all" -lt 40 ] || [ "$right" -lt 12 ]; then
        echo "FAIL $map $view $size: ${pw}x$ph, $all colours, $right in the view area"; fail=1
      else
        echo "ok   $map $view $size ($all colours, $right in the view area)"
      fi
    done
  done
done
exit $fail
