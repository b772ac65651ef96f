#!/usr/bin/env bash
# `sda farm status` on a real farm in a network namespace the test makes (skipped, 77, without
# root or iproute2): a coordinator and two workers (1 and 2 threads), recorded by lcm-logger.
#  1. While it plans, the status lists the coordinator's plan and both workers, with their threads.
#  2. The recorded log, played back by lcm-logplayer, shows the same farm; `sda replay` reads it.
#  3. With nothing on the bus, it says so and exits 1.
set -uo pipefail
root="$1"
build="$2"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
require_netns
scene="$root/scenes/benchmark/container6.yaml"  # about 15 s on these workers: time to look
setup_netns_farm status
netns=(ip netns exec "$ns")
sda="$build/apps/sda/sda"
logged() { grep -a -o "$1" "$2" 2>/dev/null | wc -l; }
progress_logged() { [ "$(logged SDA_PROGRESS "$out/farm.lcmlog")" -ge 1 ]; }
# json_check FILE EXPRESSION: the JavaScript expression holds of the status JSON `s`.
json_check() { node -e 'const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  process.exit(eval(process.argv[2]) ? 0 : 1)' "$1" "$2" 2>/dev/null; }

"${netns[@]}" lcm-logger --lcm-url="$url" --force --quiet --flush-interval=50 "$out/farm.lcmlog" > /dev/null 2>&1 &
pids+=($!)
for w in 1 2; do
  "${netns[@]}" "$build/apps/sda-worker/sda-worker" --lcm-url "$url" --threads "$w" --worker-id "host$w:0:worker" \
    > "$out/w$w.txt" 2>&1 &
  pids+=($!)
done
"${netns[@]}" "$build/apps/sda-coordinator/sda-coordinator" "$scene" --lcm-url "$url" --bind "tcp://127.0.0.1:*" \
  --report "$out/plan.json" > "$out/coordinator.txt" 2>&1 &
coordinator=$!
pids+=($coordinator)
wait_until 60 "a progress message" progress_logged
"${netns[@]}" "$sda" farm status --lcm-url "$url" --seconds 4 --json > "$out/live.json" 2> "$out/live.err"
code=$?
check "live: exit 0" "[ $code -eq 0 ]"
check "live: the coordinator's plan of container-6" \
  "json_check '$out/live.json' 's.coordinators.length === 1 && s.coordinators[0].scene === \"container-6\" && s.coordinators[0].engine === \"simbody\"'"
check "live: both workers, with 1 and 2 threads" \
  "json_check '$out/live.json' 's.workers.length === 2 && s.workers.map((w) => w.threads).sort().join() === \"1,2\" && s.workers.every((w) => w.engine === \"simbody\")'"
check "live: the workers' hosts" "json_check '$out/live.json' 's.workers.map((w) => w.host).sort().join() === \"host1,host2\"'"
check "live: heartbeats at about 3 a second (3 senders, 1 Hz)" \
  "json_check '$out/live.json' 's.channels.SDA_HEARTBEAT.per_s > 1.5 && s.channels.SDA_HEARTBEAT.per_s < 5'"
"${netns[@]}" "$sda" farm status --lcm-url "$url" --seconds 4 > "$out/live.txt" 2>&1
check "live: the table names the plan and the channels" "grep -q 'container-6' '$out/live.txt' && grep -q 'SDA_PROGRESS' '$out/live.txt'"
wait "$coordinator"
check "the plan finished" "[ $? -eq 0 ]"
plan_logged() { [ "$(logged SDA_PLAN "$out/farm.lcmlog")" -ge 1 ]; }
wait_until 20 "the final SDA_PLAN in the log" plan_logged
heartbeats_now=$(logged SDA_HEARTBEAT "$out/farm.lcmlog")
more_heartbeats() { [ "$(logged SDA_HEARTBEAT "$out/farm.lcmlog")" -ge $((heartbeats_now + 4)) ]; }
wait_until 20 "the workers' heartbeats after the plan" more_heartbeats
for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
wait 2>/dev/null
pids=()

# 2. Played back: the same farm, and sda replay's plan.
# Listened to for as long as the log plays at 10× speed, and a few seconds more: the plan took
# its wall time, however loaded the machine was.
wall=$(node -e 'console.log(JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).timings.wall_time)' "$out/plan.json" 2>/dev/null)
window=$(awk -v w="${wall:-60}" 'BEGIN { printf "%.1f", w / 10 + 5 }')
"${netns[@]}" "$sda" farm status --lcm-url "$url" --seconds "$window" --json > "$out/played.json" 2> "$out/played.err" &
status=$!
wait_until 10 "farm status to listen" grep -q "listening" "$out/played.err"
"${netns[@]}" lcm-logplayer --lcm-url="$url" --speed=10 "$out/farm.lcmlog" > /dev/null 2>&1
wait "$status"
code=$?
check "played back: exit 0" "[ $code -eq 0 ]"
check "played back: the plan, finished" \
  "json_check '$out/played.json' 's.coordinators.length === 1 && s.coordinators[0].scene === \"container-6\" && s.coordinators[0].finished !== \"\"'"
check "played back: both workers" "json_check '$out/played.json' 's.workers.length === 2'"
# One set of counts: the status of the finished plan says what the coordinator's report says.
report_counts=$(node -e 'const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).statistics;
  console.log(r.simulated + " " + r.pruned)' "$out/plan.json" 2>/dev/null)
status_counts=$(node -e 'const c = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).coordinators[0];
  console.log(c.simulated + " " + c.pruned)' "$out/played.json" 2>/dev/null)
check "played back: simulated and pruned as the report counts them ($status_counts; report $report_counts)" \
  "[ -n '$report_counts' ] && [ '$status_counts' = '$report_counts' ]"
"$sda" replay "$out/farm.lcmlog" > "$out/replay.txt" 2>&1
check "sda replay reads the same log" "grep -q 'best sequence' '$out/replay.txt'"

# 3. Nothing on the bus.
"${netns[@]}" "$sda" farm status --lcm-url "$url" --seconds 1 > "$out/none.txt" 2>&1
code=$?
check "nothing heard: exit 1" "[ $code -eq 1 ]"
check "nothing heard: says so" "grep -q \"nothing heard from farm 'sda'\" '$out/none.txt'"
finish "$out"
