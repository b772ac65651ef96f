#!/usr/bin/env bash
# Independent piles on a farm (--piles), with real processes in a network namespace the test
# makes (skipped, 77, without root or iproute2): each pile's jobs go to the worker with the other
# pile as their context, and the plan must equal `sda plan --piles`'s to the bit. With finite drops
# (the default) pulling a bottom carton drops the top one out of the workspace, away from the
# other stack: the certificate reads where it left from the worker's outcome.
set -uo pipefail
root="$1"
build="$2"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
require_netns
scene="$root/tests/data/two_stacks.yaml"  # two stacks 1 m apart: two piles
flags=(--piles)
setup_netns_farm piles
netns=(ip netns exec "$ns")
"$build/apps/sda/sda" plan "$scene" "${flags[@]}" --workers 2 --quiet --report "$out/embedded.json" > "$out/embedded.txt" 2>&1
check "sda plan --piles planned by piles" "! grep -q 'planned whole' '$out/embedded.txt' && grep -q '\"piles\"' '$out/embedded.json'"
endpoint="tcp://127.0.0.1:5598"
"${netns[@]}" "$build/apps/sda-worker/sda-worker" --lcm-url "$url" --coordinator "$endpoint" --threads 2 \
  --worker-id w > "$out/worker.txt" 2>&1 &
pids+=($!)
"${netns[@]}" "$build/apps/sda-coordinator/sda-coordinator" "$scene" "${flags[@]}" --lcm-url "$url" \
  --bind "$endpoint" --report "$out/farm.json" > "$out/farm.txt" 2> "$out/coordinator.txt"
code=$?
# Pulling the box lets the panel fall onto the cube, a pile of its own by the geometry:
# the certificate, checked on the outcomes coming back from the worker, fails, and the scene is
# planned whole, as sda plan --piles does.
joined="$root/tests/data/panel_onto_cube.yaml"
"$build/apps/sda/sda" plan "$joined" --piles --drops infinite --workers 2 --quiet --report "$out/joined-embedded.json" > /dev/null 2>&1
"${netns[@]}" "$build/apps/sda-coordinator/sda-coordinator" "$joined" --piles --drops infinite --lcm-url "$url" \
  --bind "$endpoint" --report "$out/joined.json" > "$out/joined.txt" 2> "$out/joined-coordinator.txt"
joined_code=$?
for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
wait 2>/dev/null
pids=()
check "coordinator exit 0" "[ $code -eq 0 ]"
check "the farm planned by piles" "! grep -q 'planned whole' '$out/farm.txt' && grep -q '\"piles\"' '$out/farm.json'"
check "same plan as sda plan --piles" "same_plan '$out/farm.json' '$out/embedded.json'"
check "joined piles: exit 0" "[ $joined_code -eq 0 ]"
check "joined piles: planned whole, and why" "grep -q \"piles: planned whole, since removing 'box' moved 'panel' within reach of 'cube'\" '$out/joined.txt'"
check "joined piles: same plan as sda plan --piles" "same_plan '$out/joined.json' '$out/joined-embedded.json'"
check "the worker simulated every pile's removals" "grep -Eq 'stopped after [1-9][0-9]* jobs' '$out/worker.txt'"
finish "$out"
