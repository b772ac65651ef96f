#!/usr/bin/env bash
# Tests the `sda` command line: exit codes and messages of `sda scene check` and of bad usage.
set -uo pipefail
sda="$1"
root="$2"
failures=0
expect() {  # expect NAME EXIT_CODE PATTERN -- COMMAND...
  local name="$1" code="$2" pattern="$3"
  shift 4
  local out
  out="$("$@" 2>&1)"
  local got=$?
  if [ "$got" -ne "$code" ] || ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL $name: exit $got (want $code), output:"
    echo "$out" | sed 's/^/    /'
    failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}
expect valid-scene 0 "^OK$" -- "$sda" scene check "$root/scenes/examples/three_cartons.yaml"
expect summary-lists-objects 0 "middle +box 0.400 x 0.300 x 0.300 +3.000" -- "$sda" scene check "$root/scenes/examples/three_cartons.yaml"
expect bad-scene-key 1 "bad_scene.yaml:7: objects\[1\].mas: unknown key" -- "$sda" scene check "$root/tests/data/bad_scene.yaml"
expect bad-scene-mass 1 "objects\[0\].mass: must be positive \(got -1\)" -- "$sda" scene check "$root/tests/data/bad_scene.yaml"
expect bad-scene-count 1 "3 problem\(s\); scene not usable" -- "$sda" scene check "$root/tests/data/bad_scene.yaml"
expect missing-file 1 "nope.yaml: cannot be read" -- "$sda" scene check "$root/nope.yaml"
expect no-command 2 "usage: sda COMMAND" -- "$sda"
expect unknown-command 2 "unknown command 'fly'" -- "$sda" fly
expect unknown-flag 2 "unrecognised option|unrecognized option" -- "$sda" scene check --frobnicate x.yaml
expect help 0 "validate scene files" -- "$sda" scene --help
expect predict-top-accepted 0 "verdict +accepted" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active top
expect predict-json 1 '"status": "out_of_workspace"' -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active bottom --json
expect predict-unknown-object 2 "the scene has no object 'lid'" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active lid
expect predict-bad-cost 2 "unknown cost 'volume'" -- "$sda" predict "$root/scenes/examples/three_cartons.yaml" --active top --cost volume
report="$(mktemp)"
expect plan-three-cartons 0 "best sequence top → middle → bottom" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --workers 2 --report "$report"
expect plan-report-json 0 '"order": \[' -- cat "$report"
expect plan-report-versions 0 '"simbody": "3.7' -- cat "$report"
expect plan-bad-search 2 "--search must be best or paper" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --search greedy
expect plan-bad-workers 2 "workers must be at least 1" -- "$sda" plan "$root/scenes/examples/three_cartons.yaml" --workers 0
rm -f "$report"
[ "$failures" -eq 0 ] || exit 1
