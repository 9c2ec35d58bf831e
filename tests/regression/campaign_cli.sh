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
[ "$images" -eq 25 ] ||
  fail "report has $images images, 25 expected (sample, limit states, 2 triaxial overlays, 4 x 5, reference)"
for alt in "triaxial q-eps1" "triaxial p-ev"; do
  grep -q "alt='$alt'" "$report" || fail "report lacks the overlay '$alt'"
done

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

# threads follow the free cores: once a and b end, c (still running) is stopped at a
# checkpoint and goes on with both cores, to the bits of a run on one thread throughout
{ tiny_pack; cat <<'TOML'; } > "$work/grow.toml"
[output]
snapshots = false
[[test]]
name = "a"
[test.protocol]
type = "hydrostatic"
p_max = "5 MPa"
[[test]]
name = "b"
[test.protocol]
type = "hydrostatic"
p_max = "40 MPa"
pressure_rate = "20 GPa/s"
[[test]]
name = "c"
[test.protocol]
type = "triaxial"
confinement = "10 MPa"
strain_rate = "0.1 1/s"
axial_strain_limit = 0.01
TOML
"$bin" campaign "$work/grow.toml" --out "$work/grow" --jobs 2 > /dev/null 2> "$work/grow.log" ||
  fail "campaign grow: $(tail -3 "$work/grow.log")"
if [ "$(nproc)" -ge 2 ]; then
  all=$(( 2 * ($(nproc) / 2) ))  # two runs of cores / 2 threads each: c gets every one
  grep -Eq "campaign: c (goes on from its checkpoint|starts again) on $all threads" \
    "$work/grow.log" || fail "c did not get the freed cores: $(grep 'campaign: ' "$work/grow.log")"
  grep -q "\"threads_at_end\": $all" "$work/grow/campaign.json" ||
    fail "campaign.json: no threads_at_end $all"
fi
OMP_NUM_THREADS=1 "$bin" run "$work/grow/c/config.toml" --out "$work/c_alone" --threads 1 \
  --no-plot > /dev/null 2>&1 || fail "c alone failed"
cmp -s "$work/grow/c/curve.csv" "$work/c_alone/curve.csv" || fail "c grown: another curve"
[ "$(hash_of "$work/grow/c/summary.json")" = "$(hash_of "$work/c_alone/summary.json")" ] ||
  fail "c grown: another state_hash"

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
# tests_from: another campaign's [[test]] tables under this one's material; the tension
# test with the tensile rate law runs, and its material says so (its folder's config)
{ printf 'tests_from = "c.toml"\n'; tiny_pack
  printf '[material]\nfile = "calibrated.toml"\ntensile_rate_law = "mc2010"\n'
  printf '[output]\nsnapshots = false\n'; } > "$work/from.toml"
"$bin" campaign "$work/from.toml" --out "$work/from" --only tension > /dev/null 2> "$work/stderr" ||
  fail "tests_from campaign: $(tail -3 "$work/stderr")"
grep -q "tensile_rate_law = 'mc2010'" "$work/from/tension/config.resolved.toml" ||
  fail "tests_from: the tension test has no rate law"
[ ! -e "$work/from/hydrostatic/summary.json" ] || fail "tests_from: --only ran another test"
sed 's/^tests_from = .*/tests_from = "none.toml"/' "$work/from.toml" > "$work/bad4.toml"
"$bin" campaign "$work/bad4.toml" --out "$work/bad4" 2> "$work/stderr" && fail "tests_from none ran"
grep -q 'tests_from = ".*none.toml": no such file' "$work/stderr" ||
  fail "tests_from error: $(cat "$work/stderr")"
printf 'strain,stress\n0,0\n' > "$work/hydro_ref.csv"
"$bin" campaign "$work/c.toml" --out "$work/bad2" 2> "$work/stderr" && fail "bad reference ran"
grep -q 'test\[1\].reference = .*hydro_ref.csv": header "strain,stress"; allowed: .*ev,p' \
  "$work/stderr" || fail "reference error: $(cat "$work/stderr")"
# specimens of their own: a test's [test.pack], [test.material] and [test.specimen] replace
# the campaign's; two tests on the same [test.pack] share one sample, packed once; --only
# runs the tests named (the others' names, keys, samples and materials are read and
# checked, not run)
{ tiny_pack; cat <<'TOML'; } > "$work/own.toml"
[output]
snapshots = false
[[test]]
name = "prism"
protocol = { type = "hydrostatic", p_max = "5 MPa" }
[[test]]
name = "cyl_rigid"
protocol = { type = "hydrostatic", p_max = "5 MPa" }
pack = { shape = "cylinder", diameter = "20 mm", height = "40 mm", n_particles = 240, compacity = 0.55, seed = 2 }
material = { file = "calibrated.toml" }
[[test]]
name = "cyl_membrane"
protocol = { type = "hydrostatic", p_max = "5 MPa" }
pack = { shape = "cylinder", diameter = "20 mm", height = "40 mm", n_particles = 240, compacity = 0.55, seed = 2 }
specimen = { confinement = "membrane" }
[[test]]
name = "left_out"
protocol = { type = "hydrostatic", p_max = "5 MPa" }
pack = { n_particles = 200, box = ["20 mm", "40 mm", "20 mm"], compacity = 0.5, seed = 3 }
TOML
"$bin" campaign "$work/own.toml" --out "$work/own" --only prism,cyl_rigid,cyl_membrane \
  > /dev/null 2> "$work/own.log" || fail "campaign of own specimens: $(tail -3 "$work/own.log")"
[ ! -e "$work/own/left_out" ] || fail "left_out ran despite --only"
grep -q "$work/own/sample.sample" "$work/own/prism/config.resolved.toml" ||
  fail "prism did not run on the campaign's sample"
for t in cyl_rigid cyl_membrane; do
  grep -q "$work/own/sample_1.sample" "$work/own/$t/config.resolved.toml" ||
    fail "$t did not run on its own sample"
done
head -1 "$work/own/cyl_rigid/curve.csv" | grep -q 'wall_radius' || fail "cyl_rigid: no wall"
head -1 "$work/own/cyl_membrane/curve.csv" | grep -q 'membrane_radius' ||
  fail "cyl_membrane: no membrane"
head -1 "$work/own/cyl_membrane/curve.csv" | grep -q 'wall_radius' && fail "cyl_membrane: a wall"
grep -q '"material_file": ".*calibrated.toml"' "$work/own/campaign.json" ||
  fail "campaign.json: cyl_rigid's own material not listed"
grep -q 'cyl_rigid: material' "$work/own/report.html" || fail "report: cyl_rigid's material"
# --only leaves the sample files named as the whole list names them: left_out's own pack
# is sample_2 whether it runs or not, and nothing else takes that name
"$bin" campaign "$work/own.toml" --out "$work/own3" --only left_out > /dev/null 2>&1 ||
  fail "campaign --only left_out"
[ -e "$work/own3/sample_2.sample" ] && [ ! -e "$work/own3/sample_1.sample" ] ||
  fail "--only left_out: $(ls "$work/own3")"
# a membrane around a box is refused before anything runs
printf '[specimen]\nconfinement = "membrane"\n' | cat "$work/own.toml" - > "$work/boxmembrane.toml"
"$bin" campaign "$work/boxmembrane.toml" --out "$work/bm" --only prism 2> "$work/stderr" &&
  fail "a membrane around the box ran"
grep -q 'specimen.confinement = "membrane": the \[pack\] is no cylinder' "$work/stderr" ||
  fail "membrane error: $(cat "$work/stderr")"
[ ! -e "$work/bm/sample.sample" ] || fail "the sample was made before the membrane check"
head -1 "$work/own/prism/curve.csv" | grep -q 'wall_radius' && fail "prism: a wall"
[ "$(ls "$work/own"/sample*.sample | wc -l)" -eq 2 ] || fail "not two samples: $(ls "$work/own")"
grep -q '^tensile_strength = 5000000' "$work/own/cyl_rigid/config.resolved.toml" ||
  fail "cyl_rigid did not take its own [material]"
grep -q '^tensile_strength = 5000000' "$work/own/prism/config.resolved.toml" &&
  fail "prism took cyl_rigid's [material]"
grep -q "confinement = .membrane." "$work/own/cyl_membrane/config.resolved.toml" ||
  fail "cyl_membrane: no membrane in its config"
grep -q "confinement = .membrane." "$work/own/cyl_rigid/config.resolved.toml" &&
  fail "cyl_rigid took the membrane"
"$bin" campaign "$work/own.toml" --out "$work/own2" --only nosuch 2> "$work/stderr" &&
  fail "--only nosuch ran"
grep -q 'campaign --only: no test "nosuch"' "$work/stderr" || fail "--only error: $(cat "$work/stderr")"
echo "campaign: ok"
