#!/usr/bin/env bash
# The splitting test through `demcrete run` on a 400-sphere disc: summary.json holds
# splitting_strength = 2 P / (pi D t) with P its splitting_load, no sigma_c or E, the
# crack counts; broken_links.csv lists the broken links and the plots include the crack
# pattern; a brazilian test on a box, a key of another test and a bad peak_fraction exit 2
# with one line naming the key, the value and what is allowed.
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"

disc_pack() {
  printf '[pack]\nshape = "disc"\ndiameter = "30 mm"\nthickness = "12 mm"\n'
  printf 'n_particles = 400\ncompacity = 0.55\nseed = 3\n'
}
{ disc_pack; cat <<'TOML'; } > "$work/disc.toml"
[material]
file = "MATERIAL"
[protocol]
type = "brazilian"
strain_rate = "1 1/s"
[simulation]
record_interval = 20
[output]
snapshots = false
TOML
sed -i "s|MATERIAL|$root/examples/paper/calibrated.toml|" "$work/disc.toml"
"$bin" run "$work/disc.toml" --out "$work/a" --threads 1 > "$work/stdout.json" 2> "$work/log" ||
  fail "the splitting run failed: $(tail -3 "$work/log")"
/usr/bin/python3 - "$work/a" <<'PY' || fail "summary of the splitting test"
import csv, json, math, os, sys
folder = sys.argv[1]
s = json.load(open(os.path.join(folder, "summary.json")))
assert s["protocol"] == "brazilian", s["protocol"]
assert [st["name"] for st in s["stages"]] == ["splitting"], s["stages"]
assert s["stages"][0]["stopped_by"] == "past the peak", s["stages"][0]["stopped_by"]
P, f = s["splitting_load"], s["splitting_strength"]
assert P > 0 and s["splitting_peak_found"] is True, (P, s["splitting_peak_found"])
assert abs(f - 2 * P / (math.pi * 0.030 * 0.012)) <= 1e-12 * f, (f, P)
# the platens' nominal stress (force / D t) at the peak is pi / 2 the splitting strength
assert abs(s["peak_s1"] * 2 / math.pi - f) <= 1e-6 * f, (s["peak_s1"], f)
assert "sigma_c" not in s and "young" not in s, "a disc's nominal stress read as uniaxial"
rows = list(csv.DictReader(open(os.path.join(folder, "broken_links.csv"))))
assert len(rows) == s["crack_links"] == s["broken_links"] > 0, (len(rows), s["broken_links"])
x = [float(r["x"]) for r in rows]
inside = sum(abs(v - 0.015) <= 0.0015 for v in x) / len(x)
assert abs(inside - s["crack_band_fraction"]) < 1e-12, (inside, s["crack_band_fraction"])
assert s["crack_band_width"] == 0.003, s["crack_band_width"]
steps = [int(r["step"]) for r in rows]
assert steps == sorted(steps), "not in the order they broke"
print("summary ok")
PY
for plot in crack_pattern splitting_load stress_strain; do
  [ -s "$work/a/plots/$plot.png" ] || fail "no plots/$plot.png"
done

# refused, each with exit status 2 and one line naming the key, the value, what is allowed
refused() {
  local config=$1
  shift
  "$bin" run "$config" --out "$work/refused" 2> "$work/stderr"
  local status=$?
  [ "$status" -eq 2 ] || fail "exit status $status for $config: $(cat "$work/stderr")"
  [ "$(wc -l < "$work/stderr")" -eq 1 ] || fail "error is not one line: $(cat "$work/stderr")"
  for f in "$@"; do
    grep -qF -- "$f" "$work/stderr" || fail "error lacks '$f': $(cat "$work/stderr")"
  done
}
{ tiny_pack; printf '[protocol]\ntype = "brazilian"\n'; } > "$work/box.toml"
refused "$work/box.toml" 'protocol.type = "brazilian"' 'the sample is a box' 'allowed: a disc'
{ disc_pack; printf '[protocol]\ntype = "brazilian"\nconfinement = "1 MPa"\n'; } > "$work/key.toml"
refused "$work/key.toml" 'protocol.confinement' 'allowed'
{ disc_pack; printf '[protocol]\ntype = "brazilian"\npeak_fraction = 1.5\n'; } > "$work/peak.toml"
refused "$work/peak.toml" 'protocol.peak_fraction = 1.5' 'allowed'
{ printf '[pack]\nshape = "cylinder"\ndiameter = "30 mm"\nheight = "40 mm"\nn_particles = 300\n'
  printf 'compacity = 0.55\n[protocol]\ntype = "brazilian"\n'; } > "$work/cyl.toml"
refused "$work/cyl.toml" 'the sample is a cylinder with its axis along the loading axis y'
echo "brazilian ok"
