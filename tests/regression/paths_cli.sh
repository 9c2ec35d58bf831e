#!/usr/bin/env bash
# Loading paths through `demcrete run` on a 300-sphere sample: a path of seating,
# oedometric loading and a repeated rest writes its stages' ends and cycles, and no
# analysis reads its seating stage as a hydrostatic test; its resolved config runs again to the same bits; a preset's resolved config lists
# its stages; a stage that never stops ends at max_steps with exit status 3, its results
# written and the log naming it; bad stages exit 2 with one line naming the stage.
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"

{ tiny_pack; cat <<'TOML'; } > "$work/path.toml"
[protocol]
type = "path"
[[protocol.stage]]
name = "seating"
axial = { stress = "2 MPa", stress_rate = "300 GPa/s" }
lateral = { stress = "2 MPa", stress_rate = "300 GPa/s" }
until = { stress_reached = true }
[[protocol.stage]]
name = "oedometric"
axial = { stress = "20 MPa", stress_rate = "300 GPa/s" }
lateral = { fixed = true }
until = { stress_reached = true }
[[protocol.stage]]
repeat = 2
[[protocol.stage.stages]]
name = "rest"
axial = { hold = true }
lateral = { fixed = true }
until = { steps = [200, 100] }
[simulation]
record_interval = 50
[output]
snapshots = false
TOML
"$bin" run "$work/path.toml" --out "$work/a" --threads 1 > "$work/stdout.json" 2> "$work/log" ||
  fail "the path run failed: $(tail -3 "$work/log")"
/usr/bin/python3 - "$work/a/summary.json" <<'PY' || fail "summary of the path"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["protocol"] == "path", s["protocol"]
names = [st["name"] for st in s["stages"]]
assert names == ["seating", "oedometric", "rest 1", "rest 2"], names
assert [st["stopped_by"] for st in s["stages"]] == ["stress reached", "stress reached", "steps",
                                                   "steps"]
assert [st["steps"] for st in s["stages"]][2:] == [200, 100]
assert [st.get("cycle") for st in s["stages"]] == [None, None, 1, 2]
assert s["analysed_stages"] == {}, s["analysed_stages"]
assert "p_reached" not in s and "young" not in s
end = s["stages"][1]["end"]
assert abs(end["s1"] - 20e6) <= 0.01 * 20e6, end["s1"]
assert end["eps2"] == s["stages"][0]["end"]["eps2"], "the oedometric lateral strain moved"
assert s["max_steps_reached"] is False
print("summary ok")
PY
for plot in stress_path stress_ratios; do
  [ -s "$work/a/plots/$plot.png" ] || fail "no plots/$plot.png"
done
grep -q 'stage 2/4 oedometric' "$work/log" || fail "no progress line naming the stage"
grep -q '^ *\[\[protocol.stage\]\]' "$work/a/config.resolved.toml" || fail "resolved: no stages"
"$bin" run "$work/a/config.resolved.toml" --out "$work/b" --threads 2 --no-plot > /dev/null 2>&1 ||
  fail "the resolved path did not run"
cmp -s "$work/a/curve.csv" "$work/b/curve.csv" || fail "resolved path: another curve"
hash() { grep '"state_hash"' "$1"; }
[ "$(hash "$work/a/summary.json")" = "$(hash "$work/b/summary.json")" ] || fail "state hash"

# a stage that never reaches its stop test: max_steps, exit status 3, results written
sed 's/^type = "path"/type = "path"\nmax_steps = 300/' "$work/path.toml" > "$work/capped.toml"
"$bin" run "$work/capped.toml" --out "$work/c" --threads 1 --no-plot > /dev/null 2> "$work/clog"
status=$?
[ "$status" -eq 3 ] || fail "max_steps: exit status $status, not 3"
grep -q '"max_steps_reached": true' "$work/c/summary.json" || fail "max_steps not in the summary"
grep -q '"stopped_by": "max_steps"' "$work/c/summary.json" || fail "the stage's stop"
[ -s "$work/c/curve.csv" ] || fail "max_steps: no curve.csv"
tail -1 "$work/clog" | grep -q 'stage 2/4 "oedometric" reached protocol.max_steps = 300' ||
  fail "log: $(tail -1 "$work/clog")"

# bad stages: one line naming the stage by number and name, exit 2, results untouched
bad() {  # bad SED-EXPRESSION FRAGMENT...
  local expression=$1
  shift
  sed "$expression" "$work/path.toml" > "$work/bad.toml"
  "$bin" run "$work/bad.toml" --out "$work/refused" > /dev/null 2>&1
  local status=$?
  [ "$status" -eq 2 ] || fail "a bad stage exited with $status, not 2"
  [ ! -e "$work/refused" ] || fail "a bad stage made its output folder"
  expect_refused "$work/a/curve.csv" "$@" -- "$bin" run "$work/bad.toml" --out "$work/a"
}
bad 's/^lateral = { fixed = true }$/lateral = { fixed = true, ratio = 0.5 }/' \
  'protocol stage 2 "oedometric"' 'fixed and ratio' 'exactly one'
bad 's/^axial = { hold = true }$/axial = { ratio = 0.4 }/' \
  'protocol stage 3 (repeat = 2, repetition 1), its stage 1 "rest"' 'axial.ratio = 0.4' \
  'not on the axial goal'
bad 's/^until = { steps = \[200, 100\] }$//' 'protocol stage 3 (repeat = 2, repetition 1)' \
  'until is missing'
bad 's/stress = "20 MPa"/stress = "-20 MPa"/' 'protocol stage 2 "oedometric"' \
  'axial.stress = "-20 MPa"' 'cannot pull'
bad 's/^until = { steps = \[200, 100\] }$/until = { steps = [200, 100], strain = 1 }/' \
  'protocol stage 3 (repeat = 2, repetition 1), its stage 1 "rest"' 'until.strain = 1' \
  'unknown key'
bad 's/^until = { steps = \[200, 100\] }$/until = { steps = [200, 100, 50] }/' \
  'protocol stage 3' 'until.steps = [ 200, 100, 50 ]' 'one value per repetition (2)'
bad 's/^lateral = { fixed = true }$/lateral = { removed = true }/' \
  'protocol stage 2 "oedometric"' 'lateral plates removed, the first stage has them' \
  'every stage or in none'
echo "paths: ok"
