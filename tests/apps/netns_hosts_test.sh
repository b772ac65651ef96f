#!/usr/bin/env bash
# Tests scripts/netns-hosts: three namespaced hosts on a bridge (LCM ttl=1, ZeroMQ over TCP)
# plan the three cartons as `sda plan` does, with work done on both worker hosts. Skipped (77)
# without root or iproute2.
set -uo pipefail
root="$1"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
require_netns
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
timeout 300 "$root/scripts/netns-hosts" --out "$out" "$root/scenes/examples/three_cartons.yaml" > "$out/stdout.txt" 2>&1
code=$?
check "exit code 0" "[ $code -eq 0 ]"
check "plan top → middle → bottom" "grep -q 'best sequence top → middle → bottom' '$out/plan.txt'"
check "coordinator on host 1" "grep -q 'work at tcp://10.200.0.1:5555' '$out/coordinator.txt'"
for h in host2 host3; do
  check "$h did work" "grep -Eq 'stopped after [1-9][0-9]* jobs' '$out/worker-$h.txt'"
done
check "log recorded on host 1 holds the plan" "grep -a -q SDA_PLAN '$out/farm.lcmlog'"
check "no namespace left" "! ip netns list | grep -q 'sda-h[123]-'"
finish "$out"
