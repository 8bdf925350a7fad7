#!/usr/bin/env bash
# The window draws finished work without input: the app runs its real event loop with no input at
# all, and once nothing computes and it has slept a second, what it last drew must equal what it
# draws after a mouse move (--check-idle). Trained EVFs, a law check, the game's network views
# and a temporal formula judged on a worker each publish while the window sleeps.
set -uo pipefail
app=$1
fail=0
run() {  # name, options...
  local name=$1
  shift
  if out=$("$app" "$@" --check-idle 2 2>&1); then
    echo "ok   $name"
  else
    echo "FAIL $name: $out"; fail=1
  fi
}
run "map: exact EVFs solved on a worker" --map four-rooms --view evf
run "map: the laws checked on a worker (xy-plane)" --map xy-plane --view laws
run "map: a temporal formula judged on a worker" --map office --expr "(coffee then office) & never plant" --view trajectories
run "game: the networks' values over the board" --game dsp --view evf
exit $fail
