#!/usr/bin/env bash
# scripts/spy under Xvfb against a worker in a network namespace the test makes (skipped, 77,
# without root, iproute2 or the X tools): the spy lists SDA_HEARTBEAT as sda's heartbeat_t, and a
# decoded field can be read. The test double-clicks the channel, screenshots the message view,
# and reads it back with OCR: the worker's id and engine.
set -uo pipefail
root="$1"
build="$2"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
require_netns
for tool in xvfb-run xdotool import convert tesseract java; do
  command -v "$tool" > /dev/null || { echo "skipped: $tool is missing"; exit 77; }
done
setup_netns_farm spy
netns=(ip netns exec "$ns")
"${netns[@]}" "$build/apps/sda-worker/sda-worker" --lcm-url "$url" --threads 1 --worker-id spy-test-worker \
  > "$out/worker.txt" 2>&1 &
pids+=($!)
# Inside one X server: start the spy, wait until its channel list shows the heartbeat channel
# (read back by OCR), open the channel's message view, and wait until it shows heartbeat_t's
# fields. Conditions under deadlines, not sleeps.
"${netns[@]}" env SDA_BUILD_DIR="$build" xvfb-run -a -s "-screen 0 1280x800x24" sh -c '
  root="$1" url="$2" out="$3"
  "$root/scripts/spy" --lcm-url "$url" > "$out/spy.txt" 2>&1 &
  spy=$!
  shows() {  # shows TEXT: the screen, read by OCR, holds TEXT; the screenshot stays in screen.png
    import -window root "$out/screen.png" 2> /dev/null &&
      convert "$out/screen.png" -crop 650x280+0+0 -resize 300% -colorspace Gray "$out/view.png" 2> /dev/null &&
      tesseract "$out/view.png" "$out/view" > /dev/null 2>&1 && grep -q "$1" "$out/view.txt"
  }
  deadline=$(($(date +%s) + 40))
  until shows SDA_HEARTBEAT; do [ "$(date +%s)" -lt "$deadline" ] || break; done
  for attempt in 1 2; do  # a double-click lost while the list redraws is given once more
    xdotool mousemove 80 27 click --repeat 2 --delay 100 1
    deadline=$(($(date +%s) + 10))
    until shows threads; do [ "$(date +%s)" -lt "$deadline" ] || break; done
    grep -q threads "$out/view.txt" 2> /dev/null && break
  done
  kill $spy' sh "$root" "$url" "$out"
check "the spy found our types" "grep -Eq 'Found 1[0-9] LCM types' '$out/spy.txt'"
check "no Java error" "! grep -Eq 'Exception|Unrecognized option' '$out/spy.txt'"
check "the message view shows heartbeat_t's fields" "grep -q 'threads' '$out/view.txt' && grep -q 'engine' '$out/view.txt'"
check "a decoded field: the worker's id" "grep -q 'spy-test-worker' '$out/view.txt'"
check "a decoded field: its engine" "grep -q 'simbody' '$out/view.txt'"
finish "$out"
