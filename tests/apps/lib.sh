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
