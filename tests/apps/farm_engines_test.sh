#!/usr/bin/env bash
# One plan, one engine, with real processes in a network namespace the test makes (skipped, 77,
# without root or iproute2): a MuJoCo coordinator, a MuJoCo worker and a Simbody worker. The
# plan must equal `sda plan --engine mujoco`'s, and the Simbody worker must get no job. Then a
# scene settled under point contact (its settled_settings) planned on a Simbody worker: the
# worker simulates under the scene's settings, so the plan is the embedded one's to the bit.
set -uo pipefail
root="$1"
build="$2"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
require_netns
scene="$root/scenes/benchmark/container4.yaml"
setup_netns_farm engines
netns=(ip netns exec "$ns")
"$build/apps/sda/sda" plan "$scene" --engine mujoco --workers 1 --quiet --report "$out/embedded.json" > "$out/embedded.txt" 2>&1
# A fixed endpoint (the namespace's own loopback): both workers connect before the plan starts,
# so the Simbody worker's first work request is there even though a MuJoCo plan takes a second.
endpoint="tcp://127.0.0.1:5599"
for w in mujoco simbody; do
  "${netns[@]}" "$build/apps/sda-worker/sda-worker" --lcm-url "$url" --coordinator "$endpoint" --threads 1 \
    --engine "$w" --worker-id "$w" > "$out/$w.txt" 2>&1 &
  pids+=($!)
done
"${netns[@]}" "$build/apps/sda-coordinator/sda-coordinator" "$scene" --engine mujoco --lcm-url "$url" \
  --bind "$endpoint" --report "$out/farm.json" > "$out/farm.txt" 2> "$out/coordinator.txt"
code=$?
for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
wait 2>/dev/null
pids=()
check "coordinator exit 0" "[ $code -eq 0 ]"
check "same plan as sda plan --engine mujoco" "same_plan '$out/farm.json' '$out/embedded.json'"
check "the report names the engine" "grep -q '\"engine\": \"mujoco\"' '$out/farm.json'"
check "the MuJoCo worker simulated" "grep -Eq 'stopped after [1-9][0-9]* jobs' '$out/mujoco.txt'"
check "the Simbody worker got no job" "grep -q 'stopped after 0 jobs' '$out/simbody.txt'"
check "the coordinator turned the Simbody worker away" "grep -Eq '[1-9][0-9]* work requests from workers of another engine' '$out/farm.txt'"

"$build/apps/sda/sda" scene settle "$root/scenes/examples/three_cartons.yaml" -o "$out/points.yaml" --engine simbody \
  --set point_contact=0 > /dev/null 2>&1
"$build/apps/sda/sda" plan "$out/points.yaml" --workers 1 --quiet --report "$out/points-embedded.json" > /dev/null 2>&1
"${netns[@]}" "$build/apps/sda-worker/sda-worker" --lcm-url "$url" --coordinator "$endpoint" --threads 1 \
  --engine simbody --worker-id points > "$out/points-worker.txt" 2>&1 &
pids+=($!)
"${netns[@]}" "$build/apps/sda-coordinator/sda-coordinator" "$out/points.yaml" --lcm-url "$url" --bind "$endpoint" \
  --report "$out/points-farm.json" > "$out/points-farm.txt" 2> "$out/points-coordinator.txt"
check "settled_settings: the coordinator's exit 0" "[ $? -eq 0 ]"
check "settled_settings: the worker's plan is the embedded one's, under Simbody's own contact" \
  "grep -q '\"point_contact\": 0' '$out/points-embedded.json' && same_plan '$out/points-farm.json' '$out/points-embedded.json'"
finish "$out"
