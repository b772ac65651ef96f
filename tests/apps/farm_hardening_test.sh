#!/usr/bin/env bash
# The farm's hardening with real processes in network namespaces the test makes (skipped, 77,
# without root or iproute2); docs/security.md names each claim.
#  1. An unkeyed worker warns when other hosts can reach its group (a veth pair), whatever its
#     TTL (ttl=0, ttl=01), and stays quiet on a loopback-only group.
#  2. sda-coordinator with no worker stops at --time-limit; on SIGTERM it stops like sda plan
#     (exit 3, status interrupted, report and summary written).
#  3. A worker ends within a second of SIGTERM in the middle of a long job, and the coordinator
#     leases that job again at once, to a worker that finishes the plan.
#  4. A flood of 60 kB messages on the farm's group leaves a worker under 100 MB and the plan
#     unchanged, with the dropped messages counted.
#  5. `sda farm status` without the key of a keyed farm says so, with the channels it heard.
set -uo pipefail
root="$1"
build="$2"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
require_netns
setup_netns_farm hardening
netns=(ip netns exec "$ns")
worker="$build/apps/sda-worker/sda-worker"
coordinator="$build/apps/sda-coordinator/sda-coordinator"
scene="$root/scenes/examples/three_cartons.yaml"
# A second pair of namespaces, joined by a veth pair: two hosts on one network (addresses that
# exist only inside them), multicast routed over it.
hosts=("sda-ha-$$" "sda-hb-$$")
cleanup() { for h in "${hosts[@]}"; do ip netns del "$h" 2>/dev/null; done; cleanup_netns_farm; }
trap cleanup EXIT
for i in 0 1; do ip netns add "${hosts[$i]}" && ip -n "${hosts[$i]}" link set lo up || exit 1; done
ip link add "sdaha$$" netns "${hosts[0]}" type veth peer name "sdahb$$" netns "${hosts[1]}" || exit 1
for i in 0 1; do
  dev=$([ "$i" -eq 0 ] && echo "sdaha$$" || echo "sdahb$$")
  ip -n "${hosts[$i]}" addr add "10.201.0.$((i + 1))/24" dev "$dev"
  ip -n "${hosts[$i]}" link set "$dev" up
  ip -n "${hosts[$i]}" route add 224.0.0.0/4 dev "$dev"
done
# started_worker NETNS URL FILE: a worker, stopped once it has said where it listens.
started_worker() {
  ip netns exec "$1" "$worker" --lcm-url "$2" --threads 1 > "$3" 2>&1 &
  local pid=$!
  wait_until 20 "the worker to start" grep -q "discovering coordinators" "$3"
  kill -TERM "$pid"
  wait "$pid"
}

# 1. Where the warning comes from: the route, not the TTL.
for ttl in 0 01; do
  started_worker "$ns" "udpm://239.255.76.67:7667?ttl=$ttl" "$out/lo-ttl$ttl.txt"
  check "loopback group, ttl=$ttl: no warning" "! grep -q 'warning: no farm key' '$out/lo-ttl$ttl.txt'"
  started_worker "${hosts[0]}" "udpm://239.255.76.67:7667?ttl=$ttl" "$out/veth-ttl$ttl.txt"
  check "group reachable over a veth pair, ttl=$ttl: warned" "grep -q 'warning: no farm key' '$out/veth-ttl$ttl.txt'"
done

# 2. The coordinator's stops keep the plan.
now() { date +%s.%N; }
less_than() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }  # less_than A B: A < B, as numbers
start=$(now)
"${netns[@]}" "$coordinator" "$scene" --lcm-url "$url" --bind "tcp://127.0.0.1:*" --time-limit 2 \
  --report "$out/no-worker.json" > "$out/no-worker.txt" 2>&1
code=$?
took=$(awk -v a="$(now)" -v b="$start" 'BEGIN { printf "%.2f", a - b }')
check "no worker, --time-limit 2: exit 3" "[ $code -eq 3 ]"
check "no worker, --time-limit 2: ended within 10 s (took $took s)" "less_than $took 10"
check "no worker: the report says time_limit" "grep -q '\"status\": \"time_limit\"' '$out/no-worker.json'"
"${netns[@]}" "$coordinator" "$scene" --lcm-url "$url" --bind "tcp://127.0.0.1:*" \
  --report "$out/terminated.json" > "$out/terminated.txt" 2>&1 &
pid=$!
pids+=($pid)
wait_until 20 "the coordinator to start planning" grep -q "search tree\|plan .* of farm" "$out/terminated.txt"
kill -TERM "$pid"
wait "$pid"
code=$?
check "SIGTERM: exit 3" "[ $code -eq 3 ]"
check "SIGTERM: the report says interrupted" "grep -q '\"status\": \"interrupted\"' '$out/terminated.json'"
check "SIGTERM: the summary was printed" "grep -q 'search stopped (interrupted)' '$out/terminated.txt'"

# 3. A worker stops within a second, mid-job, and its job is leased again at once.
# About 10 s a job: long enough to stop one in the middle. Infinite drops end the bottom
# carton's removals where the others ride out, as they were timed.
slow=(--engine mujoco --samples 40 --pose-noise 0.001,0.5 --drops infinite)
"${netns[@]}" "$coordinator" "$scene" --lcm-url "$url" --bind "tcp://127.0.0.1:*" "${slow[@]}" \
  --worker-timeout 60 --report "$out/released.json" > "$out/released.txt" 2> "$out/released-coordinator.txt" &
coordinator_pid=$!
pids+=($coordinator_pid)
"${netns[@]}" "$worker" --lcm-url "$url" --threads 1 --engine mujoco --worker-id first > "$out/first.txt" 2>&1 &
first=$!
pids+=($first)
busy() { "${netns[@]}" "$build/apps/sda/sda" farm status --lcm-url "$url" --seconds 1.5 --json 2>/dev/null |
  node -e 'const s = JSON.parse(require("fs").readFileSync(0, "utf8")); process.exit(s.workers.some((w) => w.busy > 0) ? 0 : 1)'; }
deadline=$((SECONDS + 60))
until busy; do [ "$SECONDS" -lt "$deadline" ] || { echo "gave up after 60 s waiting for a busy worker"; break; }; done
stop_start=$(now)
kill -TERM "$first"
wait "$first"
stopped=$(awk -v a="$(now)" -v b="$stop_start" 'BEGIN { printf "%.2f", a - b }')
check "worker stopped mid-job within a second (took $stopped s)" "less_than $stopped 1"
"${netns[@]}" "$worker" --lcm-url "$url" --threads 2 --engine mujoco --worker-id second > "$out/second.txt" 2>&1 &
pids+=($!)
wait "$coordinator_pid"
code=$?
check "the second worker finished the plan" "[ $code -eq 0 ]"
redone=$(sed -n 's/.* outcomes, \([0-9]*\) redone,.*/\1/p' "$out/released.txt")
check "the abandoned job was leased again (redone ${redone:-none})" "[ \"${redone:-0}\" -ge 1 ]"
finished_after=$(awk -v a="$(now)" -v b="$stop_start" 'BEGIN { printf "%.1f", a - b }')
check "at once, not after the 60 s worker timeout (the plan ended $finished_after s after the stop)" \
  "less_than $finished_after 45"
for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
wait 2>/dev/null
pids=()

# 4. A flood on the farm's group.
"$build/apps/sda/sda" plan "$scene" --workers 1 --quiet --report "$out/embedded.json" > "$out/embedded.txt" 2>&1
"${netns[@]}" "$worker" --lcm-url "$url" --threads 1 --worker-id flooded > "$out/flooded.txt" 2>&1 &
flooded=$!
pids+=($flooded)
"${netns[@]}" "$build/tests/tools/lcm_flood" "$url" SDA_HEARTBEAT 60000 60 > "$out/flood.txt" 2>&1 &
flood=$!
pids+=($flood)
"${netns[@]}" "$coordinator" "$scene" --lcm-url "$url" --bind "tcp://127.0.0.1:*" \
  --report "$out/flood.json" > "$out/flood-plan.txt" 2>&1
code=$?
peak_kb=$(awk '/^VmHWM:/ { print $2 }' "/proc/$flooded/status")
kill -TERM "$flood" "$flooded"
wait "$flooded"
check "flood: the plan finished" "[ $code -eq 0 ]"
check "flood: the same plan as sda plan" "same_plan '$out/flood.json' '$out/embedded.json'"
check "flood: the worker stayed under 100 MB (peak ${peak_kb:-?} kB)" "[ \"${peak_kb:-999999}\" -lt 102400 ]"
check "flood: its refusals were counted" "grep -Eq 'refused [1-9][0-9]* malformed LCM messages|[1-9][0-9]* LCM messages over the inbox' '$out/flooded.txt'"
echo "flood: worker peak ${peak_kb:-?} kB; $(tail -1 "$out/flooded.txt")"

# 5. A keyed farm, watched without its key.
"$build/apps/sda/sda" farm keygen -o "$out/farm.key" > /dev/null
"${netns[@]}" "$worker" --lcm-url "$url" --threads 1 --farm-key "$out/farm.key" > "$out/keyed-worker.txt" 2>&1 &
keyed=$!
pids+=($keyed)
wait_until 20 "the keyed worker to start" grep -q "discovering coordinators" "$out/keyed-worker.txt"
"${netns[@]}" "$build/apps/sda/sda" farm status --lcm-url "$url" --seconds 1.5 > "$out/keyless-status.txt" 2>&1
code=$?
check "keyless status of a keyed farm: exit 1" "[ $code -eq 1 ]"
check "keyless status: it says a keyed farm is talking" "grep -q 'a keyed farm is talking on this bus.*give --farm-key' '$out/keyless-status.txt'"
check "keyless status: the channels it heard" "grep -Eq '^SDA_HEARTBEAT +[1-9]' '$out/keyless-status.txt'"
check "keyless status: listened as long as asked (1.5 s)" "grep -q 'in 1.5 s' '$out/keyless-status.txt'"
"${netns[@]}" "$build/apps/sda/sda" farm status --lcm-url "$url" --seconds 1.5 --farm-key "$out/farm.key" > "$out/keyed-status.txt" 2>&1
check "with the key: the worker is listed" "grep -q 'worker' '$out/keyed-status.txt' && ! grep -q 'nothing heard' '$out/keyed-status.txt'"
finish "$out"
