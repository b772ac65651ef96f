#!/usr/bin/env bash
# Tests `sda experiment` end to end on real Simbody (scene 1, the quickest): a 2-run experiment
# writes every output, the same seed repeats it exactly, and bad flags are refused by name.
set -uo pipefail
sda="$1"
root="$2"
source "$root/tests/apps/lib.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
scene="$root/scenes/logistics/scene1.yaml"

run() { "$sda" experiment "$scene" --runs 2 --pose-noise 0.003,1 --seed "$1" --workers 2 --quiet --out "$2" >"$2.txt" 2>&1; }
run 5 "$work/a"
check "exits 0" '[ $? -eq 0 ]'
for f in table1.md runs.csv experiment.json histogram_logistics-scene-1.svg; do
  check "writes $f" "[ -s '$work/a/$f' ]"
done
check "table has the paper's rows" "grep -q '^| mean first-ranked costs per node |' '$work/a/table1.md' && grep -q '^|  - object out of workspace |' '$work/a/table1.md'"
check "table records the command and versions" "grep -q 'sda experiment' '$work/a/table1.md' && grep -q 'Simbody 3.7' '$work/a/table1.md'"
check "csv has a header and one line per run" "[ \$(wc -l <'$work/a/runs.csv') -eq 3 ]"
check "svg bars count the runs" "[ \$(grep -o '<title>[0-9-]*: [0-9]*</title>' '$work/a/histogram_logistics-scene-1.svg' | sed 's/.*: \([0-9]*\)<.*/\1/' | paste -sd+ | bc) -eq 2 ]"
check "json parses and has both runs" "python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); assert len(r[\"runs\"])==2' '$work/a/experiment.json'"
# First-action agreement: the share of runs whose first removal is the most frequent one.
check "first-action agreement in the table and the json" "grep -qE '^\\| first-action agreement \\| (50|100)%' '$work/a/table1.md' && python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))[\"first_action_agreement\"][\"logistics-scene-1\"]; firsts=[x[\"first\"][0] for x in json.load(open(sys.argv[1]))[\"runs\"]]; assert r[\"share\"]==firsts.count(r[\"object\"])/2, r' '$work/a/experiment.json'"

# The same seed: the same runs, to the last digit, wall time aside (its column is the 22nd).
run 5 "$work/b"
check "same seed repeats every run" "diff <(cut -d, -f1-21 '$work/a/runs.csv') <(cut -d, -f1-21 '$work/b/runs.csv')"
run 6 "$work/c"
check "another seed perturbs differently" "! diff -q <(cut -d, -f3 '$work/a/runs.csv') <(cut -d, -f3 '$work/c/runs.csv') >/dev/null"

out="$("$sda" experiment "$scene" --runs 0 2>&1)"; code=$?
check "--runs 0 refused" "[ $code -eq 2 ] && grep -q 'runs and --workers must be at least 1' <<<'$out'"
out="$("$sda" experiment "$scene" --pose-noise 5 2>&1)"; code=$?
check "bad --pose-noise refused" "[ $code -eq 2 ] && grep -q 'pose-noise: expected POS,ROT' <<<'$out'"
out="$("$sda" experiment "$root/nope.yaml" 2>&1)"; code=$?
check "missing scene refused" "[ $code -eq 2 ] && grep -q 'nope.yaml' <<<'$out'"
finish "$work"
