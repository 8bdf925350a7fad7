#!/usr/bin/env bash
# Every view on every shipped map, and every view of the object game in each setting, at 1600x1000
# and at 1024x700: the app exits 0 and its screenshot is not blank (many colours in all, and in the view area at the right).
set -uo pipefail
app=$1
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
maps=$(ls "$root/assets/maps" | sed 's/\.map$//')
views=$("$app" --help | sed -n 's/.*the view to show: \([a-z, ]*\).*/\1/p' | tr -d ',')
[ -n "$views" ] || { echo "FAIL cannot read the views from --help"; exit 1; }
game_views=$("$app" --help | sed -n 's/.*(views: \([a-z, ]*\)).*/\1/p' | tr -d ',')
[ -n "$game_views" ] || { echo "FAIL cannot read the object game's views from --help"; exit 1; }
# every map with the map views, then the object game in each setting with its views
domains=""
for map in $maps; do for view in $views; do domains="$domains --map:$map:$view"; done; done
for setting in dsp discounted relaxed; do for view in $game_views; do domains="$domains --game:$setting:$view"; done; done
for size in 1600x1000 1024x700; do
  w=${size%x*} h=${size#*x}
  for d in $domains; do
      IFS=: read -r flag map view <<<"$d"
      shot="$tmp/$map-$view-$size.png"
      "$app" "$flag" "$map" --view "$view" --width "$w" --height "$h" --frames 4 --screenshot "$shot" >"$tmp/out" 2>"$tmp/err"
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
exit $fail
