# Helpers for the shell tests, sourced by them.

failures=0
# check NAME CONDITION: evaluates CONDITION, prints ok/FAIL NAME, counts failures.
check() {
  if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; failures=$((failures + 1)); fi
}

# Exits 77 (ctest: skipped) unless this process can make network namespaces.
require_netns() {
  [ "$(id -u)" -eq 0 ] && command -v ip >/dev/null || { echo "skipped: needs root and iproute2"; exit 77; }
}

# On failure, prints every .txt under the given folders and exits 1.
finish() {
  [ "$failures" -eq 0 ] && return 0
  for dir in "$@"; do for f in "$dir"/*.txt; do [ -f "$f" ] && { echo "== $f"; cat "$f"; }; done; done
  exit 1
}

# Sets up a farm test: $out (a temporary folder), $ns (a fresh network namespace with loopback up
# and a multicast route, so LCM multicast stays inside it), $url (LCM inside it), and $pids,
# whose processes are killed, with the namespace and $out removed, on exit (SDA_KEEP=1 keeps $out).
setup_netns_farm() {
  out="$(mktemp -d)"
  ns="sda-$1-$$"
  url="udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"
  pids=()
  trap cleanup_netns_farm EXIT
  ip netns add "$ns" && ip -n "$ns" link set lo up && ip -n "$ns" route add 224.0.0.0/4 dev lo || exit 1
}
cleanup_netns_farm() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  wait 2>/dev/null
  ip netns del "$ns" 2>/dev/null
  if [ -n "${SDA_KEEP:-}" ]; then echo "kept $out"; else rm -rf "$out"; fi
}

# plan_of REPORT: the plan in a JSON report, one line per ranked sequence: its order, its cost
# and every step's four costs, as the report wrote them (full precision). Empty if unreadable.
plan_of() {
  node -e '
    const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
    for (const s of r.ranked)
      console.log(JSON.stringify([s.order, s.cost, s.steps.map((t) => [t.object, t.status, t.costs])]));
  ' "$1" 2>/dev/null
}
# same_plan A B: both reports hold a plan, and the same one, order and costs exactly.
same_plan() {
  local a b
  a="$(plan_of "$1")"
  b="$(plan_of "$2")"
  [ -n "$a" ] && [ "$a" = "$b" ]
}

# wait_until SECONDS DESCRIPTION COMMAND...: polls COMMAND every 50 ms until it succeeds; after
# SECONDS says what it waited for and returns 1.
wait_until() {
  local seconds="$1" what="$2"
  shift 2
  local tries=$((seconds * 20))
  for _ in $(seq 1 "$tries"); do "$@" && return 0; sleep 0.05; done
  echo "gave up after $seconds s waiting for $what"
  return 1
}
