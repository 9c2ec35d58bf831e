#!/usr/bin/env bash
# `demcrete campaign` end to end on a 300-sphere sample: three preset tests (one with a
# reference curve) and a loading path run from one saved sample as parallel processes;
# report.html holds every test's plots and stages, the limit states with the loading paths
# and the reference beside the simulation, and every image loads in headless Chromium (and
# decodes without it); run again, a killed run resumes from its checkpoint; bad campaigns
# are refused before anything runs.
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"

printf '# a calibrate result\n[material]\ntensile_strength = "5 MPa"\n' > "$work/calibrated.toml"
{ tiny_pack; cat <<'TOML'; } > "$work/c.toml"
[material]
file = "calibrated.toml"
[simulation]
record_interval = 20
[output]
snapshots = false
[[test]]
name = "tension"
role = "calibration"
[test.protocol]
type = "uniaxial-tension"
strain_rate = "2 1/s"
[[test]]
name = "hydrostatic"
reference = "hydro_ref.csv"
[test.protocol]
type = "hydrostatic"
p_max = "50 MPa"
pressure_rate = "200 GPa/s"
[[test]]
name = "triaxial_10"
role = "prediction"
[test.protocol]
type = "triaxial"
confinement = "10 MPa"
axial_strain_limit = 0.003
[[test]]
name = "oedometric"
protocol_from = "oedometric.toml"
TOML
# a path's [protocol], taken from a run config of its own
cat > "$work/oedometric.toml" <<'TOML'
[protocol]
type = "path"
[[protocol.stage]]
name = "seating"
axial = { stress = "2 MPa", stress_rate = "300 GPa/s" }
lateral = { stress = "2 MPa", stress_rate = "300 GPa/s" }
until = { stress_reached = true }
[[protocol.stage]]
name = "oedometric loading"
axial = { stress = "20 MPa", stress_rate = "300 GPa/s" }
lateral = { fixed = true }
until = { stress_reached = true }
TOML
printf '# hydrostatic: p versus ev\nev,p\n0.000,0\n0.004,20e6\n0.008,50e6\n' > "$work/hydro_ref.csv"
"$bin" campaign "$work/c.toml" --out "$work/out" > "$work/stdout" 2> "$work/log" ||
  fail "campaign failed: $(tail -5 "$work/log")"
grep -q 'report.html' "$work/stdout" || fail "no report path printed"
for t in tension hydrostatic triaxial_10 oedometric; do
  [ -s "$work/out/$t/summary.json" ] || fail "$t: no summary"
  grep -q "$work/out/sample.sample" "$work/out/$t/config.resolved.toml" ||
    fail "$t did not run on the campaign's sample"
  [ -s "$work/out/$t/plots/stress_strain.png" ] || fail "$t: no plots"
done
[ "$(grep -c 'started' "$work/log")" -eq 4 ] || fail "not 4 runs started"
grep -q '^tensile_strength = 5000000' "$work/out/tension/config.resolved.toml" ||
  fail "the tests did not take the [material] of calibrated.toml"
report="$work/out/report.html"
for text in "Local parameters" "Limit states" "Sample" "isotropy" "interaction_range" "tension" \
  "triaxial_10" "oedometric loading" "stopped by" ">path<"; do
  grep -q "$text" "$report" || fail "report lacks '$text'"
done
grep -q "alt='reference'" "$report" || fail "report lacks the reference plot"
for group in "Results: calibration" "Results: prediction" "Results: tests" "calibrated.toml"; do
  grep -q "$group" "$report" || fail "report lacks '$group'"
done
images=$(report_images "$report") || fail "$images"
[ "$images" -eq 23 ] || fail "report has $images images, 23 expected (sample, limit states, 4 x 5, reference)"

# run again after an interruption: a killed run resumes from its checkpoint, to the same
# curve; one whose checkpoint belongs to another config starts again, and so does one whose
# curve.csv went since its checkpoint (its resume would fail)
cp "$work/out/tension/curve.csv" "$work/tension.curve"
cp "$work/out/hydrostatic/curve.csv" "$work/hydrostatic.curve"
cp "$work/out/triaxial_10/curve.csv" "$work/triaxial.curve"
"$bin" run "$work/out/triaxial_10/config.toml" --out "$work/out/triaxial_10" --no-plot \
  --stop-at-step 300 > /dev/null 2>&1
[ $? -eq 4 ] || fail "no planned stop in triaxial_10"
rm "$work/out/triaxial_10/curve.csv"
"$bin" run "$work/out/tension/config.toml" --out "$work/out/tension" --no-plot \
  --stop-at-step 700 > /dev/null 2>&1
[ $? -eq 4 ] || fail "no planned stop in tension"
"$bin" run "$work/out/triaxial_10/config.toml" --out "$work/out/hydrostatic" --no-plot \
  --stop-at-step 100 > /dev/null 2>&1
"$bin" campaign "$work/c.toml" --out "$work/out" > /dev/null 2> "$work/again.log" ||
  fail "campaign again: $(tail -3 "$work/again.log")"
grep -q 'campaign: tension resumes from its checkpoint at step 700' "$work/again.log" ||
  fail "tension did not resume: $(grep tension "$work/again.log")"
grep -q 'campaign: hydrostatic starts again: its checkpoint is of no use (.*written for another config' \
  "$work/again.log" || fail "hydrostatic: $(grep hydrostatic "$work/again.log")"
cmp -s "$work/tension.curve" "$work/out/tension/curve.csv" || fail "resumed tension: another curve"
cmp -s "$work/hydrostatic.curve" "$work/out/hydrostatic/curve.csv" || fail "hydrostatic: another curve"
grep -q 'campaign: triaxial_10 starts again: its checkpoint is of no use (.*curve.csv: cannot open it' \
  "$work/again.log" || fail "triaxial_10: $(grep triaxial_10 "$work/again.log")"
cmp -s "$work/triaxial.curve" "$work/out/triaxial_10/curve.csv" || fail "triaxial_10: another curve"

# refused before anything runs: a bad protocol key names the test
sed 's/^confinement = .*/confinement = "10 mm"/' "$work/c.toml" > "$work/bad.toml"
"$bin" campaign "$work/bad.toml" --out "$work/bad" 2> "$work/stderr" && fail "bad campaign ran"
grep -q 'test\[2\] "triaxial_10": protocol.confinement = "10 mm"' "$work/stderr" ||
  fail "error: $(cat "$work/stderr")"
[ ! -e "$work/bad/tension/summary.json" ] || fail "a test ran before the check"
[ ! -e "$work/bad/sample.sample" ] || fail "the sample was made before the check"
printf '[[test]]\nname = "again"\nprotocol_from = "oedometric.toml"\n[test.protocol]\ntype = "hydrostatic"\n' |
  cat "$work/c.toml" - > "$work/bad3.toml"
"$bin" campaign "$work/bad3.toml" --out "$work/bad3" 2> "$work/stderr" && fail "two protocols ran"
grep -q 'test\[4\].protocol_from = .*oedometric.toml": given beside \[test.protocol\]' \
  "$work/stderr" || fail "protocol_from error: $(cat "$work/stderr")"
printf 'strain,stress\n0,0\n' > "$work/hydro_ref.csv"
"$bin" campaign "$work/c.toml" --out "$work/bad2" 2> "$work/stderr" && fail "bad reference ran"
grep -q 'test\[1\].reference = .*hydro_ref.csv": header "strain,stress"; allowed: .*ev,p' \
  "$work/stderr" || fail "reference error: $(cat "$work/stderr")"
echo "campaign: ok"
