#!/usr/bin/env bash
# The taskalgebra executable's command line: screenshots, and bad options refused clearly.
set -uo pipefail
app=$1
data=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # name, expected exit code, command...
  local name=$1 want=$2
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL $name: exit $got, wanted $want"; cat "$tmp/err"; fail=1
  else
    echo "ok   $name"
  fi
}
check "screenshot of the EVF view" 0 "$app" --frames 3 --screenshot "$tmp/shot.png"
[ -s "$tmp/shot.png" ] && head -c 8 "$tmp/shot.png" | od -An -tx1 | grep -q "89 50 4e 47" || { echo "FAIL no PNG written"; fail=1; }
check "FILE gets .png" 0 "$app" --view table --frames 2 --screenshot "$tmp/table"
[ -s "$tmp/table.png" ] || { echo "FAIL table.png missing"; fail=1; }
check "a bad --expr still runs (the error is shown in Compose)" 0 "$app" --expr "T &&& (" --frames 2 --screenshot "$tmp/bad.png"
check "40-goal map" 0 "$app" --map four-rooms-40 --view hasse --frames 2 --screenshot "$tmp/h40.png"
check "a map file" 0 "$app" --map-file "$data/tiny.map" --view policy --frames 2 --screenshot "$tmp/tiny.png"
check "unknown view" 2 "$app" --view nonsense --frames 1 --screenshot "$tmp/x.png"
grep -q "views: map, evf" "$tmp/err" || { echo "FAIL unknown view message"; cat "$tmp/err"; fail=1; }
check "unknown map" 2 "$app" --map atlantis --frames 1 --screenshot "$tmp/x.png"
grep -q "four-rooms" "$tmp/err" || { echo "FAIL unknown map message lists the maps"; cat "$tmp/err"; fail=1; }
check "broken map file" 2 "$app" --map-file "$data/ragged.map" --frames 1 --screenshot "$tmp/x.png"
check "both --map and --map-file" 2 "$app" --map four-rooms --map-file "$data/tiny.map"
[ ! -e "$tmp/x.png" ] || { echo "FAIL a refused run wrote a screenshot"; fail=1; }
check "--ui-scale 1.5" 0 "$app" --ui-scale 1.5 --frames 2 --screenshot "$tmp/big.png"
# without --screenshot, --frames N closes the window after N frames, as a user would: mid-training
# it must still exit at once and cleanly, and keep the window layout under $XDG_CONFIG_HOME
start=$(date +%s%N)
check "closing mid-training" 0 env XDG_CONFIG_HOME="$tmp/config" "$app" --map four-rooms-40 --learner eql --frames 3
ms=$(( ($(date +%s%N) - start) / 1000000 ))
echo "     closed after $ms ms"
[ -s "$tmp/config/taskalgebra/imgui.ini" ] || { echo "FAIL no imgui.ini under XDG_CONFIG_HOME"; fail=1; }
grep -q "\[Window\]\[Compose\]" "$tmp/config/taskalgebra/imgui.ini" || { echo "FAIL the layout was not saved"; fail=1; }
check "--no-wait captures while training" 0 "$app" --map four-rooms-40 --learner eql --speed 10000 --no-wait --frames 3 --screenshot "$tmp/live.png"
exit $fail
