#!/usr/bin/env bash
# The plan page in a real browser: plans the three cartons with trajectories, writes the page with
# `sda view` and the tree with `sda tree`, then drives the page in headless Chromium.
set -uo pipefail
sda="$1"
root="$2"
source "$root/tests/apps/lib.sh"
[ -x /usr/bin/chromium ] && [ -d "$root/web/node_modules/playwright-core" ] || {
  echo "skipped: needs Debian's chromium and web/node_modules (scripts/setup installs both)"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$sda" plan "$root/scenes/examples/three_cartons.yaml" --workers 2 --quiet --record-trajectories \
  --report "$work/report.json" >"$work/plan.txt" 2>&1
check "plan with trajectories" '[ $? -eq 0 ] && grep -q "\"trajectory\"" "$work/report.json"'
"$sda" view "$work/report.json" -o "$work/plan.html" >"$work/view.txt" 2>&1
check "sda view writes the page" '[ -s "$work/plan.html" ]'
check "the page fetches nothing: no http(s) URL in src or href" '! grep -qE "(src|href)=\"https?:" "$work/plan.html"'
"$sda" tree "$work/report.json" >"$work/tree.dot" 2>"$work/tree.txt"
check "sda tree prints DOT" 'head -3 "$work/tree.dot" | grep -q "^digraph search"'
check "the chosen path is bold" 'grep -q "\"root/top/middle\" \[.*penwidth=3" "$work/tree.dot"'
if command -v dot >/dev/null; then check "graphviz reads it" 'dot -Tsvg "$work/tree.dot" -o /dev/null'; fi
"$sda" view "$work/tree.txt" -o "$work/bad.html" >"$work/bad.txt" 2>&1
check "a non-report is refused by name" '[ $? -eq 2 ] && grep -q "not JSON" "$work/bad.txt"'
SDA_WEB_DIR="$root/web" timeout 120 node "$root/tests/browser/view_test.mjs" "$work/plan.html" "$work/report.json" \
  "${SDA_SCREENSHOT:-$work/screenshot.png}" >"$work/browser.txt" 2>&1
check "the page in headless chromium" '[ $? -eq 0 ]'
cat "$work/browser.txt"
# A generated pile that no order empties with infinite drops (MuJoCo, seed 5: sda_cli_test.sh),
# and the same pile with finite drops, where a carton falls out of the door on the best order.
"$sda" scene generate --objects 5 --seed 5 -o "$work/stuck.yaml" >/dev/null 2>&1
for drops in infinite finite; do
  "$sda" plan "$work/stuck.yaml" --engine mujoco --drops "$drops" --workers 2 --quiet --html "$work/$drops.html" \
    --report "$work/$drops.json" >"$work/$drops.txt" 2>&1
  SDA_WEB_DIR="$root/web" timeout 120 node "$root/tests/browser/view_test.mjs" "$work/$drops.html" "$work/$drops.json" \
    "$work/$drops.png" >"$work/browser-$drops.txt" 2>&1
  check "the page of a plan with $drops drops" '[ $? -eq 0 ]'
  cat "$work/browser-$drops.txt"
done
check "the infinite-drops page shows a partial plan" 'grep -q "ok   every object left is listed" "$work/browser-infinite.txt"'
check "the finite-drops page names a fall" 'grep -q "ok   what fell out is gone" "$work/browser-finite.txt"'
finish "$work"
