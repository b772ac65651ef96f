#!/usr/bin/env bash
# Tests scripts/local-cluster: a coordinator and two worker processes in a network namespace
# with multicast plan the three cartons as `sda plan` does, and lcm-logger records the control
# plane. Skipped (77) without root or iproute2.
set -uo pipefail
root="$1"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
require_netns
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT; [ -n "${SDA_KEEP:-}" ] && trap - EXIT
timeout 300 "$root/scripts/local-cluster" --workers 2 --out "$out" "$root/scenes/examples/three_cartons.yaml" > "$out/stdout.txt" 2>&1
code=$?
check "exit code 0" "[ $code -eq 0 ]"
check "plan top → middle → bottom" "grep -q 'best sequence top → middle → bottom' '$out/plan.txt'"
sda="${SDA_BUILD_DIR:-$root/build}/apps/sda/sda"
"$sda" plan "$root/scenes/examples/three_cartons.yaml" --workers 2 --quiet --report "$out/embedded.json" > "$out/embedded.txt" 2>&1
check "the same plan as sda plan: orders and every cost" "same_plan '$out/report.json' '$out/embedded.json'"
for channel in SDA_HEARTBEAT SDA_CACHE SDA_PLAN; do
  check "log holds $channel" "grep -a -q $channel '$out/farm.lcmlog'"
done
check "no namespace left" "! ip netns list | grep -q sda-cluster"
# Replay: the log alone gives back the plan and its timeline.
"$sda" replay "$out/farm.lcmlog" --report "$out/replay.json" > "$out/replay.txt" 2>&1
check "replay: exit code 0" "[ $? -eq 0 ]"
check "replay: the same best sequence" "grep -A1 'best sequence, cost' '$out/replay.txt' | grep -q '1. top .* ok, access grasp, simulated by worker-'"
check "replay: time to the first sequence and to the proof" "grep -q 'first complete sequence after [0-9]' '$out/replay.txt' && grep -q 'optimum proven (search ended) after [0-9]' '$out/replay.txt'"
check "replay: both workers with jobs" "grep -Eq '^  worker-1 +1 threads +[1-9]' '$out/replay.txt' && grep -Eq '^  worker-2 +1 threads +[1-9]' '$out/replay.txt'"
check "replay: report written" "python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r[\"ranked\"][0][\"order\"][0]==\"top\"' '$out/replay.json'"
# Warm start: a second coordinator reading the first run's log simulates nothing logged.
timeout 300 "$root/scripts/local-cluster" --workers 1 --out "$out/warm" "$root/scenes/examples/three_cartons.yaml" \
  -- --warm-start "$out/farm.lcmlog" > "$out/warm-stdout.txt" 2>&1
check "warm start: exit code 0" "[ $? -eq 0 ]"
check "warm start: same plan" "same_plan '$out/report.json' '$out/warm/report.json'"
check "warm start: nothing simulated again" "grep -q 'simulations run 0,' '$out/warm/plan.txt'"
check "warm start: the log's outcomes were read" "grep -q 'warm start from .*: [1-9][0-9]* outcomes of this scene' '$out/warm/coordinator.txt'"
# A keyed farm: the same plan; its log replays with the key, and without it holds no plan.
"$sda" farm keygen -o "$out/farm.key" > /dev/null
timeout 300 "$root/scripts/local-cluster" --workers 2 --farm-key "$out/farm.key" --out "$out/keyed" \
  "$root/scenes/examples/three_cartons.yaml" > "$out/keyed-stdout.txt" 2>&1
check "keyed: exit code 0" "[ $? -eq 0 ]"
check "keyed: same plan" "same_plan '$out/report.json' '$out/keyed/report.json'"
check "keyed: no message refused" "grep -q 'control plane: 0 messages without the farm key' '$out/keyed/plan.txt'"
"$sda" replay "$out/keyed/farm.lcmlog" --farm-key "$out/farm.key" > "$out/keyed-replay.txt" 2>&1
check "keyed: replay with the key" "[ $? -eq 0 ] && grep -q '1. top .* ok, access grasp' '$out/keyed-replay.txt'"
"$sda" replay "$out/keyed/farm.lcmlog" > "$out/keyed-replay-plain.txt" 2>&1
check "keyed: without the key the log is refused" "[ $? -ne 0 ] && grep -q 'give --farm-key' '$out/keyed-replay-plain.txt'"
finish "$out" "$out/warm" "$out/keyed"
