#!/usr/bin/env bash
# The command-line contract of taskalgebra-cli: exit codes, messages and JSON keys.
set -u
cli=$1
data=$2
assets=${TASKALGEBRA_ASSETS:-$(cd "$data/../.." && pwd)/assets}  # what the CLI loads by default
failures=0
pass() { :; }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect CODE CMD...: runs CMD, keeps stdout in $out and stderr in $err
expect() {
  local want=$1; shift
  out=$("$@" 2>/tmp/cli_contract_err.$$); local got=$?
  err=$(cat /tmp/cli_contract_err.$$)
  [ "$got" = "$want" ] || fail "exit $got, expected $want: $*  (stderr: $err)"
}
contains() { case "$1" in *"$2"*) ;; *) fail "expected to find '$2' in: $1" ;; esac; }
json_check() { python3 -c "import json,sys; d=json.loads(sys.argv[1]); $2" "$1" || fail "JSON check '$2' on: $1"; }

for sub in verify table parse bench demo experiment learn compose figures render game dqn temporal; do
  expect 0 "$cli" "$sub" --help
  contains "$out" "Usage"
done
expect 2 "$cli"
expect 2 "$cli" frobnicate

# verify: the exact contract
expect 0 "$cli" verify --map four-rooms --json
json_check "$out" "assert list(d)[:6]==['map','class','goals','tasks','max_abs_error','suboptimal_starts']; assert d['tasks']==16 and d['goals']==4 and d['suboptimal_starts']==0 and d['max_abs_error']<=1e-9 and d['class']=='dsp'"
expect 0 "$cli" verify --map four-rooms --class discounted --json
json_check "$out" "assert d['class']=='discounted' and d['tasks']==16"
expect 0 "$cli" verify --map-file "$data/tiny.map" --json
json_check "$out" "assert d['goals']==2 and d['tasks']==4 and d['generators_from']=='map'"
expect 0 "$cli" verify --map four-rooms
contains "$out" "PASS"
expect 2 "$cli" verify
contains "$err" "map"
expect 2 "$cli" verify --map four-rooms --map-file "$data/tiny.map"
expect 2 "$cli" verify --map five-rooms
contains "$err" "unknown map; shipped maps: four-rooms, four-rooms-40, office, xy-plane"
expect 2 "$cli" verify --map-file "$data/ragged.map"
contains "$err" "ragged.map:4:4: grid row has 3 cells, expected 5"
expect 2 "$cli" verify --map-file "$data/unknown-goal.map"
contains "$err" "unknown-goal.map:5:12: unknown goal 'z'"
expect 2 "$cli" verify --map-file /nonexistent.map
contains "$err" "cannot open"
expect 2 "$cli" verify --map four-rooms --class average

# temporal: one line per agent, the oracle first, then the automaton; refusals exit 2 with the reason
expect 0 "$cli" temporal --map office --class discounted --task "(coffee then office) & never plant" --json
json_check "$(echo "$out" | sed -n 1p)" "assert list(d)==['agent','starts','optimal_starts','success_starts','mean_return','optimal_mean_return','mean_return_gap','returns']; assert d['agent']=='oracle' and d['starts']==120 and d['optimal_starts']==120 and len(d['returns'])==120"
json_check "$(echo "$out" | sed -n 2p)" "assert d['agent']=='planner' and d['optimal_starts']==120"
json_check "$(echo "$out" | sed -n 3p)" "assert d['agent']=='skill-machine' and d['success_starts']==120"
json_check "$(echo "$out" | sed -n 4p)" "a=d['automaton']; assert a['states']==4 and len(a['accepting'])==1 and len(a['rejecting'])==1 and {'from','goal','to'}==set(a['transitions'][0]) and a['skills'][0]['expr']=='coffee'"
expect 0 "$cli" temporal automaton --game dsp --task "(Blue & Square then Circle) & never Beige" --json
json_check "$out" "a=d['automaton']; assert a['states']==4 and any(t['goal']=='blue-square' for t in a['transitions'])"
expect 2 "$cli" temporal --map office --task "never plant"
contains "$err" "satisfied before any event"
expect 2 "$cli" temporal --map office --task "F (coffee & !coffee)"
contains "$err" "no sequence of this domain's goals"
expect 2 "$cli" temporal --map office --task "coffee then tea"
contains "$err" "unknown task 'tea' at column 13"
expect 2 "$cli" temporal --map office --task "coffee until"
contains "$err" "column 13"
# deep alternations of always and not grow their progressions exponentially: refused within the bound
expect 2 "$cli" temporal automaton --game dsp --task "$(cat "$(dirname "$0")/fuzz/corpus/formula/alternation")"
contains "$err" "too large to build"
# the game: the shipped networks (or --exact) from the fixed layout's 58 starts, the same lines
expect 0 "$cli" dqn temporal --setting dsp --task "(Blue & Square then Circle) & never Beige" --json
json_check "$(echo "$out" | sed -n 1p)" "assert d['agent']=='oracle' and d['starts']==58 and d['optimal_starts']==58"
json_check "$(echo "$out" | sed -n 2p)" "assert d['agent']=='planner' and d['success_starts']>=58*0.99 and d['optimal_starts']>=58*0.95"
json_check "$(echo "$out" | sed -n 4p)" "a=d['automaton']; assert a['states']==4 and any(t['goal']=='blue-square' for t in a['transitions']) and a['skills'][0]['expr']"
expect 0 "$cli" dqn temporal --setting discounted --exact --agent planner --task "Purple then Beige then Blue" --json
json_check "$(echo "$out" | sed -n 2p)" "assert d['agent']=='planner' and d['optimal_starts']==58"
expect 0 "$cli" dqn temporal --setting relaxed --layouts 20 --agent planner --task "Purple then Beige then Blue" --json
json_check "$(echo "$out" | sed -n 1p)" "assert d['agent']=='oracle' and d['starts']==20 and len(d['returns'])==20"
json_check "$(echo "$out" | sed -n 2p)" "assert d['agent']=='planner' and d['success_starts']>=18"
expect 2 "$cli" dqn temporal --setting dsp --task "Blue then Red"
contains "$err" "unknown task 'Red' at column 11"
expect 2 "$cli" dqn temporal --setting dsp --exact --load x.npz --task "Blue then Square"
contains "$err" "give one"

# parse
expect 0 "$cli" parse "(T or L) and not (T ∧ L)"
[ "$out" = "(T | L) & !(T & L)" ] || fail "canonical form: $out"
expect 0 "$cli" parse --map four-rooms --unicode "T ^ L | 0"
[ "$out" = "T ⊻ L ∨ ⊥" ] || fail "unicode form: $out"
expect 2 "$cli" parse --map four-rooms "T & Q"
contains "$err" "unknown task 'Q' at column 5; known tasks: T, L"
expect 2 "$cli" parse "T & (L"
contains "$err" "column 7"

# table
expect 0 "$cli" table --map four-rooms --json
json_check "$out" "assert d['generators']==['T','L'] and len(d['tasks'])==16 and len(d['covers'])==32 and d['tasks'][1]['expression']=='T & L'"
expect 0 "$cli" table --map four-rooms --unicode
contains "$out" "T ⊻ L"
expect 0 "$cli" table --map four-rooms-40 --json
json_check "$out" "assert d['task_count_log2']==40 and d['tasks_listed']==False and len(d['goals'])==40"

# demo and bench
expect 0 "$cli" demo --class dsp
contains "$out" "16 of 16 composed tasks act optimally from every start."
expect 2 "$cli" demo --map four-rooms-40
expect 0 "$cli" bench --only solve-four-rooms --runs 1 --json
json_check "$out" "assert d['name']=='four_rooms_evf' and d['four_rooms_evf_ms']>0"

# experiments
expect 0 "$cli" experiment samples --runs 2 --json
json_check "$out" "assert d['eql_mean_samples_per_task']>d['ql_mean_samples_per_task']>d['model_mean_samples_per_task']>0 and len(d['eql_cumulative'])==16"
expect 2 "$cli" experiment nonsense
expect 0 "$cli" experiment forty-goals --runs 1 --json
json_check "$out" "assert d['all_converged'] and d['model_samples'] < d['stream_samples'] < d['boolean_cumulative_samples'] and len(d['boolean_curve'])==7 and len(d['disjunctive_curve'])==40 and d['boolean_curve'][-1]['solvable_tasks_log2']==40"
expect 0 "$cli" experiment relaxed --episodes 300 --json
json_check "$out" "
s = d['settings']; assert len(s) == 4 and all(len(x['tasks']) == 16 for x in s)
assert s[0]['failed_episodes'] == 0 and s[1]['tasks'][0]['failed_episodes'] == 300 and s[1]['tasks'][0]['optimal_mean_return'] is None
assert all(k in s[0]['tasks'][3] for k in ['median', 'q1', 'q3', 'whisker_low', 'whisker_high', 'failed_episodes'])
assert d['slip'][0]['worst_task_gap'] == 0 and len(d['slip']) == 7 and d['slip'][-1]['slip'] > 0.29"
expect 0 "$cli" experiment solvable --json
json_check "$out" "assert d['solvable'][2]['boolean_log10'] > 2.4 and [r['boolean'] for r in d['base_tasks_needed'] if r['goals']==40] == [] and d['base_tasks_needed'][-1]=={'goals':1024,'boolean':10,'disjunction':1024}"
expect 0 "$cli" bench --only eql --runs 1
json_check "$out" "assert d['eql_steps_per_sec']>0"
# the app's benchmarks run as taskalgebra-bench-app: same names and keys, and no GLFW or libGL here
expect 0 "$cli" bench --only frame --runs 3
json_check "$out" "assert d['name']=='frame' and d['frame_ms']>0 and d['frames']==3"
if ldd "$cli" | grep -Eq "libglfw|libGL\.so|libGLX"; then fail "taskalgebra-cli links GLFW or libGL"; fi

# learn, save, load, compose; numpy reads what we write and we read what numpy writes
tmp=$(mktemp -d)
py=/usr/bin/python3; [ -x "$py" ] || py=python3
expect 0 "$cli" learn --map four-rooms --task T --learner eql --seed 2 --out "$tmp/T.npz"
json_check "$out" "assert d['converged'] and d['max_abs_error']<=1e-5 and d['samples']>0"
expect 0 "$cli" learn --map four-rooms --task L --learner model --out "$tmp/L.npz"
expect 0 "$cli" compose --load "$tmp/T.npz" --load "$tmp/L.npz" --expr "T ^ L" --out "$tmp/X.npz" --json
json_check "$out" "assert d['optimal_starts']==104 and d['max_abs_error']<=1e-5"
# a temporal formula over saved models' names, from their own map and class
expect 0 "$cli" temporal --load "$tmp/T.npz" --load "$tmp/L.npz" --task "T then L" --agent planner --json
json_check "$(echo "$out" | sed -n 2p)" "assert d['agent']=='planner' and d['starts']==104 and d['optimal_starts']==104"
expect 2 "$cli" temporal --load "$tmp/T.npz" --map four-rooms --task "T then L"
contains "$err" "give no --map"
"$py" -c "
import numpy as np, json, sys
d = np.load('$tmp/T.npz', allow_pickle=False)
assert d['Q'].shape == (104, 4, 5) and d['Q'].dtype == np.float64, d['Q'].shape
assert d['cells'].shape == (104, 2) and d['goals'].tolist() == [[3, 3], [3, 9], [9, 3], [9, 9]]
assert d['walls'].shape == (13, 13) and d['walls'].dtype == np.bool_
m = json.loads(str(d['meta']))
assert m['task_name'] == 'T' and m['learner'] == 'eql' and m['class'] == 'dsp' and m['format_version'] == 1
np.savez_compressed('$tmp/Tc.npz', **{k: d[k] for k in d.files})
" || fail "numpy round trip"
expect 0 "$cli" compose --load "$tmp/Tc.npz" --load "$tmp/L.npz" --expr "T & !L" --json
json_check "$out" "assert d['optimal_starts']==104"
# models are matched by structure: the same map written otherwise (goals without letters, tasks
# by cell, another name, comments) composes; another map is refused with what differs
cat > "$tmp/same-rooms.map" <<'MAP'
; Four Rooms again, written by hand: no goal letters, the tasks by cell and in another order
name my-rooms
#############
#.....#.....#
#...........#
#..e..#..f..#
#.....#.....#
#.....#.....#
##.####.....#
#.....####.##
#.....#.....#
#..g..#..h..#
#...........#
#.....#.....#
#############
task Left = 3,3 9,3
task Top = 3,3 3,9
MAP
expect 0 "$cli" learn --map-file "$tmp/same-rooms.map" --task Left --learner exact --out "$tmp/Left.npz"
expect 0 "$cli" compose --load "$tmp/T.npz" --load "$tmp/Left.npz" --expr "T ^ Left" --json
json_check "$out" "assert d['optimal_starts']==104 and d['max_abs_error']<=1e-5"
expect 0 "$cli" learn --map four-rooms-40 --task B0 --learner exact --out "$tmp/B0.npz"
expect 2 "$cli" compose --load "$tmp/T.npz" --load "$tmp/B0.npz" --expr "T | B0"
contains "$err" "B0.npz: does not compose with"
contains "$err" "40 goals against 4"
expect 0 "$cli" learn --map four-rooms --class discounted --task L --learner exact --out "$tmp/Ld.npz"
expect 2 "$cli" compose --load "$tmp/T.npz" --load "$tmp/Ld.npz" --expr "T | L"
contains "$err" "another task class: discounted against dsp"
head -c 300 "$tmp/T.npz" > "$tmp/cut.npz"
expect 2 "$cli" compose --load "$tmp/cut.npz" --expr "T"
contains "$err" "cut.npz"
expect 2 "$cli" compose --load "$tmp/T.npz" --expr "T & Q"
contains "$err" "unknown task 'Q' at column 5; known tasks: T"
expect 2 "$cli" learn --map four-rooms --task "T & L" --learner eql --out "$tmp/bad.npz"
contains "$err" "--name"
expect 2 "$cli" learn --map four-rooms --task T --learner ql --out "$tmp/bad.npz"
[ -e "$tmp/bad.npz" ] && fail "a refused learn left a file"
expect 0 "$cli" compose --map four-rooms --learner model --seed 1 --all --json
json_check "$(echo "$out" | tail -1)" "assert d['totals']['tasks']==16 and d['totals']['all_optimal']==16"
[ "$(echo "$out" | wc -l)" = 17 ] || fail "compose --all prints 16 task lines and the totals"
json_check "$(echo "$out" | head -1)" "assert list(d)[:5]==['expr','starts','optimal_starts','mean_return','optimal_mean_return']"
expect 0 "$cli" compose --map four-rooms --learner ql --seed 1 --all --json
json_check "$(echo "$out" | tail -1)" "assert d['totals']['all_optimal']<16"
expect 2 "$cli" compose --map four-rooms --all
expect 0 "$cli" experiment compose --map four-rooms --class discounted --learner stream --seed 2 --all --json
json_check "$(echo "$out" | tail -1)" "assert d['totals']['all_optimal']==16 and d['totals']['class']=='discounted'"
expect 2 "$cli" experiment
rm -rf "$tmp"

# figures (headless, OSMesa)
tmp=$(mktemp -d)
expect 0 "$cli" figures --list
contains "$out" "evf-dsp"
expect 0 "$cli" figures --out "$tmp" --only four-rooms-layout policy
[ -s "$tmp/four-rooms-layout.png" ] && [ -s "$tmp/policy.png" ] || fail "figures did not write the PNGs"
[ "$(ls "$tmp" | wc -l)" = 2 ] || fail "figures --only wrote other files: $(ls "$tmp")"
expect 2 "$cli" figures --out "$tmp" --only nonsense
contains "$err" "unknown figure 'nonsense'"
expect 0 "$cli" render --map four-rooms --expr "T ^ L" --view evf --out "$tmp/x.png"
expect 0 "$cli" render --map four-rooms --expr "!T" --view policy --learner model --out "$tmp/y.png"
expect 0 "$cli" render --map xy-plane --expr "Left_dense & Down_dense" --view rewards --scale 2 --out "$tmp/z.png"
"$py" -c "
import struct,sys
for f, w in [('x', 760), ('y', 640), ('z', 1280)]:
    b = open('$tmp/' + f + '.png', 'rb').read(24)
    assert b[:8] == b'\x89PNG\r\n\x1a\n' and struct.unpack('>I', b[16:20])[0] == w, (f, b)
" || fail "render wrote bad PNGs"
expect 0 "$cli" render --map four-rooms --expr "T ^ L" --view trajectories --start 1,1 --start 11,11 --out "$tmp/t.png"
expect 0 "$cli" render --map four-rooms --expr "!T" --view actions --colormap ylorrd --out "$tmp/a.png"
[ -s "$tmp/t.png" ] && [ -s "$tmp/a.png" ] || fail "render trajectories/actions wrote nothing"
expect 2 "$cli" render --map four-rooms --expr T --view trajectories --start 0,0 --out "$tmp/bad.png"
contains "$err" "--start '0,0' is not a free cell"
expect 2 "$cli" render --map four-rooms --expr "T & Q" --view evf --out "$tmp/bad.png"
[ -e "$tmp/bad.png" ] && fail "a refused render left a file"
# the trajectories view animated (GIF89a, giflib), for a map and for the game
expect 0 "$cli" render --map four-rooms --expr "T ^ L" --view trajectories --gif "$tmp/t.gif"
expect 0 "$cli" render --game dsp --expr "Blue ^ Square" --view trajectories --start 8,8 --out "$tmp/g.png" --gif "$tmp/g.gif"
expect 0 "$cli" render --game discounted --expr "Blue | Square" --view evf --out "$tmp/ge.png"
expect 0 "$cli" render --game relaxed --expr "Blue" --view policy --seed 4 --out "$tmp/gr.png"
for f in t.gif g.gif; do [ "$(head -c 6 "$tmp/$f")" = GIF89a ] || fail "render --gif wrote no GIF89a ($f)"; done
[ -s "$tmp/g.png" ] && [ -s "$tmp/ge.png" ] && [ -s "$tmp/gr.png" ] || fail "render --game wrote nothing"
# a temporal formula: the planner's episodes beside the automaton, animated; the automaton alone
expect 0 "$cli" render --map office --expr "(coffee then office) & never plant" --view trajectories --start 1,1 --out "$tmp/tt.png" --gif "$tmp/tt.gif"
expect 0 "$cli" render --map office --expr "coffee then office" --view automaton --out "$tmp/ta.png"
[ -s "$tmp/tt.png" ] && [ -s "$tmp/ta.png" ] && [ "$(head -c 6 "$tmp/tt.gif")" = GIF89a ] || fail "render of a temporal formula wrote nothing"
expect 2 "$cli" render --map office --expr "coffee then office" --view evf --out "$tmp/bad.png"
contains "$err" "views are trajectories and automaton"
expect 2 "$cli" render --map office --expr "coffee & !plant" --view automaton --out "$tmp/bad.png"
contains "$err" "is a Boolean task"
expect 0 "$cli" render --game dsp --expr "(Blue & Square then Circle) & never Beige" --view trajectories --out "$tmp/gt.png" --gif "$tmp/gt.gif"
expect 0 "$cli" render --game relaxed --expr "Purple then Beige then Blue" --view automaton --out "$tmp/ga.png"
[ -s "$tmp/gt.png" ] && [ -s "$tmp/ga.png" ] && [ "$(head -c 6 "$tmp/gt.gif")" = GIF89a ] || fail "render --game of a temporal formula wrote nothing"
expect 2 "$cli" render --game dsp --expr "Blue then" --view trajectories --out "$tmp/bad.png"
contains "$err" "column 10"
expect 2 "$cli" render --map four-rooms --game dsp --expr T --view policy --out "$tmp/bad.png"
expect 2 "$cli" render --expr T --view policy --out "$tmp/bad.png"
expect 2 "$cli" render --map four-rooms --expr T --view policy --gif "$tmp/bad.gif"
expect 2 "$cli" render --map four-rooms --expr T --view trajectories
expect 2 "$cli" render --game dsp --expr T --view policy --out "$tmp/bad.png"
expect 2 "$cli" render --game dsp --expr Blue --view rewards --out "$tmp/bad.png"
expect 2 "$cli" render --game dsp --expr Blue --view trajectories --start 0,0 --gif "$tmp/bad.gif"
expect 2 "$cli" render --game dsp --expr Blue --view trajectories --load "$data/tiny.map" --gif "$tmp/bad.gif"
[ -e "$tmp/bad.png" ] || [ -e "$tmp/bad.gif" ] && fail "a refused render left a file"
rm -rf "$tmp"

rm -f /tmp/cli_contract_err.$$
# game observe: the network's picture as numpy's image layout; bad cells, objects and settings exit 2
tmp=$(mktemp -d)
expect 0 "$cli" game observe --state 3,4 --out "$tmp/obs.npy"
expect 0 "$cli" game observe --goal blue-circle --size 42 --out "$tmp/goal.npy"
expect 0 "$cli" game observe --setting relaxed --seed 4 --state 2,2 --out "$tmp/relaxed.npy"
"$py" -c "
import numpy as np
o, g, r = (np.load('$tmp/%s.npy' % n) for n in ('obs', 'goal', 'relaxed'))
assert o.shape == (84, 84, 3) and o.dtype == np.uint8 and g.shape == (42, 42, 3)
assert tuple(o[0, 0]) == (120, 120, 128)         # the outer wall
assert tuple(o[int(1.5 * 8.4), int(8.5 * 8.4)])[2] > 200  # the blue circle at (1, 8)
assert tuple(g[21, 21])[2] > 200 and tuple(g[1, 1]) == (24, 24, 28)  # blue fills the goal image
assert (r != o).any()                             # another layout
" || fail "game observe pictures"
expect 2 "$cli" game observe --state 0,0 --out "$tmp/x.npy"
contains "$err" "not a free cell"
expect 2 "$cli" game observe --goal red-square --out "$tmp/x.npy"
contains "$err" "blue-circle"
expect 2 "$cli" game observe --setting chess --state 3,4 --out "$tmp/x.npy"
expect 2 "$cli" game observe --out "$tmp/x.npy"
expect 2 "$cli" game observe --state 3,4 --goal blue-circle --out "$tmp/x.npy"
# dqn train: JSON progress and summary keys, the saved network's layout; bad tasks and options exit 2
expect 0 "$cli" dqn train --task Blue --steps 400 --report 200 --json --out "$tmp/blue.npz"
json_check "$(echo "$out" | head -1)" "assert list(d) == ['steps', 'seconds', 'optimal_fraction'] and d['steps'] == 200"
json_check "$(echo "$out" | tail -1)" "s = d['summary']; assert list(s) == ['steps', 'seconds', 'optimal_fraction', 'evf_error_median', 'hidden_active'] and s['steps'] == 400 and 0 < s['hidden_active'] <= 1"
"$py" -c "
import numpy as np, json
d = np.load('$tmp/blue.npz', allow_pickle=False)
m = json.loads(str(d['meta']))
assert m['learner'] == 'dqn' and m['task'] == 'Blue' and m['setting'] == 'dsp' and m['steps'] == 400
assert m['input'] == {'channels': 6, 'height': 40, 'width': 40, 'scale': 1 / 255}
assert m['architecture_name'] == 'compact' and [l['type'] for l in m['architecture']][:2] == ['conv2d', 'relu']
assert d['conv1.weight'].shape == (32, 6, 4, 4) and d['conv1.weight'].dtype == np.float32 and d['linear4.bias'].shape == (5,)
" || fail "dqn network file"
expect 2 "$cli" dqn train --task Red --out "$tmp/x.npz"
contains "$err" "known tasks: Blue, Purple, Beige, Square, Circle"
expect 2 "$cli" dqn train --task Blue --threads 0 --out "$tmp/x.npz"
expect 2 "$cli" dqn train --task Blue --gamma nan --out "$tmp/x.npz"
contains "$err" "finite"
expect 0 "$cli" dqn train --task Blue --setting relaxed --judge-layouts 20 --steps 300 --report 300 --json --out "$tmp/relaxed-blue.npz"
# --judge-layouts 20: the success rate is a count of 20 layouts, the summary's that of the last report
python3 -c "
import json, sys
first, s = json.loads(sys.argv[1]), json.loads(sys.argv[2])['summary']
assert s['steps'] == 300 and 0 <= s['optimal_fraction'] <= 1 and s['evf_error_median'] >= 0
f = s['optimal_fraction'] * 20
assert abs(f - round(f)) < 1e-9 and s['optimal_fraction'] == first['optimal_fraction'], (first, s)
" "$(echo "$out" | head -1)" "$(echo "$out" | tail -1)" || fail "relaxed dqn train's judge: 20 layouts, the summary as the last report"
expect 2 "$cli" dqn train --task Blue --setting relaxed --judge-layouts 0 --out "$tmp/x.npz"
# --preset relaxed: the flags the shipped relaxed Blue was trained with (its meta's command), the
# same weights bit for bit over 1,000 steps; for the other settings it is refused
shipped=$("$py" -c "
import json, re, numpy as np
c = json.loads(str(np.load('$assets/networks/relaxed/Blue.npz')['meta']))['command']
c = re.sub(r'--steps [0-9]+', '--steps 1000', c)
print(re.sub(r'--out [^ ]+', '--judge-layouts 20 --out $tmp/relaxed-shipped-flags.npz', c).replace('taskalgebra-cli ', '', 1))")
expect 0 "$cli" $shipped
expect 0 "$cli" dqn train --task Blue --setting relaxed --preset relaxed --lr-decay-steps 480000 --steps 1000 --judge-layouts 20 --out "$tmp/relaxed-preset.npz"
"$py" -c "
import numpy as np
a, b = np.load('$tmp/relaxed-shipped-flags.npz'), np.load('$tmp/relaxed-preset.npz')
names = [n for n in a.files if n != 'meta']
assert names and sorted(names) == sorted(n for n in b.files if n != 'meta')
assert all(a[n].tobytes() == b[n].tobytes() for n in names)
" || fail "--preset relaxed trains as the shipped relaxed Blue's flags"
expect 2 "$cli" dqn train --task Blue --setting dsp --preset relaxed --out "$tmp/x.npz"
contains "$err" "--preset relaxed is the relaxed game's recipe"
expect 0 "$cli" dqn train --task SUP --setting relaxed --judge-layouts 20 --steps 200 --report 200 --out "$tmp/relaxed-sup.npz"
expect 0 "$cli" dqn eval --setting relaxed --load "$tmp/relaxed-blue.npz" "$tmp/relaxed-sup.npz" --expr 'Blue | !Blue' --layouts 20 --json
json_check "$(echo "$out" | head -1)" "assert list(d) == ['task', 'objects', 'optimal_fraction', 'mean_return_gap', 'success_rate', 'layouts'] and d['layouts'] == 20 and len(d['objects']) == 6"
json_check "$(echo "$out" | tail -1)" "t = d['totals']; assert t['tasks'] == 1 and 0 <= t['success_rate'] <= 1"
# trained on its goal buffer only (--goals seen): the goals it never reached read as the constant
# r̄_MIN = r / (1 - γ); under rewards where that value is unknown the set is refused
expect 0 "$cli" dqn train --task Blue --setting relaxed --judge-layouts 20 --goals seen --n-step 3 --steps 300 --report 300 --out "$tmp/relaxed-blue-seen.npz"
"$py" -c "
import json, numpy as np
m = json.loads(str(np.load('$tmp/relaxed-blue-seen.npz')['meta']))
assert set(m['goals']) <= {'blue-square', 'blue-circle'}, m['goals']
assert '--n-step 3' in m['command'] and '--judge-layouts 20' in m['command'], m['command']
" || fail "relaxed network's goals"
expect 0 "$cli" dqn eval --setting relaxed --load "$tmp/relaxed-blue-seen.npz" "$tmp/relaxed-sup.npz" --expr 'Blue' --layouts 20 --json
expect 0 "$cli" dqn train --task Blue --setting relaxed --judge-layouts 20 --goals seen --gamma 0.9 --steps 300 --report 300 --out "$tmp/relaxed-blue-other.npz"
expect 0 "$cli" dqn train --task SUP --setting relaxed --judge-layouts 20 --gamma 0.9 --steps 200 --report 200 --out "$tmp/relaxed-sup-other.npz"
expect 2 "$cli" dqn eval --setting relaxed --load "$tmp/relaxed-blue-other.npz" "$tmp/relaxed-sup-other.npz" --expr 'Blue' --layouts 20
contains "$err" "was not trained on the goal"
expect 2 "$cli" dqn eval --setting relaxed --load "$tmp/blue.npz" "$tmp/relaxed-sup.npz" --expr Blue
contains "$err" "not relaxed"
expect 0 "$cli" dqn eval --setting relaxed --expr 'Blue | Purple' --layouts 20 --json
json_check "$(echo "$out" | tail -1)" "t = d['totals']; assert t['tasks'] == 1 and 0 <= t['success_rate'] <= 1"
# --exact: the oracle's EVFs of the networks' tasks composed instead (the relaxed game's ceiling);
# a learned task's own exact values play it optimally
expect 0 "$cli" dqn eval --setting relaxed --exact --expr Blue --layouts 20 --json
json_check "$(echo "$out" | tail -1)" "t = d['totals']; assert t['values'] == 'exact' and t['optimal_fraction'] == 1 and t['success_rate'] == 1"
expect 2 "$cli" dqn eval --setting dsp --exact --expr Blue
contains "$err" "--exact is for --setting relaxed"
expect 0 "$cli" dqn eval --expr 'Blue & Square' --json
json_check "$(echo "$out" | tail -1)" "t = d['totals']; assert t['tasks'] == 1 and t['optimal_fraction'] > 0.9"
# dqn eval and dqn q: composed networks' JSON lines and totals; what the networks cannot make exits 2
expect 0 "$cli" dqn train --task SUP --steps 300 --report 300 --json --out "$tmp/sup.npz"
"$py" -c "
import numpy as np, json
m = json.loads(str(np.load('$tmp/sup.npz')['meta']))
assert m['task'] == '1' and m['values'] == {'gamma': 0.95, 'wrong_goal_reward': -2.0}, m
assert m['command'].startswith('taskalgebra-cli dqn train --setting dsp --task SUP') and m['command'].endswith('--out sup.npz'), m['command']
" || fail "dqn network meta: values and command"
expect 0 "$cli" dqn eval --load "$tmp/blue.npz" "$tmp/sup.npz" --expr '!Blue' --json
json_check "$(echo "$out" | head -1)" "assert list(d) == ['task', 'objects', 'optimal_fraction', 'mean_return_gap', 'success_rate', 'evf_error_max'] and d['task'] == '!Blue' and len(d['objects']) == 4"
json_check "$(echo "$out" | tail -1)" "t = d['totals']; assert list(t) == ['tasks', 'optimal_fraction', 'mean_return_gap', 'success_rate'] and t['tasks'] == 1"
expect 2 "$cli" dqn eval --load "$tmp/blue.npz" "$tmp/sup.npz" --all
contains "$err" "Purple cannot be composed from the networks of Blue"
expect 2 "$cli" dqn eval --load "$tmp/blue.npz" --expr Blue
contains "$err" "no SUP network"
expect 2 "$cli" dqn eval --load "$tmp/blue.npz" "$tmp/sup.npz"
expect 2 "$cli" dqn eval --load "$tmp/missing.npz" "$tmp/sup.npz" --expr Blue
contains "$err" "no such file"
expect 0 "$cli" dqn q --load "$tmp/blue.npz" --state 3,4 --goal blue-circle --json
json_check "$out" "assert list(d) == ['q'] and len(d['q']) == 5"
expect 2 "$cli" dqn q --load "$tmp/blue.npz" --state 0,0 --goal blue-circle
expect 2 "$cli" dqn q --load "$tmp/blue.npz" --state 3,4 --goal red-circle
rm -rf "$tmp"

[ "$failures" = 0 ] && echo "cli contract: all checks passed"
exit $((failures > 0))
