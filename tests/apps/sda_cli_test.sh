#!/usr/bin/env bash
# Tests the `sda` command line: exit codes and messages of `sda scene check` and of bad usage.
set -uo pipefail
sda="$1"
root="$2"
failures=0
expect() {  # expect NAME EXIT_CODE PATTERN -- COMMAND...
  local name="$1" code="$2" pattern="$3"
  shift 4
  local out
  out="$("$@" 2>&1)"
  local got=$?
  if [ "$got" -ne "$code" ] || ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL $name: exit $got (want $code), output:"
    echo "$out" | sed 's/^/    /'
    failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}
expect valid-scene 0 "^OK$" -- "$sda" scene check "$root/scenes/examples/three_cartons.yaml"
expect summary-lists-objects 0 "middle +box 0.400 x 0.300 x 0.300 +3.000" -- "$sda" scene check "$root/scenes/examples/three_cartons.yaml"
expect bad-scene-key 1 "bad_scene.yaml:7: objects\[1\].mas: unknown key" -- "$sda" scene check "$root/tests/data/bad_scene.yaml"
expect bad-scene-mass 1 "objects\[0\].mass: must be in \[0.001, 10000\] kg \(got -1\)" -- "$sda" scene check "$root/tests/data/bad_scene.yaml"
expect bad-scene-count 1 "3 problem\(s\); scene not usable" -- "$sda" scene check "$root/tests/data/bad_scene.yaml"
expect missing-file 1 "nope.yaml: cannot be read" -- "$sda" scene check "$root/nope.yaml"
# The wrappers the README types: each runs its own program from this build.
wrapper_build="$(cd "$(dirname "$sda")/../.." && pwd)"
expect wrapper-sda 0 "validate scene files" -- env SDA_BUILD_DIR="$wrapper_build" "$root/scripts/sda" scene --help
expect wrapper-coordinator 0 "^sda-coordinator" -- env SDA_BUILD_DIR="$wrapper_build" "$root/scripts/sda-coordinator" --help
expect wrapper-worker 0 "^sda-worker" -- env SDA_BUILD_DIR="$wrapper_build" "$root/scripts/sda-worker" --help
expect no-command 2 "usage: sda COMMAND" -- "$sda"
expect unknown-command 2 "unknown command 'fly'" -- "$sda" fly
expect unknown-flag 2 "unrecognised option|unrecognized option" -- "$sda" scene check --frobnicate x.yaml
expect help 0 "validate scene files" -- "$sda" scene --help
expect predict-top-accepted 0 "verdict +accepted" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active top
# Taking the bottom carton drops the two on it: priced as sda plan prices a fall (finite drops,
# the removal goes on), or the paper's failure with --drops infinite.
expect predict-json 1 '"status": "out_of_workspace"' -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active bottom --drops infinite --json
expect predict-finite-drops 1 "^  dropped +'top', a fall of 0\.6[0-9] m out of the workspace: costs " -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active bottom
expect predict-finite-drops-json 1 '"object": "middle",' -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active bottom --json
expect predict-bad-drops 2 "--drops must be finite or infinite, not 'some'" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active bottom --drops some
# The JSON is valid whatever the scene's name holds (a quote, a backslash).
quoted="$(mktemp -d)"
sed 's/^name: three-cartons$/name: "three \\"quoted\\" cartons \\\\ here"/' "$root/scenes/examples/three_cartons.yaml" > "$quoted/q.yaml"
expect predict-json-escaped 0 "three \"quoted\" cartons \\\\ here" -- bash -c "'$sda' predict '$quoted/q.yaml' --active top --json | python3 -c 'import json, sys; print(json.load(sys.stdin)[\"scene\"])'"
rm -rf "$quoted"
expect predict-unknown-object 2 "the scene has no object 'lid'" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active lid
expect predict-bad-cost 2 "unknown cost 'volume'" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active top --cost volume
# The back row reached through the front: the paddle is blocked on its way in, before the grasp.
expect predict-stopped-timeline 1 "^  timeline +stopped at 0\.[0-9]+ s, before the grasp planned at 3\.[0-9]+ s$" -- "$sda" predict "$root/scenes/benchmark/block12.yaml" --active back1_bottom --engine mujoco
expect predict-mujoco 0 "verdict +accepted" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active top --engine mujoco
expect predict-bad-engine 2 "--engine must be simbody or mujoco, not 'bullet'" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active top --engine bullet
# With samples: the same removal from noisy copies, each settled (three cartons on a floor rest
# whatever 2 mm and 1° do to them, and the top one's removal disturbs neither of the others).
expect predict-samples 0 "spread +ok in 4 of 4; weighted_swept_volume min 1, median 1, max 1; an event in 0 of 4" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active top --engine mujoco --samples 4 --pose-noise 0.002,1 --seed 3
expect predict-samples-json 0 '"samples": \[' -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active top --engine mujoco --samples 2 --pose-noise 0.002,1 --json
expect predict-samples-no-noise 2 "--samples 3 needs a --pose-noise above 0,0" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active top --samples 3
expect predict-fixed-step-too-small 2 "fixed_step_s 1e-07 takes more steps a second than max_step_rate_per_s 10000 allows" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active top --set fixed_step_s=1e-7
expect compare-engines 0 "agree on 6 of 6 removals" -- "$sda" compare-engines "$root/scenes/benchmark/container6.yaml"
expect compare-engines-needs-scene 2 "expected one or more SCENE files" -- "$sda" compare-engines
keydir="$(mktemp -d)"
expect keygen 0 "farm key written to .*farm.key \(mode 600\)" -- "$sda" farm keygen -o "$keydir/farm.key"
expect keygen-mode 0 "^600$" -- stat -c %a "$keydir/farm.key"
expect keygen-no-overwrite 2 "exists; --force replaces it" -- "$sda" farm keygen -o "$keydir/farm.key"
expect keygen-force 0 "farm key written" -- "$sda" farm keygen -o "$keydir/farm.key" --force
expect keygen-needs-output 2 "expected -o FILE" -- "$sda" farm keygen
echo "server_public short" > "$keydir/bad.key"
chmod 644 "$keydir/bad.key"
expect key-open-to-others 2 "readable or writable by others \(mode 644\).*chmod 600" -- "$sda" replay "$keydir/none.lcmlog" --farm-key "$keydir/bad.key"
expect key-flag-empty 2 "--farm-key is empty" -- "$sda" replay "$keydir/none.lcmlog" --farm-key ""
expect key-variable-empty 2 "SDA_FARM_KEY is set but empty" -- env SDA_FARM_KEY= "$sda" replay "$keydir/none.lcmlog"
chmod 600 "$keydir/bad.key"
expect replay-bad-key 2 "bad.key:1: server_public must be a 40-character Z85 CURVE key" -- "$sda" replay "$keydir/none.lcmlog" --farm-key "$keydir/bad.key"
rm -rf "$keydir"
report="$(mktemp)"
expect plan-three-cartons 0 "best sequence top → middle → bottom" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --workers 2 --report "$report"
expect plan-report-json 0 '"order": \[' -- cat "$report"
expect plan-report-versions 0 '"simbody": "3.7' -- cat "$report"
expect plan-report-engine 0 '"engine": "simbody"' -- cat "$report"
both="$(mktemp)"
both_out="$(mktemp)"
"$sda" plan "$root/scenes/examples/three_cartons.yaml" --workers 2 --engine both --report "$both" > "$both_out" 2>&1
expect plan-both-engines 0 "engines: simbody and mujoco disagreed on [0-9]+ of [1-9][0-9]* removals" -- cat "$both_out"
expect plan-both-report 0 '"engine": "both"' -- cat "$both"
# The summary's counts are the report's: removals simulated on both, and those they disagreed on.
both_counts=$(node -e 'const e = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).engines;
  console.log("disagreed on " + e.disagreed + " of " + e.simulated + " removals")' "$both" 2>/dev/null)
expect plan-both-counts-agree 0 "engines: simbody and mujoco ${both_counts:-no report}" -- cat "$both_out"
rm -f "$both_out"
expect plan-both-report-engines 0 '"disagreed": [0-9]+' -- cat "$both"
expect plan-both-mujoco-settings 0 '"mujoco_timestep_s": 0.001' -- cat "$both"
expect report-schema-both 0 "valid plan report, version 1" -- "$root/scripts/check-report" "$both"
rm -f "$both"
expect plan-bad-engine 2 "--engine must be simbody, mujoco or both, not 'bullet'" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --engine bullet
expect plan-bad-search 2 "--search must be best or paper" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --search greedy
expect plan-bad-speculation 2 "--speculation must be bound or visit, not 'deep'" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --speculation deep
expect plan-bad-workers 2 "workers must be at least 1" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --workers 0
expect plan-report-optimal 0 '"status": "optimal"' -- cat "$report"
expect report-schema-optimal 0 "valid plan report, version 1" -- "$root/scripts/check-report" "$report"
expect plan-bad-gap 2 "--gap must be in \[0, 1\)" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --gap 2
expect plan-bad-time-limit 2 "--time-limit must be a number of seconds" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --time-limit -1
# Stopped searches still write their report, say why, and exit 3.
expect plan-time-limit 3 "search stopped \(time_limit\)" -- "$sda" plan "$root/scenes/benchmark/container4.yaml" --workers 2 --time-limit 0.001 --report "$report"
expect plan-time-limit-report 0 '"status": "time_limit"' -- cat "$report"
expect report-schema-stopped 0 "valid plan report, version 1" -- "$root/scripts/check-report" "$report"
rm -f "$report"
"$sda" plan "$root/scenes/benchmark/container6.yaml" --workers 2 --report "$report" > "$report.out" 2>&1 &
plan=$!
# Once "planning" is printed the handler is in place (it is installed before the settle), and
# a signal at any moment after stops the search at its next check.
for _ in $(seq 1 600); do grep -q "^planning" "$report.out" 2>/dev/null && break; sleep 0.05; done
grep -q "^planning" "$report.out" || echo "sda plan did not start planning within 30 s"
kill -INT "$plan"
wait "$plan"
code=$?
if [ "$code" -eq 3 ] && grep -q "search stopped (interrupted)" "$report.out" && grep -q '"status": "interrupted"' "$report"; then
  echo "ok   plan-interrupted"
else
  echo "FAIL plan-interrupted: exit $code (want 3), output:"
  sed 's/^/    /' "$report.out"
  failures=$((failures + 1))
fi
rm -f "$report" "$report.out"
# Generated piles, policies, closed-loop execution and the benchmark (docs/benchmark.md).
gen="$(mktemp -d)"
expect generate 0 "container-4-seed3, 4 objects, [0-9]+ leaning, [0-9]+ tipped, [0-9]+ stacked" -- "$sda" scene generate --objects 4 --seed 3 -o "$gen/a.yaml"
"$sda" scene generate --objects 4 --seed 3 -o "$gen/b.yaml" >/dev/null 2>&1
expect generate-repeats 0 "" -- cmp "$gen/a.yaml" "$gen/b.yaml"
expect generate-loads 0 "^OK$" -- "$sda" scene check "$gen/a.yaml"
# A scene remembers the engine it was settled with, and every command defaults to it and says
# so: a newcomer's sequence, as typed.
expect generate-says-engine 0 "^settled_with: mujoco$" -- cat "$gen/a.yaml"
expect generate-deepest-overlap 0 "^  deepest overlap 0\.[0-9]+ mm: '" -- "$sda" scene generate --objects 4 --seed 3 -o "$gen/a2.yaml"
# Simbody's point contact settles a pile with edges a millimetre or less into each other, where
# its own contact sank tens of millimetres; not every pile (docs/physics-validation.md: 3 of 8 of
# 8 cartons are refused, a carton over 2 mm deep): seed 1's of 4 is written, seed 3's is not.
expect generate-simbody-points 0 "^  deepest overlap [01]\.[0-9]+ mm" -- "$sda" scene generate --objects 4 --seed 1 --engine simbody -o "$gen/p.yaml"
expect generate-bad-set 2 "--set point_contct=1: no simulation setting is named 'point_contct'" -- "$sda" scene generate --objects 4 --set point_contct=1 -o "$gen/x.yaml"
# A mesh scene settled into another folder names its mesh from there.
mkdir -p "$gen/meshed" "$gen/settled"
cp "$root/tests/data/corner_cube.obj" "$gen/meshed/"
cat > "$gen/meshed/cube.yaml" <<'YAML'
name: one-cube
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: cube, mesh: {file: corner_cube.obj, scale: 2}, mass: 1, pose: {xyz: [0, 0, 0.001]}}
YAML
expect settle-mesh-elsewhere 0 "1 objects at rest" -- "$sda" scene settle "$gen/meshed/cube.yaml" -o "$gen/settled/cube.yaml"
expect settle-mesh-elsewhere-loads 0 "^objects: 1$" -- "$sda" scene check "$gen/settled/cube.yaml"
# A scene settled under a setting says so, and every command then simulates it under that setting.
expect settle-set 0 "3 objects at rest" -- "$sda" scene settle "$root/scenes/examples/three_cartons.yaml" -o "$gen/tc.yaml" --engine simbody --set point_contact=0
expect settle-set-recorded 0 "^settled_settings: \{point_contact: 0\}" -- cat "$gen/tc.yaml"
expect plan-scene-settings 0 "^simulation: point_contact=0, the settings .*tc.yaml was settled with" -- "$sda" plan "$gen/tc.yaml" --policy top-first --report "$gen/tc.json"
expect plan-scene-settings-reported 0 '"point_contact": 0' -- cat "$gen/tc.json"
expect plan-set-unknown 2 "--set point_contct=1: no simulation setting is named 'point_contct'" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --set point_contct=1
sed 's/point_contact: 0/point_contct: 0/' "$gen/tc.yaml" > "$gen/tc-typo.yaml"
expect scene-setting-unknown 2 "tc-typo.yaml: settled_settings.point_contct: no simulation setting is named" -- "$sda" plan "$gen/tc-typo.yaml"
expect coordinator-set-refused 2 "--set runs in one process only" -- "$(dirname "$sda")/../sda-coordinator/sda-coordinator" "$root/scenes/examples/three_cartons.yaml" --set point_contact=1 --lcm-url memq://
"$sda" scene generate --kind container --objects 6 --seed 11 -o "$gen/g.yaml" >/dev/null 2>&1
expect newcomer-execute 0 "^engine: mujoco, the one .*g.yaml was settled with" -- "$sda" execute "$gen/g.yaml" --policy top-first
# Since point contact, Simbody holds the MuJoCo pile where it lies (it used to creep): asked for
# Simbody, the plan checks that it rests there first, and goes on.
expect newcomer-plan-other-engine 0 "^top-first sequence " -- "$sda" plan "$gen/g.yaml" --engine simbody --policy top-first
# One that does not rest in the engine asked for gets both engines named: a box in the air,
# whose file says it was settled in MuJoCo.
cat > "$gen/floating.yaml" <<'YAML'
name: floating
settled_with: mujoco
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: box, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.5]}}
  - {name: other, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0.5, 0, 0.1]}}
YAML
expect newcomer-plan-does-not-rest 2 "floating.yaml was settled with mujoco and does not come to rest in simbody: .*--engine mujoco" -- "$sda" plan "$gen/floating.yaml" --engine simbody
# A pile that no order empties when a fall is infinite (measured: cartons 3–5 blocked past 250 N,
# or one falls out, whatever comes first): the plan says how much can be taken out, and why each
# object left cannot be.
"$sda" scene generate --objects 5 --seed 5 -o "$gen/stuck.yaml" >/dev/null 2>&1
stuck_out="$(mktemp)"
"$sda" plan "$gen/stuck.yaml" --engine mujoco --drops infinite --report "$gen/stuck.json" > "$stuck_out" 2>&1
echo "exit $?" >> "$stuck_out"
expect partial-plan 0 "the most that can be taken out .*: [1-4] of 5, cost" -- cat "$stuck_out"
expect partial-left 0 "^  carton[0-9]  (gripper_blocked|out_of_workspace|active_moved|planning_failure)" -- cat "$stuck_out"
expect partial-exit 0 "^exit 1$" -- cat "$stuck_out"
expect partial-report 0 '"left": \[' -- cat "$gen/stuck.json"
rm -f "$stuck_out"
# With finite drops (the default) the same pile has orders: one that lets a carton fall out of
# the door ranks, priced by its fall, and the report names it.
expect drops-rank 0 "^  [0-9]\. carton[0-9] .*; carton[0-9] fell out \([0-9.]+ m, drop cost [0-9.]+\)" -- "$sda" plan "$gen/stuck.yaml" --engine mujoco --report "$gen/dropped.json"
expect drops-report 0 '"dropped": \[' -- cat "$gen/dropped.json"
expect drops-setting 0 '"drops": "finite"' -- cat "$gen/dropped.json"
# The virtual farm: the same plan as on real threads, its time virtual (docs/scaling.md).
expect virtual-farm 0 "^virtual farm: 64 workers, [0-9.]+ virtual s in [0-9.]+ real s, lanes [0-9.]+ busy" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --engine mujoco --virtual-workers 64 --virtual-job-time 1
expect virtual-farm-order 0 "^best sequence top → middle → bottom" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --engine mujoco --virtual-workers 2
# Predicted children (docs/scaling.md#predicted-children): on a farm of 64 the three cartons are
# still planned top first, and the report records the setting.
expect predict-children 0 "^best sequence top → middle → bottom" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --engine mujoco --predict-children --virtual-workers 64 --report "$gen/predicted.json"
expect predict-children-report 0 '"predict_children": true' -- cat "$gen/predicted.json"
expect virtual-farm-bad 2 "--virtual-workers must be in 1..1000000" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --virtual-workers -3
expect virtual-farm-not-in-experiment 2 "--virtual-workers runs in sda plan, execute and benchmark, not yet in sda experiment" -- "$sda" experiment "$root/scenes/examples/three_cartons.yaml" --virtual-workers 4
# In the closed loop each decision's time limit is in virtual seconds, and the report says so.
expect virtual-farm-execute 0 "^emptied" -- "$sda" execute "$root/scenes/examples/three_cartons.yaml" --engine mujoco --virtual-workers 8 --time-limit 2 --report "$gen/virtual-execute.json"
expect virtual-farm-execute-report 0 '"virtual_workers": "8"' -- cat "$gen/virtual-execute.json"
expect drops-bad 2 "--drops must be finite or infinite, not 'some'" -- "$sda" plan "$gen/stuck.yaml" --drops some
expect generate-shelf 0 "shelf-3-seed1, 3 objects" -- "$sda" scene generate --kind shelf --objects 3 --seed 1 --mix cans -o "$gen/s.yaml"
expect generate-bad-kind 2 "--kind must be container or shelf, not 'pallet'" -- "$sda" scene generate --kind pallet -o "$gen/x.yaml"
expect generate-bad-mix 2 "--mix: unknown kind 'bottles'" -- "$sda" scene generate --mix cans,bottles -o "$gen/x.yaml"
expect generate-bad-count 2 "--objects must be in 1..40" -- "$sda" scene generate --objects 0 -o "$gen/x.yaml"
expect generate-needs-output 2 "expected -o FILE" -- "$sda" scene generate --objects 3
expect generate-wrote-nothing 1 "" -- test -e "$gen/x.yaml"
expect settle 0 "3 objects at rest" -- "$sda" scene settle "$root/scenes/examples/three_cartons.yaml" -o "$gen/settled.yaml"
# The scene as MuJoCo reads it (MuJoCo's own loader is in tests/worker/mujoco/mjcf_model_test.cc).
expect export-mjcf 0 "three-cartons, 3 objects, 2 environment parts, as MJCF" -- "$sda" scene export "$root/scenes/examples/three_cartons.yaml" --mjcf -o "$gen/three.xml"
expect export-mjcf-names 0 "<body name=\"object1\".*<!-- middle -->" -- cat "$gen/three.xml"
expect export-needs-format 2 "name the format: --mjcf" -- "$sda" scene export "$root/scenes/examples/three_cartons.yaml" -o "$gen/none.xml"
expect export-needs-output 2 "expected -o OUT" -- "$sda" scene export "$root/scenes/examples/three_cartons.yaml" --mjcf
expect export-wrote-nothing 1 "" -- test -e "$gen/none.xml"
expect import-urdf 0 "container, 3 objects, 2 environment parts, from .*container.urdf" -- "$sda" scene import "$root/tests/data/import/container.urdf" -o "$gen/container.yaml"
expect import-urdf-checks 0 "^OK$" -- "$sda" scene check "$gen/container.yaml"
expect import-sdf 0 "shelf_world, 3 objects, 2 environment parts" -- "$sda" scene import "$root/tests/data/import/shelf_world.sdf" -o "$gen/shelf.yaml" --access +y
expect import-sdf-access 0 "access: \{direction: \[0, 1, 0\]\}" -- cat "$gen/shelf.yaml"
expect import-unmappable 1 "unmappable.sdf:6: .*gravity 0 0 -1.62" -- "$sda" scene import "$root/tests/data/import/unmappable.sdf" -o "$gen/unmappable.yaml"
expect import-unmappable-count 1 "^6 problem\\(s\\); nothing written$" -- "$sda" scene import "$root/tests/data/import/unmappable.sdf" -o "$gen/unmappable.yaml"
expect import-wrote-nothing 1 "" -- test -e "$gen/unmappable.yaml"
expect import-bad-access 2 "--access must be an axis" -- "$sda" scene import "$root/tests/data/import/container.urdf" -o "$gen/c2.yaml" --access up
expect plan-policy-greedy 0 "greedy sequence top → middle → bottom" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --policy greedy --engine mujoco
expect plan-policy-top-first 0 "top-first sequence top → middle → bottom" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --policy top-first --engine mujoco
expect plan-bad-policy 2 "--policy must be sda, sda-depthN \(N from 1 to 999\), greedy, top-first, front-first or random, not 'lucky'" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --policy lucky
expect plan-bad-policy-depth 2 "not 'sda-depth0'" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --policy sda-depth0
expect plan-bad-depth 2 "--depth must be in 0..999" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --depth -1
expect plan-depth-with-piles 2 "--piles and --depth do not go together" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --piles --depth 2
expect plan-bad-resolution 2 "--resolution must be a cost step" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --resolution -1
expect plan-bad-event-cost 2 "--event-cost must be a cost per event in \[0, 1000\]" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --event-cost -1
expect plan-event-cost-recorded 0 '"event_cost": 2' -- bash -c "\"$sda\" plan \"$root/scenes/examples/three_cartons.yaml\" --engine mujoco --event-cost 2 --report \"$gen/events.json\" >/dev/null && cat \"$gen/events.json\""
expect execute-top-first 0 "emptied: excess damage 0.0[0-9]*, 0 events" -- "$sda" execute "$root/scenes/examples/three_cartons.yaml" --policy top-first --engine mujoco --seed 2 --report "$gen/run.json"
expect execute-report 0 '"tipped": \[\]' -- cat "$gen/run.json"
expect execute-sda-open-loop 0 "^emptied" -- "$sda" execute "$root/scenes/examples/three_cartons.yaml" --policy sda --replan never --engine mujoco
expect execute-bad-noise 2 "--perception-noise: " -- "$sda" execute "$root/scenes/examples/three_cartons.yaml" --perception-noise 3
expect execute-bad-replan 2 "--replan must be always or never, not 'sometimes'" -- "$sda" execute "$root/scenes/examples/three_cartons.yaml" --replan sometimes
expect benchmark 0 "\| greedy \| 2 \|" -- "$sda" benchmark --piles 2 --objects 3-4 --policies greedy,top-first --out "$gen/bench"
# On a virtual farm, with sda's lookahead: the benchmark's own --piles (a count) is not sda plan's.
expect benchmark-virtual-farm 0 "\| sda-depth2 \| 1 \|" -- "$sda" benchmark --piles 1 --objects 3 --policies sda-depth2,greedy --virtual-workers 4 --time-limit 2 --out "$gen/bench-virtual"
# Perceptions 20 cm off never rest: every step with a choice (2 of the 3) is decided on the true
# poses, and the table says so.
expect benchmark-perceived-truth 0 "\| top-first \| 1 \|.*\| 67 % \|$" -- "$sda" benchmark --piles 1 --objects 3 --policies top-first --perception-noise 0.2,0 --perception-draws 2 --out "$gen/bench-truth"
expect benchmark-perception-draws-bad 2 "--perception-draws must be in 1..1000, not 0" -- "$sda" benchmark --piles 1 --perception-draws 0 --out "$gen/bench-draws"
expect benchmark-files 0 "" -- test -s "$gen/bench/damage.svg" -a -s "$gen/bench/summary.csv" -a -s "$gen/bench/runs.csv" -a -s "$gen/bench/piles/pile_002.yaml"
# A variant of the search run on its own is paired with another run's greedy on the same pile.
expect benchmark-variant 0 "\| sda-depth2 \| 1 \|" -- "$sda" benchmark --piles 1 --objects 3 --policies sda-depth2 --virtual-workers 4 --time-limit 2 --no-cache --out "$gen/bench-variant"
expect benchmark-compare 0 "^- sda-depth2 --no-cache against greedy: " -- "$sda" benchmark --compare "$gen/bench-virtual" --compare "$gen/bench-variant" --out "$gen/bench-compared"
expect benchmark-compare-other-piles 2 "bench was started with --objects 3-4, bench-virtual with 3: not the same piles" -- "$sda" benchmark --compare "$gen/bench-virtual" --compare "$gen/bench" --out "$gen/bench-compared"
expect benchmark-compare-nothing 2 "--compare: .*no-bench holds no runs.csv" -- "$sda" benchmark --compare "$gen/bench-virtual" --compare "$gen/no-bench" --out "$gen/bench-compared"
expect benchmark-compare-into-itself 2 "--out .*bench-variant/ is one of the folders compared" -- "$sda" benchmark --compare "$gen/bench-virtual" --compare "$gen/bench-variant" --out "$gen/bench-variant/"
expect benchmark-compare-one 2 "--compare needs two benchmark folders at least" -- "$sda" benchmark --compare "$gen/bench-virtual" --out "$gen/bench-compared"
# A benchmark stopped after its third run continues with the fourth, keeping the three.
head -n 4 "$gen/bench/runs.csv" > "$gen/bench/runs.kept" && mv "$gen/bench/runs.kept" "$gen/bench/runs.csv"
# --summarise writes the table of the piles every policy finished, and keeps every run for --resume.
expect benchmark-summarise 0 "summarising 2 of 3 runs" -- "$sda" benchmark --piles 2 --objects 3-4 --policies greedy,top-first --out "$gen/bench" --summarise
expect benchmark-summarise-keeps-runs 0 "^4$" -- bash -c "wc -l < '$gen/bench/runs.csv'"
expect benchmark-resume 0 "resuming: 3 runs kept from" -- "$sda" benchmark --piles 2 --objects 3-4 --policies greedy,top-first --out "$gen/bench" --resume
expect benchmark-resumed-runs 0 "^5$" -- bash -c "wc -l < '$gen/bench/runs.csv'"
expect benchmark-resumed-table 0 "\| greedy \| 2 \|" -- cat "$gen/bench/table.md"
expect benchmark-resume-other-flags 2 "was started with other flags" -- "$sda" benchmark --piles 3 --objects 3-4 --policies greedy,top-first --out "$gen/bench" --resume
expect benchmark-resume-nothing 2 "holds no runs.csv" -- "$sda" benchmark --piles 2 --out "$gen/empty-bench" --resume
# A signal stops a benchmark within seconds: the table of the piles it finished, the hint to
# go on, exit 3; the run under way is not kept, and --resume runs it again.
"$sda" benchmark --piles 6 --objects 3-4 --policies greedy,top-first --out "$gen/stopped" > "$gen/stopped.out" 2>&1 &
bench=$!
for _ in $(seq 1 1200); do grep -q "^pile 1/6 .*top-first" "$gen/stopped.out" 2>/dev/null && break; sleep 0.05; done
kill -INT "$bench"
signalled=$(date +%s)
wait "$bench"
code=$?
took=$(($(date +%s) - signalled))
if [ "$code" -eq 3 ] && [ "$took" -le 15 ] && grep -qE "interrupted after [1-5] of 6 piles" "$gen/stopped.out" &&
  grep -q -- "--resume" "$gen/stopped.out" && grep -q "| greedy |" "$gen/stopped/table.md"; then
  echo "ok   benchmark-interrupted"
else
  echo "FAIL benchmark-interrupted: exit $code (want 3) after ${took} s, output:"
  sed 's/^/    /' "$gen/stopped.out"
  failures=$((failures + 1))
fi
expect benchmark-interrupted-resumes 0 "\| greedy \| 6 \|" -- "$sda" benchmark --piles 6 --objects 3-4 --policies greedy,top-first --out "$gen/stopped" --resume
expect benchmark-shelf 0 "\| greedy \| 1 \|" -- "$sda" benchmark --kind shelf --piles 1 --objects 3 --policies greedy --out "$gen/shelf-bench"
expect benchmark-bad-objects 2 "--objects must be N or A-B" -- "$sda" benchmark --objects 6to10 --out "$gen/bench2"
expect benchmark-bad-policy 2 "--policy must be sda, sda-depthN" -- "$sda" benchmark --policies sda,psychic --out "$gen/bench2"
# Every plan report written above holds to the schema a client relies on (docs/schemas/): with
# the optimal, both-engine and stopped ones checked above, a partial plan, finite drops,
# predicted children on a virtual farm, an event cost.
for r in "$gen/stuck.json" "$gen/dropped.json" "$gen/predicted.json" "$gen/events.json"; do
  expect "report-schema-$(basename "$r")" 0 "valid plan report, version 1" -- "$root/scripts/check-report" "$r"
done
python3 -c 'import json, sys; r = json.load(open(sys.argv[1])); del r["termination"]; r["ranked"][0]["steps"][0]["status"] = "fine"; json.dump(r, open(sys.argv[2], "w"))' "$gen/events.json" "$gen/broken.json"
expect report-schema-catches 1 "ranked/0/steps/0/status: 'fine' is not one of" -- "$root/scripts/check-report" "$gen/broken.json"
expect report-schema-missing-key 1 "'termination' is a required property" -- "$root/scripts/check-report" "$gen/broken.json"
rm -rf "$gen"
[ "$failures" -eq 0 ] || exit 1
