#!/usr/bin/env bash
# The app's --export and `taskalgebra-cli render` draw a view with the same builder: for each
# map, expression, class and view the two PNGs have the same size and at most 1% of pixels
# differ (the window's OpenGL 3 and OSMesa's OpenGL 2 may rasterise edges differently).
set -uo pipefail
app=$1 cli=$2
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
while read -r map class expr; do
  for view in evf policy actions rewards trajectories; do
    name="$map-$class-$view"
    "$cli" render --map "$map" --class "$class" --expr "$expr" --view "$view" --out "$tmp/$name-render.png" 2>"$tmp/err" ||
      { echo "FAIL $name: render exited $?"; cat "$tmp/err"; fail=1; continue; }
    "$app" --map "$map" --class "$class" --expr "$expr" --view "$view" --frames 3 --export "$tmp/$name-app.png" 2>"$tmp/err" ||
      { echo "FAIL $name: the app exited $?"; cat "$tmp/err"; fail=1; continue; }
    if out=$(python3 "$root/tests/png_diff.py" "$tmp/$name-app.png" "$tmp/$name-render.png" 1.0); then
      echo "ok   $name: $out"
    else
      echo "FAIL $name: $out"; fail=1
    fi
  done
done <<'CASES'
four-rooms dsp L ^ T
four-rooms discounted !(T | L)
four-rooms-40 dsp B0 & !B1
xy-plane dsp Left | Top
CASES
exit $fail
