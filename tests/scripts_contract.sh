#!/usr/bin/env bash
# scripts/run runs what scripts/build built: from $BUILD_DIR when it is set, else build/, the app
# with a display and the demo and figures without one. The build and the programs are stand-ins
# that record how they were called.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
mkdir -p "$tmp/tree/scripts"
cp "$root/scripts/run" "$tmp/tree/scripts/run"
printf '#!/usr/bin/env bash\necho "build ${BUILD_DIR:-default}" >> "%s/calls"\n' "$tmp" > "$tmp/tree/scripts/build"
stub() {  # a program at $1 that records its name and arguments
  mkdir -p "$(dirname "$1")"
  printf '#!/usr/bin/env bash\necho "%s $*" >> "%s/calls"\n' "$2" "$tmp" > "$1"
  chmod +x "$1"
}
chmod +x "$tmp/tree/scripts/build"
for dir in "$tmp/elsewhere" "$tmp/tree/build"; do
  stub "$dir/app/gui/taskalgebra" "app@$dir"
  stub "$dir/app/cli/taskalgebra-cli" "cli@$dir"
done
expect() {  # name, the calls file's expected text
  if [ "$(cat "$tmp/calls" 2>/dev/null)" = "$2" ]; then echo "ok   $1"; else echo "FAIL $1:"; cat "$tmp/calls"; fail=1; fi
  rm -f "$tmp/calls"
}
BUILD_DIR=$tmp/elsewhere DISPLAY=:0 "$tmp/tree/scripts/run" --map xy-plane
expect "BUILD_DIR with a display: its app" "build $tmp/elsewhere
app@$tmp/elsewhere --map xy-plane"
BUILD_DIR=$tmp/elsewhere DISPLAY= WAYLAND_DISPLAY= "$tmp/tree/scripts/run" --class discounted 2>/dev/null
expect "BUILD_DIR without a display: its CLI's demo and figures" "build $tmp/elsewhere
cli@$tmp/elsewhere demo --class discounted
cli@$tmp/elsewhere figures --out $tmp/tree/out/figures"
(unset BUILD_DIR; DISPLAY=:0 "$tmp/tree/scripts/run")
expect "no BUILD_DIR: build/" "build default
app@$tmp/tree/build "
exit $fail
