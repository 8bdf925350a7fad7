#!/usr/bin/env bash
# The taskalgebra executable's command line: screenshots, and bad options refused clearly.
set -uo pipefail
app=$1
data=$2
assets=${TASKALGEBRA_ASSETS:-$(cd "$(dirname "$0")/.." && pwd)/assets}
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
check "--slip nan" 2 "$app" --slip nan --frames 1 --screenshot "$tmp/x.png"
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
# a saved layout with Compose off screen (from an older, broken save) is re-fitted at launch, and
# what is saved on closing fits the window
mkdir -p "$tmp/broken/taskalgebra"
printf '[Window][Compose]\nPos=0,2400\nSize=420,300\nCollapsed=0\n\n[Window][Base tasks]\nPos=900,100\nSize=420,300\nCollapsed=0\n' >"$tmp/broken/taskalgebra/imgui.ini"
check "a broken saved layout" 0 env XDG_CONFIG_HOME="$tmp/broken" "$app" --frames 4
python3 - "$tmp/broken/taskalgebra/imgui.ini" <<'PY' || fail=1
import re, sys
text = open(sys.argv[1]).read()
rects = {}
for name, x, y, w, h in re.findall(r"\[Window\]\[([^\]]+)\]\nPos=(-?\d+),(-?\d+)\nSize=(\d+),(\d+)", text):
    rects[name] = (int(x), int(y), int(x) + int(w), int(y) + int(h))
panels = ["Domain", "Base tasks", "Compose", "View"]
bad = [p for p in panels if p not in rects or rects[p][2] > 1600 or rects[p][3] > 1000 or rects[p][0] < 0]
for i, a in enumerate(panels):
    for b in panels[i + 1:]:
        if a in rects and b in rects:
            ra, rb = rects[a], rects[b]
            if min(ra[2], rb[2]) - max(ra[0], rb[0]) > 4 and min(ra[3], rb[3]) - max(ra[1], rb[1]) > 4:
                bad.append(a + " over " + b)
print("FAIL saved layout: " + ", ".join(bad) if bad else "ok   the saved layout fits the window")
sys.exit(1 if bad else 0)
PY
# the object game's own network files: one replaces its task's shipped network; refusals exit 2
check "--networks with --game" 0 "$app" --game discounted --networks "$assets/networks/discounted/Square.npz" --view evf --frames 2 --screenshot "$tmp/net.png"
check "--networks without --game" 2 "$app" --networks "$assets/networks/dsp/Blue.npz" --frames 1 --screenshot "$tmp/x.png"
grep -q "needs --game" "$tmp/err" || { echo "FAIL --networks without --game message"; cat "$tmp/err"; fail=1; }
check "--networks of another setting" 2 "$app" --game dsp --networks "$assets/networks/relaxed/Blue.npz" --frames 1 --screenshot "$tmp/x.png"
grep -q "relaxed setting, not dsp" "$tmp/err" || { echo "FAIL --networks setting message"; cat "$tmp/err"; fail=1; }
check "--networks not a network" 2 "$app" --game dsp --networks "$data/tiny.map" --frames 1 --screenshot "$tmp/x.png"
[ ! -e "$tmp/x.png" ] || { echo "FAIL a refused run wrote a screenshot"; fail=1; }
# a layout file that crashed Dear ImGui at every launch, and one too large to load in seconds:
# the app starts (the bad part left out, or the default layout), says so once and saves a good one
mkdir -p "$tmp/bad-layout/taskalgebra" "$tmp/huge-layout/taskalgebra"
printf '[Window][View]\nPos=0,0\nSize=800,600\n\n[Table][0x00000001,-100]\nColumn 0 Width=10\n' > "$tmp/bad-layout/taskalgebra/imgui.ini"
check "a layout file with a negative column count" 0 env XDG_CONFIG_HOME="$tmp/bad-layout" "$app" --frames 3
grep -q "had 1 entries the app does not write" "$tmp/err" || { echo "FAIL the bad layout is not reported"; cat "$tmp/err"; fail=1; }
grep -q -- "-100" "$tmp/bad-layout/taskalgebra/imgui.ini" && { echo "FAIL the bad layout was not saved again"; fail=1; }
python3 -c "
for i in range(30000): print('[Window][w%d]\nPos=1,1\nSize=9,9\n' % i)" > "$tmp/huge-layout/taskalgebra/imgui.ini"
check "a layout file of 30,000 sections" 0 timeout 60 env XDG_CONFIG_HOME="$tmp/huge-layout" "$app" --frames 3
grep -q "more than the limit of 262144" "$tmp/err" || { echo "FAIL the huge layout is not reported"; cat "$tmp/err"; fail=1; }
check "--no-wait captures while training" 0 "$app" --map four-rooms-40 --learner eql --speed 10000 --no-wait --frames 3 --screenshot "$tmp/live.png"
exit $fail
