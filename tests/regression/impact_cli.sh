#!/usr/bin/env bash
# The impact test as the README's tour runs it (examples/impact/quick_shot.toml): the
# projectile perforates the slab, summary.json's impact holds the shot's results, the
# energy balance closes, curve.csv has the projectile's columns, the plots and ParaView
# files are there and load; bad shots exit 2 with one line naming the key.
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"

"$bin" run "$root/examples/impact/quick_shot.toml" --out "$work/a" > /dev/null 2> "$work/log" ||
  fail "the quick shot failed: $(tail -3 "$work/log")"
/usr/bin/python3 - "$work/a" <<'PY' || fail "summary of the quick shot"
import csv, json, os, sys
folder = sys.argv[1]
s = json.load(open(os.path.join(folder, "summary.json")))
i = s["impact"]
assert s["protocol"] == "impact", s["protocol"]
assert i["stopped_by"] == "projectile exit" and i["perforated"], i["stopped_by"]
assert 0 < i["residual_velocity"] < i["striking_velocity"] == 606, i["residual_velocity"]
assert i["travel_per_step"] <= 0.05 * (1 + 1e-12), i["travel_per_step"]
assert s["damping"]["kind"] == "none", s["damping"]
assert abs(s["energy"]["relative_error_highest"]) < 0.01, s["energy"]
assert sum(i["broken_links_by_depth"]["counts"]) == i["broken_links_by_depth"]["total"] > 0
with open(os.path.join(folder, "curve.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
assert float(rows[0]["projectile_vy"]) == -606 and float(rows[-1]["projectile_vy"]) < 0
for name in ("projectile", "energy", "section", "states", "overview"):
    assert os.path.getsize(os.path.join(folder, "plots", name + ".png")) > 10000, name
PY
grep -qE "^type = ['\"]impact" "$work/a/config.resolved.toml" || fail "resolved config"
# the resolved config runs again to the same bits
"$bin" run "$work/a/config.resolved.toml" --out "$work/b" --no-plot > /dev/null 2>&1 ||
  fail "the resolved config did not run"
[ "$(grep state_hash "$work/a/summary.json")" = "$(grep state_hash "$work/b/summary.json")" ] ||
  fail "the resolved config gave other bits"
if /usr/bin/python3 -c 'import paraview.simple' 2> /dev/null; then
  /usr/bin/python3 "$root/tests/regression/vtk_check.py" "$work/a" > "$work/vtk.log" 2>&1 ||
    fail "ParaView: $(tail -2 "$work/vtk.log")"
fi
DEMCRETE_VTK_READER=xml /usr/bin/python3 "$root/tests/regression/vtk_check.py" "$work/a" \
  > "$work/vtk.log" 2>&1 || fail "VTK files: $(cat "$work/vtk.log")"

# a campaign of shots (as examples/impact/hanchak_campaign.toml, on a small slab): its report
# has the impact table and the residual against the striking velocity, every image loads,
# and ballistic.json holds the shots with the data's fit
{
  printf '[pack]\nn_particles = 800\nbox = ["60 mm", "20 mm", "60 mm"]\nradius_ratio = 2\n'
  printf 'compacity = 0.58\nseed = 3\n[output]\nsnapshot_interval = 1000\n'
  for v in 60 400; do
    printf '[[test]]\nname = "v%s"\n[test.protocol]\ntype = "impact"\nvelocity = "%s m/s"\n' $v $v
    # the free 100 g slab takes the slow shot's plug along at 23 m/s: stopped, for a slab
    # that light, is under half the striking speed
    [ $v = 60 ] && printf 'stopped_fraction = 0.5\n'
    printf 'duration = "0.6 ms"\nprojectile = { crh = 2, diameter = "10 mm", '
    printf 'shank_length = "20 mm", mass = "20 g" }\n'
  done
} > "$work/shots.toml"
"$bin" campaign "$work/shots.toml" --out "$work/shots" > /dev/null 2> "$work/log" ||
  fail "the campaign of shots failed: $(tail -3 "$work/log")"
/usr/bin/python3 - "$work/shots" <<'PY' || fail "ballistic.json of the campaign"
import json, os, sys
b = json.load(open(os.path.join(sys.argv[1], "ballistic.json")))
names = [s["name"] for s in b["shots"]]
assert names == ["v60", "v400"], names
slow, fast = b["shots"]
assert slow["outcome"] == "stopped" and slow["residual_velocity"] == 0, slow
assert fast["perforated"] and 0 < fast["residual_velocity"] < 400, fast
# two shots fix a = 1 and p = 2: Vbl = sqrt(Vs^2 - Vr^2) of the one through
f = b["fit"]
assert (f["a"], f["p"], f["free"]) == (1.0, 2.0, "none"), f
assert abs(f["vbl"] - (400**2 - fast["residual_velocity"]**2) ** 0.5) < 0.01, f
assert b["bracket"] == [60, 400], b["bracket"]
assert abs(b["data_fit"]["vbl"] - 346) < 1, b["data_fit"]
PY
grep -q "<h2>Impact</h2>" "$work/shots/report.html" || fail "the report has no impact section"
grep -q "a = 1, p = 2: one shot through" "$work/shots/report.html" ||
  fail "the report does not say what its fit held"
images=$(report_images "$work/shots/report.html") || fail "$images"
# 4 a shot, the fit and the sample's histograms
[ "$images" -eq 10 ] || fail "the campaign's report embeds $images images, not 10"

# bad shots: one line, exit 2
refuse() {
  local from=$1 to=$2 fragment=$3
  sed "s|$from|$to|" "$root/examples/impact/quick_shot.toml" > "$work/bad.toml"
  "$bin" run "$work/bad.toml" --out "$work/bad" > /dev/null 2> "$work/stderr"
  local status=$?
  [ "$status" = 2 ] || fail "$to: exit status $status, not 2"
  [ "$(wc -l < "$work/stderr")" -eq 1 ] || fail "$to: not one line: $(cat "$work/stderr")"
  grep -qF -- "$fragment" "$work/stderr" || fail "$to: lacks '$fragment': $(cat "$work/stderr")"
}
refuse 'velocity = "606 m/s"' 'velocity = "-606 m/s"' 'protocol.velocity = "-606 m/s"'
refuse 'mass = "0.50 kg"' 'mass = "0 kg"' 'protocol.projectile.mass = "0 kg"'
refuse 'crh = 3.0' 'crh = 0.4' 'protocol.projectile.crh = 0.4'
refuse 'duration = "0.6 ms"' 'duration = "1 us"' 'protocol.duration'
refuse 'face = "y_hi"' 'face = "y_hi"\nangle = 88\nstandoff = 0' 'overlaps'
echo "impact cli: ok"
