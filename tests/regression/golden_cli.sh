#!/usr/bin/env bash
# The paper's four tests keep their golden bits: each preset, short, on the 300-sphere sample,
# writes the very curve.csv (sha256) of its golden value, and so does its stage list
# written out as a path (config.resolved.toml). The uniaxial tests' values are those the
# code before loading paths wrote (commit 25f0f38, the gcc release build). The hydrostatic
# and triaxial ones were renewed on 2026-12-23, when the servo began to feed a stress ramp
# forward (docs/PROTOCOLS.md, "Servo tracking": a ramp trailed its target by 4.7 % at 5 %
# of it); their curves are those of that change's commit. They were renewed again on
# 2026-12-24, when every sum over the spheres became exact so that a run gives the same
# bits on any number of MPI ranks (docs/CLUSTER.md): a body's load used to be a sum of
# doubles in memory order (the uniaxial ones' columns kept their bits). A change that moves any bit of a
# preset's run fails here; when a change means to (a new default, a new law), make new
# values in a commit of their own and say why. The
# configs give the settings of 25f0f38's defaults that changed since (time_step_safety 0.8,
# pressure_rate 100 GPa/s: docs/QUASISTATIC.md), so that they still mean that code's runs
# (the uniaxial ones to the bit; the others but for the ramp's feed forward).
# The plates became plane bodies with more columns each (position, velocity, force and
# torque as vectors): the hash is of the columns 25f0f38 wrote, taken as written (each
# plate's position is its plane's coordinate along its axis, its force the normal force).
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"

# old_columns CURVE: the curve as 25f0f38 wrote it, from the columns as written
old_columns() {
  /usr/bin/python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
head = rows[0]
plates = ["x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"]
keep = head[:head.index("rate_factor") + 1]
names = keep + [p + "_position" for p in plates] + [p + "_force" for p in plates]
where = [head.index(c) for c in keep] + [head.index(p + "_" + p[0]) for p in plates] + \
        [head.index(p + "_fn") for p in plates]
out = sys.stdout
out.write(",".join(names) + "\n")
for r in rows[1:]:
    out.write(",".join(r[i] for i in where) + "\n")
PY
}

declare -A golden=(
  [compression]=c4aa0c1a9e93b753fcc2e8a34503a855e011a1acbaa9703cf4cddc9bfd9785b1
  [tension]=76c1defaf991fcb0e2ca007a871b4ba252d60dd6dc1040bbe8a7a408667beb40
  [hydrostatic]=6754f0c42a321dd63c75b5a7a9e9f2f0c8585cb8390822a50352cdad0a42b693
  [triaxial]=320e805055ec1b27630370e4d63eacf511b82adde6e807fde4ab3c26ee0f69b8
  [triaxial_stress]=1deeadc73c81b1e023b771fc828ef424ab37718dee890396c251ca821b743ec3
)
declare -A protocol=(
  [compression]='type = "uniaxial-compression"\nstrain_rate = "4 1/s"\naxial_strain_limit = 0.0005'
  [tension]='type = "uniaxial-tension"\nstrain_rate = "4 1/s"\naxial_strain_limit = 0.0003'
  [hydrostatic]='type = "hydrostatic"\np_max = "30 MPa"\npressure_rate = "300 GPa/s"\nunload = true'
  [triaxial]='type = "triaxial"\nconfinement = "10 MPa"\npressure_rate = "100 GPa/s"\nstrain_rate = "4 1/s"\naxial_strain_limit = 0.0005\npeak_fraction = 0.9\nunload = true'
  [triaxial_stress]='type = "triaxial"\nconfinement = "5 MPa"\npressure_rate = "100 GPa/s"\nloading = "stress"\nstrain_rate = "1 1/s"\naxial_strain_limit = 0.0003'
)
for test in compression tension hydrostatic triaxial triaxial_stress; do
  { tiny_pack; printf '[simulation]\ntime_step_safety = 0.8\nrecord_interval = 20\n[output]\nsnapshots = false\n[protocol]\n'
    printf "${protocol[$test]}\n"; } > "$work/$test.toml"
  "$bin" run "$work/$test.toml" --out "$work/$test" --threads 1 --no-plot > /dev/null 2>&1 ||
    fail "$test did not run"
  sum=$(old_columns "$work/$test/curve.csv" | sha256sum | cut -d' ' -f1)
  [ "$sum" = "${golden[$test]}" ] || fail "$test: curve.csv $sum, not ${golden[$test]} (the bits moved)"
  # its stage list as a path: the same bits
  /usr/bin/python3 - "$work/$test/config.resolved.toml" "$work/${test}_path.toml" <<'PY' ||
import sys, tomllib
c = tomllib.load(open(sys.argv[1], "rb"))
p = c["protocol"]
path = {"type": "path", "modulus_strain": p.get("modulus_strain", 0.001),
        "glue_ends": p["type"] == "uniaxial-tension"}
def value(v):
    if isinstance(v, bool): return "true" if v else "false"
    if isinstance(v, str): return '"%s"' % v
    if isinstance(v, dict): return "{ " + ", ".join(f"{k} = {value(x)}" for k, x in v.items()) + " }"
    return repr(v)
with open(sys.argv[2], "w") as f:
    for table in ("sample", "material", "simulation", "output"):
        f.write(f"[{table}]\n" + "".join(f"{k} = {value(v)}\n" for k, v in c[table].items()))
    f.write("[protocol]\n" + "".join(f"{k} = {value(v)}\n" for k, v in path.items()))
    for s in p["stage"]:
        f.write("[[protocol.stage]]\n" + "".join(f"{k} = {value(v)}\n" for k, v in s.items()))
PY
    fail "$test: could not write its path"
  "$bin" run "$work/${test}_path.toml" --out "$work/${test}_path" --threads 2 --no-plot \
    > /dev/null 2> "$work/log" || fail "$test as a path did not run: $(tail -1 "$work/log")"
  sum=$(old_columns "$work/${test}_path/curve.csv" | sha256sum | cut -d' ' -f1)
  [ "$sum" = "${golden[$test]}" ] || fail "$test as a path: curve.csv $sum (the bits moved)"
done
echo "golden: ok"
