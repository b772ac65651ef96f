#!/usr/bin/env bash
# Faults of the farm with real processes in a network namespace the test makes (skipped, 77,
# without root or iproute2). Each plan must equal `sda plan`'s for the same scene.
#  1. 20 % of every process's received LCM messages dropped, and a second worker that joins
#     only after the plan is under way (it must get work).
#  2. The coordinator killed with SIGKILL mid-plan and restarted with --warm-start from the
#     lcm-logger log of the first run: the logged outcomes are reused, not simulated again.
set -uo pipefail
root="$1"
build="$2"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
require_netns
scene="$root/scenes/benchmark/container4.yaml"
setup_netns_farm faults
# `ip netns exec` execs its program, so a job started straight from here has the program's pid;
# started from a shell function it would be a subshell's, and signals would miss the program.
netns=(ip netns exec "$ns")
worker_cmd=("$build/apps/sda-worker/sda-worker" --lcm-url "$url" --threads 1)
coordinator_cmd=("$build/apps/sda-coordinator/sda-coordinator" "$scene" --lcm-url "$url" --bind "tcp://127.0.0.1:*")
logged() { grep -a -o "$1" "$2" 2>/dev/null | wc -l; }
wait_for() {  # wait_for CHANNEL LOG COUNT: until the log holds COUNT messages on CHANNEL (at most 60 s)
  for _ in $(seq 1 1200); do [ "$(logged "$1" "$2")" -ge "$3" ] && return 0; sleep 0.05; done
  return 1
}
stop_all() { for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done; wait 2>/dev/null; pids=(); }

"$build/apps/sda/sda" plan "$scene" --workers 2 --quiet --report "$out/embedded.json" > "$out/embedded.txt" 2>&1

# 1. Lossy control plane, and a worker joining mid-plan.
export SDA_TEST_LCM_DROP=0.2
# Seed 3 drops 3 of the first 8 messages each process receives. The default seed's first drop
# is its 16th message, and a worker of a short plan sometimes hears fewer than that.
export SDA_TEST_LCM_DROP_SEED=3
"${netns[@]}" lcm-logger --lcm-url="$url" --force --quiet --flush-interval=50 "$out/lossy.lcmlog" > /dev/null 2>&1 &
pids+=($!)
"${netns[@]}" "${worker_cmd[@]}" --worker-id early > "$out/early.txt" 2>&1 &
pids+=($!)
"${netns[@]}" "${coordinator_cmd[@]}" --report "$out/lossy.json" > "$out/lossy.txt" 2> "$out/lossy-coordinator.txt" &
coordinator=$!
pids+=($coordinator)
wait_for SDA_CACHE "$out/lossy.lcmlog" 2 || echo "no outcome logged in time"
"${netns[@]}" "${worker_cmd[@]}" --worker-id late > "$out/late.txt" 2>&1 &
pids+=($!)
wait "$coordinator"
code=$?
stop_all
unset SDA_TEST_LCM_DROP SDA_TEST_LCM_DROP_SEED
check "lossy: coordinator exit 0" "[ $code -eq 0 ]"
check "lossy: same plan as sda plan" "same_plan '$out/lossy.json' '$out/embedded.json'"
check "lossy: messages were really dropped" "grep -q 'LCM messages dropped (SDA_TEST_LCM_DROP)' '$out/early.txt' '$out/late.txt'"
check "joined mid-plan: the late worker simulated" "grep -Eq 'stopped after [1-9][0-9]* jobs' '$out/late.txt'"

# 2. The coordinator killed mid-plan, then restarted from the log.
"${netns[@]}" lcm-logger --lcm-url="$url" --force --quiet --flush-interval=50 "$out/first.lcmlog" > /dev/null 2>&1 &
logger=$!
pids+=($logger)
for w in w1 w2; do
  "${netns[@]}" "${worker_cmd[@]}" --worker-id "$w" > "$out/$w.txt" 2>&1 &
  pids+=($!)
done
"${netns[@]}" "${coordinator_cmd[@]}" > "$out/first.txt" 2> "$out/first-coordinator.txt" &
first=$!
pids+=($first)
wait_for SDA_CACHE "$out/first.lcmlog" 4 || echo "no outcomes logged in time"
kill -9 "$first"
kill -INT "$logger"  # it flushes what it has: the outcomes wait_for saw in the file already
wait "$logger" 2>/dev/null
check "killed: the first coordinator did not finish" "! grep -q '^best sequence' '$out/first.txt'"
"${netns[@]}" "${coordinator_cmd[@]}" --warm-start "$out/first.lcmlog" --report "$out/second.json" > "$out/second.txt" 2> "$out/second-coordinator.txt"
code=$?
stop_all
check "restarted: exit 0" "[ $code -eq 0 ]"
check "restarted: same plan as sda plan" "same_plan '$out/second.json' '$out/embedded.json'"
preloaded=$(sed -n 's/.*warm start from .*: \([0-9]*\) outcomes of this scene.*/\1/p' "$out/second-coordinator.txt")
check "restarted: the logged outcomes were read" "[ \"${preloaded:-0}\" -ge 4 ]"
# Nothing logged simulated again: every distinct outcome the log holds was taken from it. The
# killed run followed the same search path, so the restarted search meets each of them.
reuse=$(node -e 'const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).statistics;
  console.log(s.warm_start_reused + " " + s.warm_start_entries)' "$out/second.json" 2>/dev/null)
read -r reused entries <<<"${reuse:-0 0}"
check "restarted: every logged outcome reused, none simulated again ($reused of $entries)" \
  "[ \"$entries\" -ge 4 ] && [ \"$reused\" -eq \"$entries\" ]"
finish "$out"
