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

for i in 1 2; do
  ip netns exec "$ns" "$build/apps/sda-worker/sda-worker" --lcm-url "$url" --threads 1 --worker-id "w$i" > "$out/w$i.txt" 2>&1 &
  pids+=($!)
done
victim=${pids[0]}
ip netns exec "$ns" "$build/apps/sda-coordinator/sda-coordinator" "$scene" --lcm-url "$url" --bind "tcp://127.0.0.1:*" \
  --worker-timeout 2 > "$out/farm.txt" 2> "$out/coordinator.txt" &
coordinator=$!
pids+=($coordinator)

# Readiness, not a sleep: kill the victim once it has taken a job (its first outcome is not
# needed; the coordinator logs nothing per job, so watch the worker's scene folder appear).
for _ in $(seq 1 600); do
  ls /tmp/sda-worker-"$victim" >/dev/null 2>&1 && break
  sleep 0.05
done
kill -9 "$victim"
wait "$coordinator"
code=$?

"$build/apps/sda/sda" plan "$scene" --workers 2 --quiet > "$out/embedded.txt" 2>&1
check "coordinator exit 0" "[ $code -eq 0 ]"
check "same best sequence and cost as sda plan" \
  "[ \"\$(grep '^best sequence' '$out/farm.txt')\" = \"\$(grep '^best sequence' '$out/embedded.txt')\" ]"
check "the killed worker's job was redone" "grep -Eq 'work plane: .* [1-9][0-9]* redone' '$out/farm.txt'"
finish "$out"
