#!/usr/bin/env bash
# `demcrete pack` end to end: the small example generates a sample and its report, the same
# config gives the same file, export and import round trip, bad configs exit 2 with a
# one-line error naming the key, and a failed run leaves an existing output untouched; the
# experiments' cylinder packs with its shape in the file and a compacity profile in the
# report, and a box key beside shape = "cylinder" is refused.
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"

# generate, with the report on stdout
"$bin" pack "$root/examples/pack/small.toml" --out "$work/a.sample" --export-text "$work/a.txt" \
  > "$work/report.json" || fail "the small example did not run"
for key in n_particles compacity r_min r_max r_mean interaction_range mean_links isotropy \
  radius_histogram orientation_histogram generation_seconds; do
  grep -q "\"$key\":" "$work/report.json" || fail "report has no $key"
done
grep -q '"n_particles": 2000,' "$work/report.json" || fail "report: n_particles"
grep -q '"compacity": 0.5[89]' "$work/report.json" || fail "report: compacity"
grep -q '"max_wall_overlap": 0.0,' "$work/report.json" || fail "a sphere crosses a wall"
head -1 "$work/a.sample" | grep -qx 'demcrete-sample 1' || fail "sample header"
tail -1 "$work/a.sample" | grep -qx 'end' || fail "sample end marker"
[ "$(wc -l < "$work/a.sample")" -eq 2005 ] || fail "sample has $(wc -l < "$work/a.sample") lines"
[ "$(wc -l < "$work/a.txt")" -eq 2000 ] || fail "export has $(wc -l < "$work/a.txt") lines"

# reproducible: the same config gives the same bits
"$bin" pack "$root/examples/pack/small.toml" --out "$work/b.sample" > /dev/null ||
  fail "second run"
cmp -s "$work/a.sample" "$work/b.sample" || fail "same config, different sample"

# import of the export, in the config's box: the same spheres, seed 0
printf '[pack]\nbox = [0.07, 0.14, 0.07]\nmean_links = 12\n' > "$work/import.toml"
"$bin" pack "$work/import.toml" --import "$work/a.txt" --out "$work/c.sample" \
  > "$work/import.json" || fail "import did not run"
cmp -s <(sed '3d' "$work/a.sample") <(sed '3d' "$work/c.sample") || fail "import changed spheres"
sed -n 3p "$work/c.sample" | grep -qx 'seed 0' || fail "imported sample seed"
grep -q '"interaction_range"' "$work/import.json" || fail "import report"

# bad input: one line on stderr naming key and value, exit 2, earlier output intact
sed 's/^compacity = .*/compacity = 0.7/' "$root/examples/pack/small.toml" > "$work/bad.toml"
expect_refused "$work/a.sample" 'pack.compacity = 0.7' '(0, 0.64]' -- \
  "$bin" pack "$work/bad.toml" --out "$work/a.sample"

"$bin" pack "$root/examples/pack/small.toml" --import "$work/a.txt" --out "$work/d.sample" \
  2> "$work/stderr" && fail "accepted generation keys with --import"
grep -q 'not used with --import' "$work/stderr" || fail "import conflict message"
printf '0.1 0.2\n' > "$work/bad.txt"
"$bin" pack --import "$work/bad.txt" --out "$work/d.sample" 2> "$work/stderr" &&
  fail "accepted a bad text file"
grep -q "bad.txt: line 1" "$work/stderr" || fail "bad text message: $(cat "$work/stderr")"
[ -e "$work/d.sample" ] && fail "a failed import still wrote output"
# the experiments' cylinder: its shape in the file (format 2), the profile in the report
"$bin" pack "$root/examples/pack/cylinder.toml" --out "$work/cyl.sample" > "$work/cyl.json" ||
  fail "the cylinder example did not run"
head -1 "$work/cyl.sample" | grep -qx 'demcrete-sample 2' || fail "cylinder sample header"
sed -n 3p "$work/cyl.sample" | grep -q '^shape cylinder y 0.07' || fail "cylinder shape line"
[ "$(wc -l < "$work/cyl.sample")" -eq 7860 ] || fail "cylinder sample: $(wc -l < "$work/cyl.sample") lines"
/usr/bin/python3 - "$work/cyl.json" <<'PY' || fail "cylinder report"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["shape"] == {"kind": "cylinder", "axis": "y", "diameter": 0.07, "height": 0.14}, r["shape"]
assert r["n_particles"] == 7854 and abs(r["compacity"] - 0.615) < 1e-12, r["compacity"]
assert r["max_wall_overlap"] == 0.0 and r["mean_links"] >= 12, r
p = r["compacity_profile"]
assert len(p["fraction"]) == len(p["edges"]) - 1 >= 8, p["edges"]
assert abs(p["bin_width"] - 2 * r["r_mean"]) < 1e-15 and 0.6 < p["bulk"] < 0.66, p
# the first layer is the loosest (the wall effect, docs/SAMPLE.md)
assert len(p["deviation"]) == 3 and p["worst_deviation"] == max(p["deviation"], key=abs), p
assert p["worst_deviation"] == p["deviation"][0] < 0, p
PY
printf '[pack]\nshape = "cylinder"\nbox = [0.07, 0.14, 0.07]\n' > "$work/shape.toml"
expect_refused "$work/a.sample" 'pack.box = [0.07, 0.14, 0.07]' 'not with pack.shape = "cylinder"' \
  'allowed: diameter and height' -- "$bin" pack "$work/shape.toml" --out "$work/a.sample"
"$bin" pack "$work/shape.toml" --out "$work/e.sample" 2> /dev/null
[ $? -eq 2 ] || fail "a box key with a cylinder: exit status not 2"
[ -e "$work/e.sample" ] && fail "a refused shape still wrote output"
echo "cli.pack: ok"
