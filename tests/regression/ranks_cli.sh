#!/usr/bin/env bash
# One run on several ranks (docs/CLUSTER.md, "One run on many ranks"):
# - `demcrete bench` under mpirun on 1, 2, 3 and 4 ranks gives the state hash of the run on
#   one process, in compression (contacts made, links broken, the halo drawn again at every
#   rebuild) and in tension (links breaking across the ranks' boundaries), with 1 and 2
#   threads and the scalar link loop, the cuts moved at every rebuild (forced rebalances:
#   spheres migrate with their links and contacts), and with density scaling;
# - `demcrete run` of a triaxial test to 10 % axial strain (plates touching the spheres
#   of every rank, whose summary says so; forced rebalances) and of the quick uniaxial
#   tension test (held layers, links breaking across boundaries, a slice) writes the
#   curve.csv, summary.json and snapshots of one process;
# - a checkpoint written on 4 ranks resumes on 3 to the bits of a run never stopped, and so
#   does a run one of whose ranks was killed (kill -9), on one: mpirun ends the others at once;
# - a mesh body's run, the splitting test and a small impact (their broken links' records and
#   craters), a cylinder in a membrane (and its checkpoint of 3 ranks resumed on 2), and
#   their snapshots, are those of one process.
# OpenMPI refuses to run as root and to start more ranks than cores unless told: the
# variables below tell it (CI runs as root on 2 cores).
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
# (waiting ranks give their core away: other tests run beside this one)
export OMPI_MCA_mpi_yield_when_idle=1
if ! "$bin" --version | grep -q "mpi: yes"; then
  echo "built without MPI: one rank only, nothing to compare"
  exit 0
fi

"$bin" pack "$root/examples/pack/small.toml" --out "$work/s.sample" > /dev/null || fail "pack"
hash_of() { grep '"state_hash"' "$1" | tr -d ' ,"' | cut -d: -f2; }
for rate in 2000 -2000; do
  args=(bench --sample "$work/s.sample" --steps 600 --strain-rate "$rate" --rebalance-threshold 1)
  "$bin" "${args[@]}" --threads 1 > "$work/one.json" || fail "bench on one process"
  want=$(hash_of "$work/one.json")
  grep -q '"broken_links": 0,' "$work/one.json" && fail "rate $rate: no link broke"
  for run in "1 1" "2 1" "3 1" "4 1" "2 2"; do
    set -- $run
    timeout 300 mpirun -n "$1" "$bin" "${args[@]}" --threads "$2" > "$work/r.json" 2> "$work/r.err" ||
      fail "mpirun -n $1 --threads $2: $(tail -3 "$work/r.err")"
    grep -q "\"ranks\": $1," "$work/r.json" || fail "mpirun -n $1 reports $(grep ranks "$work/r.json")"
    [ "$1" -eq 1 ] || ! grep -Eq '"(rebalances|migrated_spheres)": 0,' "$work/r.json" ||
      fail "mpirun -n $1: the cuts never moved: $(grep -E 'rebalances|migrated' "$work/r.json")"
    [ "$(hash_of "$work/r.json")" = "$want" ] ||
      fail "rate $rate, $1 ranks x $2 threads: $(hash_of "$work/r.json"), one process $want"
  done
  DEMCRETE_SIMD=scalar timeout 300 mpirun -n 3 -x DEMCRETE_SIMD "$bin" "${args[@]}" --threads 1 \
    > "$work/r.json" 2> /dev/null || fail "mpirun -n 3, scalar"
  [ "$(hash_of "$work/r.json")" = "$want" ] || fail "rate $rate, 3 ranks, scalar loop differs"
done
# density scaling: the median of every rank's critical steps, the ghosts' masses from their
# owners
"$bin" bench --sample "$work/s.sample" --steps 300 --density-scaling --threads 1 > "$work/one.json" ||
  fail "bench with density scaling"
timeout 300 mpirun -n 3 "$bin" bench --sample "$work/s.sample" --steps 300 --density-scaling \
  --threads 1 > "$work/r.json" 2> /dev/null || fail "mpirun -n 3 with density scaling"
[ "$(hash_of "$work/r.json")" = "$(hash_of "$work/one.json")" ] || fail "density scaling on 3 ranks differs"
grep -q '"density_scale_max": 1.0,' "$work/one.json" && fail "density scaling scaled nothing"
[ "$(grep density_scale_mean "$work/r.json")" = "$(grep density_scale_mean "$work/one.json")" ] ||
  fail "density scaling on 3 ranks: another mean factor"

# a mesh plate on the top (its triangles where the spheres of every rank put them)
"$bin" bench --sample "$work/s.sample" --steps 300 --mesh-triangles 500 --strain-rate -2000 \
  --threads 1 > "$work/one.json" || fail "bench with a mesh plate"
timeout 300 mpirun -n 3 "$bin" bench --sample "$work/s.sample" --steps 300 --mesh-triangles 500 \
  --strain-rate -2000 --threads 1 > "$work/r.json" 2> /dev/null || fail "mpirun -n 3 with a mesh plate"
[ "$(hash_of "$work/r.json")" = "$(hash_of "$work/one.json")" ] || fail "a mesh plate on 3 ranks differs"

# same_run REF DIR: DIR has REF's curve.csv and summary.json (but for the wall time, the
# ranks, the threads, the ranks each body touches and the cuts' moves), and its snapshots,
# byte for byte
same_run() {
  cmp -s "$1/curve.csv" "$2/curve.csv" || fail "$2: curve.csv differs from $1's"
  if [ -e "$1/spheres.pvd" ]; then
    diff -r "$1/snapshots" "$2/snapshots" > /dev/null || fail "$2: other snapshots than $1's"
    for f in spheres interactions bodies; do
      cmp -s "$1/$f.pvd" "$2/$f.pvd" || fail "$2: another $f.pvd"
    done
  fi
  /usr/bin/python3 - "$1/summary.json" "$2/summary.json" <<'PY' || fail "$2: summary.json differs"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
for s in (a, b):
    for k in ("wall_s", "ranks", "threads", "body_ranks", "rebalances", "migrated_spheres"):
        s.pop(k, None)
diff = [k for k in set(a) | set(b) if a.get(k) != b.get(k)]
if diff:
    sys.exit(f"differ: {diff}")
PY
}
# resumed_elsewhere NAME STEP FROM TO: NAME.toml stopped at STEP on FROM ranks (status 4:
# stopped with its checkpoint written), resumed on TO ranks: the run of one process, NAME
resumed_elsewhere() {
  local name=$1 step=$2 from=$3 to=$4 dir="$work/$1_split"
  timeout 300 mpirun -n "$from" "$bin" run "$work/$name.toml" --out "$dir" --no-plot \
    --threads 1 --stop-at-step "$step" > /dev/null 2> "$work/err"
  [ $? -ne 0 ] && [ -e "$dir/checkpoint" ] || fail "$name: no checkpoint on $from ranks: $(tail -3 "$work/err")"
  [ -e "$dir/summary.json" ] && fail "$name on $from ranks did not stop at step $step"
  timeout 300 mpirun -n "$to" "$bin" run "$work/$name.toml" --out "$dir" --no-plot \
    --threads 1 --resume > /dev/null 2> "$work/err" || fail "$name resumed on $to ranks: $(tail -1 "$work/err")"
  same_run "$work/$name" "$dir"
  if [ -e "$work/$name/broken_links.csv" ]; then
    cmp -s "$work/$name/broken_links.csv" "$dir/broken_links.csv" ||
      fail "$name resumed on $to ranks: another broken_links.csv"
  fi
}
{ tiny_pack; cat <<'TOML'; } > "$work/triaxial.toml"
[protocol]
type = "triaxial"
confinement = "50 MPa"
strain_rate = "100 1/s"
axial_strain_limit = 0.1
[simulation]
rebalance_threshold = 1
[output]
snapshot_interval = 1500
TOML
{ cat "$root/examples/quick/uniaxial_tension.toml"; printf '\n[output]\nslice_axis = "z"\n'; } \
  > "$work/tension.toml"
for test in triaxial tension; do
  "$bin" run "$work/$test.toml" --out "$work/$test" --no-plot --threads 1 > /dev/null 2>&1 ||
    fail "$test on one process"
  grep -q '"broken_links": 0,' "$work/$test/summary.json" && fail "$test: no link broke"
  [ "$(ls "$work/$test/snapshots" | wc -l)" -ge 6 ] || fail "$test: too few snapshots"
  for n in 2 3 4; do
    timeout 300 mpirun -n $n "$bin" run "$work/$test.toml" --out "$work/$test$n" --no-plot \
      --threads 1 > /dev/null 2> "$work/err" || fail "$test on $n ranks: $(tail -3 "$work/err")"
    same_run "$work/$test" "$work/$test$n"
    grep -q "\"ranks\": $n," "$work/$test$n/summary.json" || fail "$test: not $n ranks"
    [ "$test" = tension ] || ! grep -Eq '"(rebalances|migrated_spheres)": 0,' "$work/$test$n/summary.json" ||
      fail "$test on $n ranks: the cuts never moved"
  done
done
# some plates of the triaxial test touch spheres of each of the 4 ranks, every plate of
# more than one
/usr/bin/python3 - "$work/triaxial4/summary.json" <<'PY' || fail "no plate touches every rank"
import json, sys
ranks = json.load(open(sys.argv[1]))["body_ranks"]
assert len(ranks) == 6 and max(ranks.values()) == 4 and min(ranks.values()) >= 2, ranks
PY

# a checkpoint on 4 ranks, resumed on 3: the bits of a run never stopped
resumed_elsewhere triaxial 2500 4 3

# kill -9 of one rank once a checkpoint exists: the others end within seconds, mpirun names
# the lost one, and the run resumes on one rank to the same bits
printf 'checkpoint_interval = "0.2 s"\n' | cat "$work/triaxial.toml" - > "$work/killed.toml"
mpirun -n 3 "$bin" run "$work/killed.toml" --out "$work/killed" --no-plot --threads 1 \
  > /dev/null 2> "$work/err" &
launcher=$!
for _ in $(seq 600); do [ -e "$work/killed/checkpoint" ] && break; sleep 0.1; done
[ -e "$work/killed/checkpoint" ] || fail "no checkpoint before the kill"
victim=$(pgrep -P "$launcher" -f "demcrete run" | tail -1)
[ -n "$victim" ] || fail "no rank to kill"
kill -9 "$victim"
for _ in $(seq 100); do kill -0 "$launcher" 2> /dev/null || break; sleep 0.1; done
kill -0 "$launcher" 2> /dev/null && fail "the other ranks still run 10 s after one was killed"
wait "$launcher" && fail "mpirun reported success after a rank was killed"
grep -q "signal 9" "$work/err" || fail "the lost rank is not named: $(cat "$work/err")"
[ -e "$work/killed/summary.json" ] && fail "the run ended before the kill"
"$bin" run "$work/killed.toml" --out "$work/killed" --no-plot --resume > /dev/null 2> "$work/err" ||
  fail "resume after the kill: $(tail -1 "$work/err")"
cmp -s "$work/triaxial/curve.csv" "$work/killed/curve.csv" || fail "killed and resumed: another curve"
[ "$(grep state_hash "$work/triaxial/summary.json")" = "$(grep state_hash "$work/killed/summary.json")" ] ||
  fail "killed and resumed: another state"

# a mesh body (an STL tetrahedron pressed into the top), its snapshots with the force on each
# triangle: the files of one process
cp "$root/tests/fuzz/seeds/stl/tetrahedron_ascii.stl" "$work/tet.stl"
{ tiny_pack; cat <<'TOML'; } > "$work/mesh.toml"
[protocol]
type = "uniaxial-compression"
strain_rate = "100 1/s"
[output]
snapshot_interval = 30
[[body]]
name = "tip"
shape = "mesh"
file = "tet.stl"
scale = 0.01
position = ["5 mm", "38 mm", "5 mm"]
velocity = [0, "-20 m/s", 0]
TOML
"$bin" run "$work/mesh.toml" --out "$work/mesh" --no-plot --threads 1 > /dev/null 2>&1 ||
  fail "the mesh body on one process"
grep -q '"tip": 0' "$work/mesh/summary.json" && fail "the mesh body touches nothing"
timeout 300 mpirun -n 3 "$bin" run "$work/mesh.toml" --out "$work/mesh3" --no-plot --threads 1 \
  > /dev/null 2> "$work/err" || fail "the mesh body on 3 ranks: $(tail -3 "$work/err")"
same_run "$work/mesh" "$work/mesh3"

# the splitting test of a disc and a small impact (spheres flying): the broken links' record,
# the craters, the snapshots and the summary of one process, the cuts moved as they go
{ printf '[pack]\nshape = "disc"\ndiameter = "30 mm"\nthickness = "12 mm"\nn_particles = 400\n'
  printf 'compacity = 0.55\nseed = 3\n[material]\nfile = "%s"\n' "$root/examples/paper/calibrated.toml"
  printf '[protocol]\ntype = "brazilian"\nstrain_rate = "20 1/s"\n[simulation]\nrecord_interval = 20\n'
  printf 'rebalance_threshold = 1\n[output]\nsnapshot_interval = 300\n'; } > "$work/disc.toml"
cat > "$work/shot.toml" <<'TOML'
[pack]
n_particles = 600
box = ["40 mm", "12 mm", "40 mm"]
radius_ratio = 2
compacity = 0.55
seed = 1
[protocol]
type = "impact"
velocity = "606 m/s"
face = "y_hi"
duration = "0.05 ms"
damping = 0
[protocol.projectile]
nose = "ogive"
crh = 3.0
diameter = "8 mm"
shank_length = "20 mm"
mass = "0.01 kg"
freedom = "axial"
[simulation]
record_interval = 20
rebalance_threshold = 1
[output]
snapshot_interval = 200
TOML
for test in disc shot; do
  "$bin" run "$work/$test.toml" --out "$work/$test" --no-plot --threads 1 > /dev/null 2>&1 ||
    fail "$test on one process"
  [ -s "$work/$test/broken_links.csv" ] || fail "$test: no broken links recorded"
  timeout 300 mpirun -n 2 "$bin" run "$work/$test.toml" --out "$work/${test}2" --no-plot \
    --threads 1 > /dev/null 2> "$work/err" || fail "$test on 2 ranks: $(tail -3 "$work/err")"
  same_run "$work/$test" "$work/${test}2"
  cmp -s "$work/$test/broken_links.csv" "$work/${test}2/broken_links.csv" ||
    fail "$test on 2 ranks: another broken_links.csv"
done
grep -q '"migrated_spheres": 0,' "$work/shot2/summary.json" && fail "the shot's cuts never moved"
# the disc stopped on 2 ranks while its links break, resumed on 3: the record of one process
resumed_elsewhere disc 700 2 3

# a cylinder in a membrane (its nodes loaded by the spheres of every rank): the run of one
# process, and a checkpoint of 3 ranks resumed on 2 to the same bits
sed -e 's|"../paper/calibrated.toml"|"'"$root"'/examples/paper/calibrated.toml"|' \
  -e 's|^n_particles = 1571|n_particles = 400|' -e 's|^diameter = "70 mm"|diameter = "30 mm"|' \
  -e 's|^height = "140 mm"|height = "60 mm"|' -e 's|^compacity = 0.59|compacity = 0.55|' \
  -e 's|^confinement = "650 MPa"|confinement = "50 MPa"|' -e 's|^strain_rate = "2 1/s"|strain_rate = "20 1/s"|' \
  -e 's|^axial_strain_limit = .*|axial_strain_limit = 0.01|' \
  "$root/examples/cylinder/triaxial_650_membrane.toml" > "$work/membrane.toml"
printf '[simulation]\nrecord_interval = 50\nrebalance_threshold = 1\n[output]\nsnapshot_interval = 1000\n' \
  >> "$work/membrane.toml"
"$bin" run "$work/membrane.toml" --out "$work/membrane" --no-plot --threads 1 > /dev/null 2>&1 ||
  fail "the membrane on one process"
head -1 "$work/membrane/curve.csv" | grep -q membrane_x || fail "no membrane in the run"
timeout 300 mpirun -n 3 "$bin" run "$work/membrane.toml" --out "$work/membrane3" --no-plot \
  --threads 1 > /dev/null 2> "$work/err" || fail "the membrane on 3 ranks: $(tail -3 "$work/err")"
same_run "$work/membrane" "$work/membrane3"
resumed_elsewhere membrane 1200 3 2
echo "ok"
