#!/usr/bin/env bash
# Identifiability (issue 6): `demcrete targets` makes E, nu, sigma_c, sigma_t and a 650 MPa
# hydrostatic curve with the paper's Table 1 on the 800-sphere sample of
# examples/calibration/; `demcrete calibrate` starts elsewhere (every parameter 20-50 %
# off) and must reproduce them: E, nu, sigma_c, sigma_t within 2 %, the curve within 3 %
# RMS of pressure. Then: run again, it resumes from its cache (no simulation) with the same
# bits, and a simulation killed on the way resumes from its checkpoint; calibrated.toml
# loads in `demcrete run`; the report loads; bad input is refused.
# (The lambda stage needs 3 % triaxial tests: the slower example scripts/identifiability.sh.)
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"
export OMP_WAIT_POLICY=passive

sed -n '/^\[pack\]/,/^mean_links/p' "$root/examples/calibration/truth.toml" > "$work/pack.toml"
# faster than the example: pressure at 200 GPa/s (both sides alike), a short triaxial test
# (its curve is not a target here)
tests='[tests.hydrostatic]\npressure_rate = "200 GPa/s"\n'
{ cat "$work/pack.toml"; printf '[material]\n'; printf "$tests"
  printf '[tests.triaxial]\naxial_strain_limit = 0.002\n'; } > "$work/truth.toml"
"$bin" targets "$work/truth.toml" --out "$work/targets" > /dev/null 2> "$work/targets.log" ||
  fail "targets failed: $(tail -3 "$work/targets.log")"
for f in targets.toml hydrostatic.csv triaxial.csv material.toml; do
  [ -s "$work/targets/$f" ] || fail "targets wrote no $f"
done

# the start of examples/calibration/identifiability.toml, the targets above, no triaxial
{
  cat "$work/pack.toml"
  sed -n '/^\[material\]/,/^lambda/p' "$root/examples/calibration/identifiability.toml"
  printf '[targets]\nfile = "targets/targets.toml"\nhydrostatic = "targets/hydrostatic.csv"\n'
  printf '[calibration]\nsensitivity_step = 0.05\n'
  printf "$tests"
} > "$work/cal.toml"
"$bin" calibrate "$work/cal.toml" --out "$work/cal" > "$work/stdout" 2> "$work/cal.log" ||
  fail "calibrate failed: $(tail -5 "$work/cal.log")"
grep -q 'calibrated.toml' "$work/stdout" || fail "no calibrated.toml path printed"
grep -q 'lambda stage skipped: no triaxial target curve' "$work/cal.log" ||
  fail "no message for the skipped lambda stage"
/usr/bin/python3 - "$work/cal/calibration.json" <<'PY' || fail "targets not reproduced"
import json, sys
j = json.load(open(sys.argv[1]))
for k in ("young", "poisson", "sigma_c", "sigma_t"):
    e = j["errors"][k]
    print(f"calibrate: {k} {100 * e:+.2f} %")
    assert abs(e) <= 0.02, k
rms = j["achieved"]["hydrostatic_rms"]
print(f"calibrate: hydrostatic RMS {100 * rms:.2f} %")
assert rms <= 0.03
stages = {s["name"]: s for s in j["stages"]}
assert stages["lambda"]["status"] == "skipped"
for name in ("elastic", "strength", "compaction"):
    s = stages[name]
    assert s["status"] == "done" and s["evaluations"], name
    assert len(s["sensitivity"]["matrix"]) >= 1, name
# the start was away from the truth: every free parameter moved
start, end = j["start_material"], j["calibrated_material"]
for s in stages.values():
    for k in s.get("free", []):
        assert abs(end[k] / start[k] - 1) > 0.01, k
PY
grep -E 'stage: |pass 1: ' "$work/cal.log"
cp "$work/cal/calibrated.toml" "$work/first.toml"
cp "$work/cal/calibration.json" "$work/first.json"

# run again: every simulation from the cache, the same result
"$bin" calibrate "$work/cal.toml" --out "$work/cal" > /dev/null 2> "$work/again.log" ||
  fail "second calibrate failed: $(tail -3 "$work/again.log")"
grep -E '\[[0-9.]+ s\]' "$work/again.log" && fail "the second calibration ran simulations"
grep -q '\[cached\]' "$work/again.log" || fail "no cached evaluations reported"
cmp -s "$work/first.toml" "$work/cal/calibrated.toml" || fail "calibrated.toml changed on resume"

# a simulation killed on the way resumes from its checkpoint: the same result
folder=$(dirname "$(ls "$work"/cal/evaluations/*/summary.json | head -1)")
rm "$folder/summary.json"
"$bin" run "$folder/config.toml" --out "$folder" --no-plot --stop-at-step 300 > /dev/null 2>&1
[ $? -eq 4 ] && [ -e "$folder/checkpoint" ] || fail "no checkpoint for the resume"
"$bin" calibrate "$work/cal.toml" --out "$work/cal" > /dev/null 2> "$work/resume.log" ||
  fail "third calibrate failed: $(tail -3 "$work/resume.log")"
grep -q "calibrate: $(basename "$folder") resumes from its checkpoint" "$work/resume.log" ||
  fail "the killed simulation did not resume: $(grep "$(basename "$folder")" "$work/resume.log")"
grep -q 'resumed from .*checkpoint at step 300' "$folder/run.log" || fail "no resume in its run.log"
cmp -s "$work/first.toml" "$work/cal/calibrated.toml" || fail "calibrated.toml changed on resume"

# calibrated.toml as the [material] of a run
{ tiny_pack; printf '[material]\nfile = "%s"\n[protocol]\ntype = "uniaxial-tension"\n[output]\nsnapshots = false\n' \
  "$work/cal/calibrated.toml"; } > "$work/run.toml"
"$bin" run "$work/run.toml" --out "$work/run" --no-plot > /dev/null 2> "$work/run.log" || fail "run failed: $(tail -3 "$work/run.log")"
t=$(grep -o 'tensile_strength = [0-9.e+-]*' "$work/cal/calibrated.toml" | cut -d' ' -f3)
grep -q "tensile_strength = $t" "$work/run/config.resolved.toml" ||
  fail "the run did not take tensile_strength $t from calibrated.toml"

report="$work/cal/report.html"
[ -s "$report" ] || fail "no report.html"
images=$(report_images "$report") || fail "$images"
[ "$images" -ge 6 ] || fail "report has $images images"

# bad input: one line naming the key, earlier results kept
sed 's|^file = "targets/targets.toml"|file = "targets/none.toml"|' "$work/cal.toml" > "$work/bad.toml"
expect_refused "$work/cal/calibrated.toml" "targets.file" "none.toml" "no such file" -- \
  "$bin" calibrate "$work/bad.toml" --out "$work/cal"
printf '[stages.strength]\nfree = ["alpha"]\n' >> "$work/cal.toml"
expect_refused "$work/cal/calibrated.toml" "stages.strength.free" "alpha" "allowed" -- \
  "$bin" calibrate "$work/cal.toml" --out "$work/cal"
echo "calibrate: ok"
