#!/usr/bin/env bash
# `sda serve` with its clients on a real LCM bus, in a network namespace the test makes (skipped,
# 77, without root or iproute2):
#  1. `sda request` gets the next removal as JSON that its schema accepts; another client's
#     request of the same scene reuses the first's outcomes.
#  2. A bad request gets an error reply naming the problem, and the service goes on; a request
#     of another farm is ignored, and its client says that no reply came.
#  3. `sda execute --service` decides as the embedded policy does: the same attempts, costs and
#     predictions, under perception noise.
#  4. With a farm key, only sealed requests are answered.
#  5. With --bind, its jobs go to an sda-worker process, which stays with it between requests.
#  6. Python's sdafarm.Client (tests/python/test_service_client.py).
#  7. SIGTERM stops the service, which says what it answered.
set -uo pipefail
root="$1"
build="$2"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
require_netns
setup_netns_farm service
netns=(ip netns exec "$ns")
sda="$build/apps/sda/sda"
three="$root/scenes/examples/three_cartons.yaml"
# json_check FILE EXPRESSION: the JavaScript expression holds of the reply JSON `r`.
json_check() { node -e 'const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  process.exit(eval(process.argv[2]) ? 0 : 1)' "$1" "$2" 2>/dev/null; }

"${netns[@]}" "$sda" serve --lcm-url "$url" --workers 2 --engine mujoco > "$out/serve.txt" 2> "$out/serve.err.txt" &
service=$!
pids+=($service)
listening() { grep -q 'requests on SDA_REQUEST' "$out/serve.err.txt"; }
wait_until 30 "the service to listen" listening

# 1.
"${netns[@]}" "$sda" request "$three" --lcm-url "$url" --json > "$out/first.json" 2> "$out/first.err.txt"
check "request: exit 0" "[ $? -eq 0 ]"
check "request: the reply passes its schema" "'$root/scripts/check-report' '$out/first.json' > /dev/null"
check "request: the top carton first, with its grasp, from an optimal search" \
  "json_check '$out/first.json' 'r.status === \"planned\" && r.next_removal.object === \"top\" && r.next_removal.grasp && r.plan_status === \"optimal\" && r.engine === \"mujoco\"'"
"${netns[@]}" "$sda" request "$three" --lcm-url "$url" --json > "$out/second.json" 2> "$out/second.err.txt"
check "request: another client's request reuses the outcomes and simulates nothing" \
  "json_check '$out/second.json' 'r.reused > 0 && r.simulations === 0'"

# 2.
"${netns[@]}" "$sda" request "$three" --lcm-url "$url" --json --policy cleverest > "$out/bad.json" 2> "$out/bad.err.txt"
check "bad request: exit 2" "[ $? -eq 2 ]"
check "bad request: the error reply passes the schema too" "'$root/scripts/check-report' '$out/bad.json' > /dev/null"
check "bad request: an error reply naming the policy" \
  "json_check '$out/bad.json' 'r.status === \"error\" && r.error.includes(\"cleverest\")'"
"${netns[@]}" "$sda" request "$three" --lcm-url "$url" --farm-id other --timeout 1 > "$out/other.txt" 2>&1
check "another farm: exit 2, no reply named" "[ $? -eq 2 ] && grep -q 'no reply on SDA_REPLY' '$out/other.txt'"
"${netns[@]}" "$sda" request "$three" --lcm-url "$url" > "$out/after.txt" 2>&1
check "after them: still answering" "[ $? -eq 0 ] && grep -q 'next removal: top' '$out/after.txt'"

# 3. The leaning stack, 3 mm / 1° noise: the decisions matter (every removal disturbs the rest).
lean="$root/scenes/logistics/leaning_stack.yaml"
"$sda" execute "$lean" --engine mujoco --workers 2 --seed 3 --report "$out/embedded.json" > /dev/null 2> "$out/embedded.err.txt"
"${netns[@]}" "$sda" execute "$lean" --engine mujoco --seed 3 --service --lcm-url "$url" --report "$out/served.json" \
  > /dev/null 2> "$out/served.err.txt"
attempts() { node -e 'const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  console.log(JSON.stringify(r.steps.map((s) => s.attempts.map((a) => [a.object, a.status, a.cost, a.predicted]))))' "$1"; }
check "execute --service: the embedded run's attempts, costs and predictions" \
  "[ -n \"\$(attempts '$out/embedded.json')\" ] && [ \"\$(attempts '$out/embedded.json')\" = \"\$(attempts '$out/served.json')\" ]"
check "execute --service: the report says so" "grep -q '\"service\": \"yes\"' '$out/served.json'"

# 4. A keyed service of farm 'sealed' beside the open one.
"$sda" farm keygen -o "$out/farm.key" > /dev/null
"${netns[@]}" "$sda" serve --lcm-url "$url" --farm-id sealed --farm-key "$out/farm.key" --workers 1 --engine mujoco \
  > "$out/sealed.txt" 2> "$out/sealed.err.txt" &
sealed=$!
pids+=($sealed)
sealed_listening() { grep -q 'requests on SDA_REQUEST' "$out/sealed.err.txt"; }
wait_until 30 "the keyed service to listen" sealed_listening
"${netns[@]}" "$sda" request "$three" --lcm-url "$url" --farm-id sealed --farm-key "$out/farm.key" > "$out/keyed.txt" 2>&1
check "farm key: a sealed request is answered" "[ $? -eq 0 ] && grep -q 'next removal: top' '$out/keyed.txt'"
"${netns[@]}" "$sda" request "$three" --lcm-url "$url" --farm-id sealed --timeout 1 > "$out/unkeyed.txt" 2>&1
check "farm key: an unsealed request is not" "[ $? -eq 2 ] && grep -q 'no reply' '$out/unkeyed.txt'"
kill -TERM "$sealed"
wait "$sealed"
check "farm key: the service counts the unsealed request" "grep -q '[1-9][0-9]* without the farm key' '$out/sealed.txt'"

# 5. A service of farm 'workers' planning on a worker process of its own.
"${netns[@]}" "$sda" serve --lcm-url "$url" --farm-id workers --bind "tcp://127.0.0.1:*" --engine mujoco \
  > "$out/farmed.txt" 2> "$out/farmed.err.txt" &
farmed=$!
pids+=($farmed)
"${netns[@]}" "$build/apps/sda-worker/sda-worker" --lcm-url "$url" --farm-id workers --engine mujoco --threads 2 \
  > "$out/worker.txt" 2>&1 &
worker=$!
pids+=($worker)
farmed_listening() { grep -q 'requests on SDA_REQUEST' "$out/farmed.err.txt"; }
wait_until 30 "the farm's service to listen" farmed_listening
for i in 1 2; do
  "${netns[@]}" "$sda" request "$three" --lcm-url "$url" --farm-id workers --timeout 30 --json > "$out/farmed$i.json" \
    2> "$out/farmed$i.err.txt"
done
check "--bind: planned on the farm, the top carton first" \
  "json_check '$out/farmed1.json' 'r.status === \"planned\" && r.next_removal.object === \"top\" && r.simulations > 0'"
check "--bind: the second request reuses the first's outcomes" "json_check '$out/farmed2.json' 'r.reused > 0'"
kill -TERM "$worker"
wait "$worker"
check "--bind: the worker ran the service's jobs" "grep -q 'stopped after [1-9][0-9]* jobs run for 1 coordinator' '$out/worker.txt'"
kill -TERM "$farmed"
wait "$farmed"

# 6.
"${netns[@]}" env SDA_SERVICE_URL="$url" PYTHONPATH="$build/python" SDA_SOURCE_DIR="$root" \
  /usr/bin/python3 -m pytest -q -p no:cacheprovider "$root/tests/python/test_service_client.py" > "$out/python.txt" 2>&1
check "python: sdafarm.Client's tests pass with the service there" "[ $? -eq 0 ] && ! grep -q skipped '$out/python.txt'"

# 7.
kill -TERM "$service"
wait "$service"
check "SIGTERM: exit 0" "[ $? -eq 0 ]"
check "SIGTERM: it says what it answered" "grep -q 'answered [1-9][0-9]* requests' '$out/serve.txt'"
finish "$out"
