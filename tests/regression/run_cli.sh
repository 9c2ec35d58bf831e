#!/usr/bin/env bash
# `demcrete run` end to end on a 300-sphere sample: a tension test writes curve.csv,
# summary.json, config.resolved.toml, sample.sample, its plots and ParaView snapshots
# that load (a slice too); the resolved config runs again
# to the same bits; bad configs exit 2 with a one-line error and leave results intact.
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"

{ tiny_pack; cat <<'TOML'; } > "$work/tension.toml"
[protocol]
type = "uniaxial-tension"
strain_rate = "2 1/s"
[simulation]
record_interval = 20
TOML
"$bin" run "$work/tension.toml" --out "$work/a" --threads 1 > "$work/stdout.json" 2> "$work/log" ||
  fail "the tension run failed: $(tail -3 "$work/log")"
for f in curve.csv summary.json config.resolved.toml sample.sample; do
  [ -s "$work/a/$f" ] || fail "no $f"
done
header=$(head -1 "$work/a/curve.csv")
for col in step time eps1 eps2 eps3 ev s1 s2 s3 p q n_tension n_softening n_compression_linear \
  n_compression_hardening n_contact n_broken unbalanced; do
  echo ",$header," | grep -q ",$col," || fail "curve.csv has no column $col"
done
/usr/bin/python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$work/stdout.json" ||
  fail "stdout is not the summary JSON alone: $(head -c 200 "$work/stdout.json")"
for key in protocol n_particles n_links dt steps wall_s threads sigma_t eps1_at_peak young \
  poisson stages; do
  grep -q "\"$key\":" "$work/a/summary.json" || fail "summary has no $key"
done
grep -q '"protocol": "uniaxial-tension"' "$work/a/summary.json" || fail "summary: protocol"
grep -q '"stopped_by": "past the peak"' "$work/a/summary.json" || fail "tension did not peak"
grep -q 'stage 1/1 tension' "$work/log" || fail "no progress lines"
[ "$(wc -l < "$work/a/curve.csv")" -gt 10 ] || fail "curve.csv too short"
for plot in stress_strain q_eps1 p_ev ev_eps1 states unbalanced; do
  for ext in png svg; do [ -s "$work/a/plots/$plot.$ext" ] || fail "no plots/$plot.$ext"; done
done
"$bin" plot "$work/nowhere" 2> "$work/stderr" && fail "plot of a folder without a run"
grep -q 'no curve.csv' "$work/stderr" || fail "plot error: $(cat "$work/stderr")"
[ -z "$(tail -n +2 "$work/a/curve.csv" | cut -d, -f1 | uniq -d)" ] || fail "a step twice in curve.csv"

# ParaView snapshots: at the start and the stage's end, whole and in a slice; read with
# ParaView's Python where it is installed, and always with a strict XML parse
check_vtk() {
  if /usr/bin/python3 -c 'import paraview.simple' 2> /dev/null; then
    /usr/bin/python3 "$root/tests/regression/vtk_check.py" "$@" > "$work/vtk.log" 2>&1 ||
      fail "ParaView: $(tail -2 "$work/vtk.log")"
  fi
  DEMCRETE_VTK_READER=xml /usr/bin/python3 "$root/tests/regression/vtk_check.py" "$@" \
    > "$work/vtk.log" 2>&1 || fail "VTK files: $(cat "$work/vtk.log")"
}
grep -q '"snapshots": 2,' "$work/a/summary.json" || fail "not 2 snapshots"
check_vtk "$work/a"
printf '[output]\nslice_axis = "z"\nslice_position = "10 mm"\nslice_thickness = "5 mm"\n' |
  cat "$work/tension.toml" - > "$work/slice.toml"
"$bin" run "$work/slice.toml" --out "$work/s" --threads 1 --no-plot > /dev/null 2>&1 ||
  fail "sliced run"
[ ! -e "$work/s/plots" ] || fail "--no-plot made plots"
check_vtk "$work/s" z 0.01 0.005

# the membrane in ParaView (M1): its triangles over the nodes where they are, the fluid's
# force on each, the nodes' velocities
{ printf '[pack]\nshape = "cylinder"\ndiameter = "20 mm"\nheight = "40 mm"\nn_particles = 240\n'
  printf 'compacity = 0.55\nseed = 2\n[specimen]\nconfinement = "membrane"\n'
  printf '[protocol]\ntype = "hydrostatic"\np_max = "5 MPa"\n'; } > "$work/membrane.toml"
"$bin" run "$work/membrane.toml" --out "$work/m" --threads 1 --no-plot > /dev/null 2>&1 ||
  fail "membrane run"
check_vtk "$work/m"
last=$(ls "$work/m/snapshots"/body2_*.vtp | tail -1)
grep -aq 'Name="velocity"' "$last" || fail "the membrane's file has no node velocities"
nodes=$(grep -ao 'NumberOfPoints="[0-9]*"' "$last" | grep -o '[0-9]*')
[ "$nodes" -gt 100 ] || fail "the membrane's file has $nodes points, not its nodes"
# every sphere centre inside the membrane, in each snapshot (scripts/membrane_containment.py);
# a centre moved outside is found
held=$(/usr/bin/python3 "$root/scripts/membrane_containment.py" "$work/m") ||
  fail "membrane containment: $held"
[ "$(grep -c ' 0 outside' <<< "$held")" = "$(ls "$work/m/snapshots"/spheres_*.vtp | wc -l)" ] ||
  fail "membrane containment: not every snapshot checked: $held"
cp -r "$work/m" "$work/m_out"
/usr/bin/python3 - "$root/scripts/membrane_containment.py" "$work/m_out" <<'PY' || fail "could not move a centre out"
import glob, importlib.util, re, sys
spec = importlib.util.spec_from_file_location("containment", sys.argv[1])
c = importlib.util.module_from_spec(spec); spec.loader.exec_module(c)
path = sorted(glob.glob(sys.argv[2] + "/snapshots/spheres_*.vtp"))[-1]
data = bytearray(open(path, "rb").read())
offset = int(re.search(rb'Name="Points" NumberOfComponents="3" format="appended" offset="(\d+)"', data).group(1))
start = data.index(b'<AppendedData encoding="raw">') + len(b'<AppendedData encoding="raw">')
start = data.index(b"_", start) + 1 + offset + 8  # past the block's size: the first point's x
points = c.read_vtp(path)["points"]
x = points[:, 0].max() + 0.02  # 2 cm beyond the farthest centre: outside the 20 mm membrane
data[start:start + 8] = __import__("struct").pack("<d", x)
open(path, "wb").write(bytes(data))
PY
out=$(/usr/bin/python3 "$root/scripts/membrane_containment.py" "$work/m_out" 2>&1)
[ $? = 1 ] && grep -q ' [1-9][0-9]* outside' <<< "$out" ||
  fail "a centre outside the membrane was not found: $out"

# the resolved config reads back (sample file, gamma, every default) and gives the same bits
"$bin" run "$work/a/config.resolved.toml" --out "$work/b" --threads 1 --no-plot > /dev/null 2>&1 ||
  fail "the resolved config did not run"
cmp -s "$work/a/curve.csv" "$work/b/curve.csv" || fail "resolved config: another curve"
hash() { grep '"state_hash"' "$1"; }
[ "$(hash "$work/a/summary.json")" = "$(hash "$work/b/summary.json")" ] || fail "state hash"

# bad input: one line naming key and value, exit 2, the earlier results untouched
sed 's/^type = .*/type = "biaxial"/' "$work/tension.toml" > "$work/bad.toml"
expect_refused "$work/a/curve.csv" 'protocol.type = "biaxial"' 'uniaxial-compression' -- \
  "$bin" run "$work/bad.toml" --out "$work/a"
printf '[sample]\nfile = "missing.sample"\n[protocol]\ntype = "hydrostatic"\n' > "$work/nosample.toml"
expect_refused "$work/a/summary.json" 'missing.sample' -- "$bin" run "$work/nosample.toml" --out "$work/a"
sed 's/^strain_rate = .*/strain_rate = "2 MPa"/' "$work/tension.toml" > "$work/badunit.toml"
expect_refused "$work/a/summary.json" 'protocol.strain_rate = "2 MPa"' '1/s' -- \
  "$bin" run "$work/badunit.toml" --out "$work/a"
# one of the tasks of an srun step, in a build that runs one rank: refused before anything
# runs (a plain srun -n 2 would otherwise run the test twice into one folder); one task of one
# runs
expect_refused "$work/a/summary.json" 'SLURM_STEP_NUM_TASKS=2' 'task 1 of 2' 'srun -n 1' -- \
  env SLURM_STEP_NUM_TASKS=2 SLURM_PROCID=1 "$bin" run "$work/tension.toml" --out "$work/a"
expect_refused "$work/a/summary.json" 'SLURM_STEP_NUM_TASKS=3' -- \
  env SLURM_STEP_NUM_TASKS=3 "$bin" bench --particles 300 --steps 2
SLURM_STEP_NUM_TASKS=1 SLURM_PROCID=0 "$bin" bench --steps 2 > /dev/null 2>&1 ||
  fail "one task of an srun step of one was refused"
echo "run: ok"
