#!/usr/bin/env bash
# Bad input from a careless or malicious user (issue "Hardening against hostile input"): each case
# must end quickly with exit 2 (or a normal result) and a message naming the problem, never a
# crash, a hang or a memory blow-up. Every command runs under a 4 GB memory limit and a time limit. Usage: hostile_input.sh CLI APP DATA_DIR
set -u
cli=$1
app=$2
data=$3/hostile
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# 4 GB of address space; a sanitizer build reserves terabytes of it for its shadow memory, so there
# its allocator bounds resident memory instead
memory_limit="ulimit -v 4000000"
if ! ( (ulimit -v 4000000; "$cli" parse T) >/dev/null 2>&1 ) 2>/dev/null; then
  memory_limit=":"
  export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=4000"
fi

# expect CODE SECONDS CMD...: exit code CODE within SECONDS; stdout in $out, stderr in $err
expect() {
  local want=$1 limit=$2; shift 2
  out=$( (eval "$memory_limit"; timeout "$limit" "$@") 2>"$tmp/err"); local got=$?
  err=$(cat "$tmp/err")
  [ "$got" = "$want" ] || fail "exit $got, expected $want: $*  (stderr: ${err:0:300})"
  case "$err" in *"std::"*|*"basic_filebuf"*|*"stoul"*|*"max_size()"*|*"Success"*) fail "internal text in the message: ${err:0:300}" ;; esac
}
contains() { case "$1" in *"$2"*) ;; *) fail "expected to find '$2' in: ${1:0:400}" ;; esac; }

# 1. a line of a form feed alone
expect 2 10 "$cli" verify --map-file "$data/formfeed.map"
contains "$err" "formfeed.map:"
# 2. nesting, long chains, and a model's meta task
deep=$(printf '(%.0s' $(seq 9000))T$(printf ')%.0s' $(seq 9000))
expect 2 10 "$cli" parse "$deep"
contains "$err" "nested too deeply at column 257"
chain=T$(printf '|L%.0s' $(seq 15000))
expect 0 10 "$cli" parse --map four-rooms "$chain"
expect 2 10 "$cli" parse "$(printf '!%.0s' $(seq 130000))T"
contains "$err" "expression too long"
expect 2 10 "$cli" compose --load "$data/meta-task-deep.npz" --expr A
contains "$err" "meta-task-deep.npz: its meta field 'task'"
contains "$err" "nested too deeply"
# 3. large figures draw (no ImGui abort)
expect 0 60 "$cli" render --map-file "$data/room100.map" --view evf --expr 1 --out "$tmp/room.png"
expect 0 60 "$cli" render --map-file "$data/goals380.map" --view evf --expr 1 --out "$tmp/goals.png"
# 4. NaN and infinity in floating-point options, in the CLI and the app
expect 2 10 "$cli" render --map four-rooms --view evf --expr T --scale nan --out "$tmp/x.png"
contains "$err" "--scale: a finite number is needed, got nan"
expect 2 10 "$cli" figures --scale inf --out "$tmp/figs"
expect 2 10 "$cli" dqn train --setting dsp --task Blue --lr nan --out "$tmp/x.npz"
expect 2 10 "$app" --ui-scale nan
contains "$err" "--ui-scale: a finite number is needed"
expect 2 10 "$app" --slip nan
# 5. a sample larger than 2^|G| checks every task once
expect 0 60 "$cli" verify --map-file "$data/goals11.map" --sample 2043
contains "$out" "all tasks: 2048"
# 6, 8. maps beyond the size limits are refused before any work
python3 -c "
n=500
print('goals all'); print('#'*n)
for i in range(n-2): print('#'+'.'*(n-2)+'#')
print('#'*n)" > "$tmp/room500.map"
expect 2 10 "$cli" verify --map-file "$tmp/room500.map"
contains "$err" "more than the limit of 20000"
python3 -c "
import string
n=60
print('goals all'); print('#'*n)
for i in range(n-2): print('#'+'.'*(n-2)+'#')
print('#'*n)" > "$tmp/goals-all60.map"
expect 2 10 "$cli" verify --map-file "$tmp/goals-all60.map"
contains "$err" "an EVF table would hold"
# 7. what is not a regular file
expect 2 5 "$cli" verify --map-file /dev/zero
contains "$err" "/dev/zero: is a device, not a regular file"
expect 2 5 "$cli" compose --load /dev/urandom --expr T
mkfifo "$tmp/fifo.map"
expect 2 5 "$cli" verify --map-file "$tmp/fifo.map"
contains "$err" "is a FIFO"
expect 2 5 "$cli" dqn q --load "$tmp/fifo.map" --state 1,1 --goal blue-circle
# 9. .npz members: a declared 4 GiB, an unused 1 GiB member, a repeated name, odd dtypes
expect 2 10 "$cli" compose --load "$data/member-declares-4gib.npz" --expr A
contains "$err" "more than the"
expect 0 10 "$cli" compose --load "$data/unused-member-1gib.npz" --expr A --json
expect 2 10 "$cli" compose --load "$data/duplicate-member.npz" --expr A
contains "$err" "appears twice"
for f in dtype-U-no-length dtype-U-huge; do
  expect 2 10 "$cli" compose --load "$data/$f.npz" --expr A
  contains "$err" "unsupported dtype"
done
# 10. reward constants that do not fit the map and class
for f in constants-positive-step constants-empty-over-full constants-diameter-huge constants-discounted-gamma1; do
  expect 2 10 "$cli" compose --load "$data/$f.npz" --expr A
  contains "$err" "$f.npz:"
done
# 12-15. outputs: empty, a directory, a read-only file, a missing folder
"$cli" learn --map four-rooms --task T --learner exact --out "$tmp/T.npz" >/dev/null || fail "learn"
expect 2 10 "$cli" learn --map four-rooms --task T --learner exact --out ""
contains "$err" "no output file name given"
expect 2 10 "$cli" learn --map four-rooms --task T --learner exact --out /
contains "$err" "is a directory"
cp "$tmp/T.npz" "$tmp/ro.npz" && chmod 444 "$tmp/ro.npz"
expect 2 10 "$cli" learn --map four-rooms --task T --learner exact --out "$tmp/ro.npz"
contains "$err" "is read-only"
expect 2 10 "$cli" learn --map four-rooms --task T --learner exact --out "$tmp/no/such/dir/T.npz"
contains "$err" "does not exist"
expect 2 10 "$cli" verify --map-file "$tmp"
contains "$err" "is a directory"
ls -a "$tmp" | grep -q '^\.T\.npz\.' && fail "a temporary file was left behind"
# 17. what a text editor can do to a map, and binary junk
expect 2 10 "$cli" verify --map-file "$data/tab-in-row.map"
contains "$err" "a grid row holds a tab"
expect 2 10 "$cli" verify --map-file "$data/cr-only.map"
contains "$err" "CR alone"
expect 0 10 "$cli" verify --map-file "$data/bom.map"
expect 2 10 "$cli" verify --map-file "$data/junk.map"
contains "$err" "is not text"
expect 2 10 "$cli" verify --map-file "$data/ansi-name.map"
contains "$err" "byte 0x1B"
expect 2 10 "$cli" parse "T & $(printf '\033')[31m"
contains "$err" "\\x1B"
# 18. an unknown task in a model's meta names the file and the field
expect 2 10 "$cli" compose --load "$data/meta-task-unknown.npz" --expr A
contains "$err" "meta-task-unknown.npz: its meta field 'task' ('Q')"
# 19. seeds and meta numbers that would wrap or convert with undefined behaviour
for s in -1 1e20 18446744073709551616; do
  expect 2 10 "$cli" learn --map four-rooms --task T --learner exact --seed "$s" --out "$tmp/s.npz"
done
for f in format-version-wraps format-version-1e300 samples-1e300; do
  expect 2 10 "$cli" compose --load "$data/$f.npz" --expr A
  contains "$err" "must be an integer"
done
expect 2 10 "$cli" compose --load "$tmp/T.npz" --expr T --learner ql
contains "$err" "--learner and --map apply to --all"

# 20. a network whose layers do not chain (it aborted with a double free in GCC builds): exit 2, the layer named
for cmd in "dqn q --load $data/network-layers-do-not-chain.npz --state 1,1 --goal blue-square" \
           "render --game dsp --load $data/network-layers-do-not-chain.npz --expr Blue --view policy --out $tmp/chain.png"; do
  expect 2 10 "$cli" $cmd
  contains "$err" "network-layers-do-not-chain.npz: meta 'architecture': layer 5 (linear linear1) does not take what the layer before gives"
done

# 21. more threads than the machine has (64 on 2 cores took minutes for 50 steps), starts without bound
expect 2 10 "$cli" dqn train --setting dsp --task Blue --steps 50 --threads 100000 --out "$tmp/t.npz"
contains "$err" "hardware threads"
expect 2 10 "$cli" render --game dsp --expr Blue --view trajectories $(for i in $(seq 65); do printf -- '--start 1,1 '; done) --out "$tmp/s.png"
contains "$err" "--start given 65 times: at most 64"

# 22. more network files than a set holds: counted before any is read
expect 2 10 "$cli" dqn eval --setting dsp --all --load $(for i in $(seq 33); do printf '%s ' "$data/network-layers-do-not-chain.npz"; done)
contains "$err" "33 network files given: a set holds at most 32"

# 23. meta JSON nested a million deep (a stack overflow in nlohmann's dump and copies): refused by depth
rewrite="python3 $(dirname "$0")/rewrite_meta.py"
blue=$(dirname "$0")/../assets/networks/dsp/Blue.npz
$rewrite "$blue" "$tmp/deep-goals.npz" 'json.dumps(m)[:-1] + ", \"goals\": " + "["*1000000 + "]"*1000000 + "}"'
expect 2 10 "$cli" dqn q --load "$tmp/deep-goals.npz" --state 1,1 --goal blue-square
contains "$err" "deep-goals.npz: the meta is nested more than 16 deep"
"$cli" learn --map four-rooms --task T --learner exact --out "$tmp/T.npz" >/dev/null
$rewrite "$tmp/T.npz" "$tmp/deep-model.npz" 'json.dumps(m)[:-1] + ", \"x\": " + "{\"a\":"*300000 + "1" + "}"*300000 + "}"'
expect 2 10 "$cli" compose --load "$tmp/deep-model.npz" --expr T
contains "$err" "nested more than 16 deep"

# 24. networks that cost minutes and gigabytes a picture: refused on load, with the numbers
$rewrite "$blue" "$tmp/wide.npz" 'dict(m, input=dict(m["input"], height=1024, width=1024), architecture=[{"name":"conv1","type":"conv2d","in":6,"out":32,"kernel":4,"stride":4,"padding":0}, {"type":"flatten"}])'
expect 2 10 "$cli" dqn q --load "$tmp/wide.npz" --state 1,1 --goal blue-square
contains "$err" "202 M multiply-adds a picture, more than the limit of 100 M"
$rewrite "$blue" "$tmp/big-input.npz" 'dict(m, input=dict(m["input"], height=1024, width=1024), architecture=[{"name":"conv1","type":"conv2d","in":6,"out":1,"kernel":1,"stride":1,"padding":0}, {"type":"flatten"}])'
expect 2 10 "$app" --game dsp --networks "$tmp/big-input.npz"
contains "$err" "63 MB of activations a picture, more than the limit of 16 MB"

# 25. a minibatch that cannot fit: refused before training, naming --batch and --net
expect 2 10 "$cli" dqn train --setting dsp --task Blue --net thesis --batch 4096 --out "$tmp/t.npz"
contains "$err" "--batch 4096 with --net thesis needs about 10.9 GB"

# 26. outputs checked before the work (training threw its result away at the end): a directory,
# a missing folder, a device, a name too long; empty names; --export and --screenshot add .png
# only to a name without an extension that names nothing yet
for out in "$tmp" "$tmp/no/such/T.npz" /dev/full "$tmp/$(printf 'n%.0s' $(seq 300)).npz" ""; do
  expect 2 5 "$cli" dqn train --setting dsp --task Blue --steps 100000 --out "$out"
done
contains "$err" "no output file name given"
expect 2 5 "$cli" render --map four-rooms --view evf --expr T --out ""
expect 2 5 "$cli" render --map four-rooms --view trajectories --expr T --gif ""
expect 2 5 "$cli" render --map four-rooms --view evf --expr T --out "$tmp/x.npz"
contains "$err" "not a .png file name"
for out in "" "$tmp" /dev/full "$tmp/x.npz" "$tmp/no/such/x.png"; do
  expect 2 5 "$app" --export "$out"
  expect 2 5 "$app" --screenshot "$out"
done
[ ! -e /dev/full.png ] && [ ! -e "$tmp.png" ] && [ ! -e "$tmp/x.npz.png" ] || fail "--export appended .png to a path that names something"

# 27. a network trained on an expression: refused at training, and in a set with the reason
expect 2 5 "$cli" dqn train --setting dsp --task "Blue | Square" --out "$tmp/bs.npz"
contains "$err" "a network of the expression 'Blue | Square' cannot be composed with others"
$rewrite "$blue" "$tmp/blue-or-square.npz" 'dict(m, task="Blue | Square")'
expect 2 10 "$cli" dqn eval --setting dsp --generated --load "$tmp/blue-or-square.npz" "$(dirname "$blue")/Purple.npz" "$(dirname "$blue")/SUP.npz"
contains "$err" "cannot be composed with others"

# 28. a long expression that parsed is saved as text that parses again (its printed form was twice as long)
expect 0 20 "$cli" learn --map four-rooms --task "T$(printf '|L%.0s' $(seq 30000))" --name TL --learner exact --out "$tmp/long.npz"
expect 0 20 "$cli" compose --load "$tmp/long.npz" --expr TL

# 29. messages that name the file and what it is: an EVF model given as a network, pictures the
# game does not draw, junk refused from its last 64 KiB (a gigabyte of it was read twice)
expect 2 10 "$cli" dqn q --load "$tmp/T.npz" --state 1,1 --goal blue-square
contains "$err" "T.npz: this is an EVF model of a gridworld map (from learn or the app's map), not a network of the object game"
$rewrite "$blue" "$tmp/three-channels.npz" 'dict(m, input=dict(m["input"], channels=3))'
expect 2 10 "$cli" dqn eval --setting dsp --expr Blue --load "$tmp/three-channels.npz" "$(dirname "$blue")/SUP.npz"
contains "$err" "three-channels.npz: meta 'input': a game network takes 6 x S x S pictures"
head -c 300000000 /dev/zero > "$tmp/zeros.npz"
expect 2 5 "$cli" compose --load "$tmp/zeros.npz" --expr T
contains "$err" "zeros.npz: not an .npz file (no ZIP directory; truncated?)"
rm -f "$tmp/zeros.npz"

# 30. a kernel variant this CPU cannot run, or a 100 KB name: refused with the choices, the name cut
expect 2 5 "$cli" bench --only dqn --kernels sse9
contains "$err" "no kernel variant 'sse9' runs here (this build and CPU: generic"
expect 2 5 "$cli" bench --only dqn --kernels "$(head -c 100000 /dev/zero | tr '\0' a)"
contains "$err" "aaaa...' runs here"

[ "$failures" = 0 ] && echo "hostile input: all cases pass"
exit $((failures > 0))
