#!/usr/bin/env bash
# Runs the README's command blocks as a newcomer types them, so that a command that stops
# working as written fails the suite: in a scratch folder whose scripts/ and scenes/ are the
# checkout's (what the commands write stays out of the checkout), with the long ones made small
# (the substitutions below), and the farm block inside a network namespace made here, where
# LCM's default multicast stays. Skipped without root (the namespace).
#   readme_test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build="$1"
root="$2"
source "$root/tests/apps/lib.sh"
require_netns
setup_netns_farm readme
ln -s "$root/scripts" "$out/scripts"
ln -s "$root/scenes" "$out/scenes"
export SDA_BUILD_DIR="$build"
cd "$out" || exit 1

# The README's ```sh blocks, one file each, comments kept (bash ignores them).
awk -v dir="$out" '/^```sh/ { n++; f = sprintf("%s/block_%d.sh", dir, n); inside = 1; next }
  /^```/ { inside = 0; next } inside { print > f }' "$root/README.md"
# A command made small keeps its flags but runs for seconds: the same code paths.
small() { sed -e 's/--piles [45]0/--piles 1/' -e 's/--objects 6-10/--objects 4/' -e 's/--objects 5-6/--objects 3/' -e 's/--threads 8/--threads 1/'; }

# A farm block: every line as typed, inside the namespace with LCM's own default URL (and,
# given a third argument, scripts/ on PATH, as docs/farm.md says to). The workers and the
# coordinator run side by side until the coordinator has its plan.
run_farm_block() {
  local block="$1" name="$2" coordinator="" line code
  local path="$PATH"
  [ $# -gt 2 ] && path="$out/scripts:$PATH"
  rm -f "$out/plan.json"
  local inside=(ip netns exec "$ns" env -u LCM_DEFAULT_URL PATH="$path")
  while IFS= read -r line; do
    line="$(small <<<"$line")"
    case "$line" in
      "" | \#*) ;;
      *sda-worker*)
        "${inside[@]}" bash -c "exec $line" > "$out/$name-worker.txt" 2>&1 &
        pids+=($!) ;;
      *sda-coordinator*)
        "${inside[@]}" bash -c "exec $line" > "$out/$name-coordinator.txt" 2>&1 &
        coordinator=$!
        pids+=($!) ;;
      *) check "$name: $line" "$(printf '%q ' "${inside[@]}") bash -c '$line' > '$out/$name-step.txt' 2>&1" ;;
    esac
  done < "$block"
  check "$name: the coordinator was started" "[ -n '$coordinator' ]"
  [ -n "$coordinator" ] || return
  wait_until 300 "the coordinator of $name to finish" bash -c "! kill -0 $coordinator 2>/dev/null"
  wait "$coordinator"
  code=$?
  check "$name: the coordinator's plan (exit $code)" "[ $code -eq 0 ] && grep -q '\"ranked\"' '$out/plan.json'"
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
}

blocks=0
for block in "$out"/block_*.sh; do
  blocks=$((blocks + 1))
  if grep -q "sda-coordinator" "$block"; then
    run_farm_block "$block" readme-farm
  else
    while IFS= read -r line; do
      case "$line" in
        "" | \#*) continue ;;
        ./scripts/test*) echo "skip $line (this suite)"; continue ;;
      esac
      line="$(small <<<"$line")"
      check "readme: $line" "bash -c '$line' > '$out/step.txt' 2>&1 || { cat '$out/step.txt'; false; }"
    done < "$block"
  fi
done
# docs/farm.md's first block, typed with scripts/ on PATH.
sed -n '/^```sh/,/^```$/p' "$root/docs/farm.md" | sed '1d;/^```$/,$d' > "$out/farm_md.sh"
check "docs/farm.md: its first block names the programs" "grep -q sda-coordinator '$out/farm_md.sh'"
run_farm_block "$out/farm_md.sh" farm.md with-scripts-on-path
check "readme: its command blocks were found" "[ $blocks -ge 3 ]"
finish "$out"
