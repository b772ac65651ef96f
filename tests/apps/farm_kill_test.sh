#!/usr/bin/env bash
# Tests the farm against a worker killed with SIGKILL mid-plan: its jobs are redone by the other
# worker and the plan is identical to `sda plan`'s. Real processes in a network namespace the
# test makes; skipped (77) without root or iproute2.
set -uo pipefail
root="$1"
build="$2"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
require_netns
scene="$root/scenes/benchmark/container4.yaml"
setup_netns_farm kill

# Each worker unpacks scenes under its own TMPDIR in $out, so no folder of an earlier run (or a
# reused pid) can look like this victim's.
for i in 1 2; do
  mkdir -p "$out/tmp$i"
  TMPDIR="$out/tmp$i" ip netns exec "$ns" "$build/apps/sda-worker/sda-worker" --lcm-url "$url" --threads 1 --worker-id "w$i" > "$out/w$i.txt" 2>&1 &
  pids+=($!)
done
victim=${pids[0]}
ip netns exec "$ns" "$build/apps/sda-coordinator/sda-coordinator" "$scene" --lcm-url "$url" --bind "tcp://127.0.0.1:*" \
  --worker-timeout 2 --report "$out/farm.json" > "$out/farm.txt" 2> "$out/coordinator.txt" &
coordinator=$!
pids+=($coordinator)

# Readiness, not a sleep: kill the victim once it has taken a job (its first outcome is not
# needed; the coordinator logs nothing per job, so watch the worker's scene folder appear).
victim_has_a_scene() { [ -d "$out/tmp1/sda-worker-$victim" ]; }
wait_until 60 "the first worker to receive the scene" victim_has_a_scene
ready=$?
kill -9 "$victim"
wait "$coordinator"
code=$?

"$build/apps/sda/sda" plan "$scene" --workers 2 --quiet --report "$out/embedded.json" > "$out/embedded.txt" 2>&1
check "the victim was killed while it held work" "[ $ready -eq 0 ]"
check "coordinator exit 0" "[ $code -eq 0 ]"
check "the same plan as sda plan: orders and every cost" "same_plan '$out/farm.json' '$out/embedded.json'"
# Every job sent was answered or, lost with the victim, redone: sent = outcomes + redone, and
# at least one was redone.
counts=$(sed -n 's/^work plane: \([0-9]*\) jobs sent, \([0-9]*\) outcomes, \([0-9]*\) redone,.*/\1 \2 \3/p' "$out/farm.txt")
read -r sent answered redone <<<"${counts:-0 0 0}"
check "the killed worker's job was redone ($sent sent, $answered answered, $redone redone)" \
  "[ \"$redone\" -ge 1 ] && [ \"$sent\" -eq \$((answered + redone)) ]"
finish "$out"
