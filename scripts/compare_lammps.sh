#!/usr/bin/env bash
# Side-by-side time-loop benchmark: demcrete's `bench` against LAMMPS (Debian package
# `lammps`) running plain harmonic bonds on the same pairs of the same sample for the same
# number of steps, in alternated rounds on this machine. A measurement tool for
# docs/PERFORMANCE.md; not part of the test suite.
#
# Usage:  bash scripts/compare_lammps.sh [NSTEPS=1000] [SAMPLE=out/pack/default.sample]
#
# The bonds are demcrete's links (D <= gamma (R_a + R_b), gamma as demcrete solves it for 12
# links per sphere), each a harmonic spring at rest at its initial length with the link's
# normal stiffness, the atoms started with demcrete bench's affine axial compression and
# moved by velocity Verlet (fix nve): scripts/lammps_bonds.py writes the data file and the
# input. Per round and thread count T: `demcrete bench --sample SAMPLE --steps NSTEPS
# --threads T`, then LAMMPS on T MPI ranks (its Debian build has no OpenMP styles).
# Interaction updates/s: demcrete's link_updates_per_s (links x steps / wall of the steps),
# LAMMPS' bonds x steps / its "Loop time". Prints `uptime` before and after, every run, and
# the medians; per core = updates/s / T.
#
# Environment (all optional):
#   THREADS="1 2"   ROUNDS=5   RATE=10 (the bench's strain rate [1/s])
#   DEMCRETE=build/release/demcrete   LMP=lmp   MPIRUN=mpirun
#   OUT_DIR=...     keep the inputs, logs and JSON here (default: a new folder under /tmp)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NSTEPS="${1:-1000}"
SAMPLE="${2:-$ROOT/out/pack/default.sample}"
THREADS="${THREADS:-1 2}"
ROUNDS="${ROUNDS:-5}"
RATE="${RATE:-10}"
DEMCRETE="${DEMCRETE:-$ROOT/build/release/demcrete}"
LMP="${LMP:-lmp}"
MPIRUN="${MPIRUN:-mpirun}"
PY=/usr/bin/python3
[[ -x "$PY" ]] || PY=python3

die() { echo "compare_lammps.sh: error: $*" >&2; exit 1; }

[[ "$NSTEPS" =~ ^[1-9][0-9]*$ ]] || die "NSTEPS must be a positive integer, got '$NSTEPS'"
[[ "$ROUNDS" =~ ^[1-9][0-9]*$ ]] || die "ROUNDS must be a positive integer, got '$ROUNDS'"
command -v "$LMP" >/dev/null 2>&1 ||
  die "'$LMP' not found: LAMMPS is not installed (Debian: apt-get install -y lammps)"
[[ -x "$DEMCRETE" ]] || die "no $DEMCRETE (cmake --preset release && cmake --build --preset release)"
"$PY" -c "import numpy, scipy" 2>/dev/null || die "$PY lacks numpy or scipy (Debian: python3-scipy)"
[[ -f "$SAMPLE" ]] || die "sample file not found: $SAMPLE (make it: $DEMCRETE pack --out $SAMPLE)"
SAMPLE="$(cd "$(dirname "$SAMPLE")" && pwd)/$(basename "$SAMPLE")"

OUT_DIR="${OUT_DIR:-$(mktemp -d /tmp/compare_lammps.XXXXXX)}"
mkdir -p "$OUT_DIR/lammps"
OUT_DIR="$(cd "$OUT_DIR" && pwd)"

echo "== compare_lammps.sh: $NSTEPS steps, threads: $THREADS, $ROUNDS rounds, sample: $SAMPLE"
echo "== date: $(date)"
echo "== uptime: $(uptime)"
echo "== host: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
echo "== lammps: $(command -v "$LMP"); demcrete: $DEMCRETE; logs and JSON in $OUT_DIR"

# the links and the time step demcrete uses, then the LAMMPS input on the same pairs
"$DEMCRETE" bench --sample "$SAMPLE" --steps 1 --threads 1 --strain-rate "$RATE" \
  >"$OUT_DIR/setup.json"
read -r GAMMA DT LINKS < <("$PY" -c "import json,sys; d=json.load(open(sys.argv[1]));
print(repr(d['interaction_range']), repr(d['dt']), d['n_links'])" "$OUT_DIR/setup.json")
BONDS=$("$PY" "$ROOT/scripts/lammps_bonds.py" "$SAMPLE" "$GAMMA" "$DT" "$NSTEPS" "$RATE" \
  "$OUT_DIR/lammps")
echo "== $LINKS links in demcrete, $BONDS bonds in LAMMPS (gamma $GAMMA, dt $DT s)"
[[ "$BONDS" == "$LINKS" ]] || echo "   note: the bond and link counts differ" >&2

run_lammps() {  # T R -> $OUT_DIR/lammps/log.jT.rR
  local t="$1" r="$2" log="$OUT_DIR/lammps/log.j$1.r$2"
  if [[ "$t" == 1 ]]; then
    (cd "$OUT_DIR/lammps" && "$LMP" -in in.bonds -log "$log" >/dev/null)
  else
    (cd "$OUT_DIR/lammps" && "$MPIRUN" --allow-run-as-root -np "$t" "$LMP" -in in.bonds \
      -log "$log" >/dev/null)
  fi
  grep -q "^Loop time of" "$log" || die "LAMMPS -np $t gave no loop time (see $log)"
}

for ((r = 1; r <= ROUNDS; ++r)); do
  for t in $THREADS; do
    echo "-- round $r, threads $t ($(uptime | sed 's/.*load average/load average/'))"
    "$DEMCRETE" bench --sample "$SAMPLE" --steps "$NSTEPS" --threads "$t" --strain-rate "$RATE" \
      >"$OUT_DIR/demcrete.j$t.r$r.json"
    run_lammps "$t" "$r"
  done
done
echo "== uptime at the end: $(uptime)"

"$PY" - "$OUT_DIR" "$THREADS" "$ROUNDS" "$BONDS" "$NSTEPS" <<'EOF'
import json, re, statistics, sys
out, threads, rounds, bonds, nsteps = sys.argv[1], sys.argv[2].split(), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
print()
print("| code | threads | interaction updates/s, each round | median | per core (median) | demcrete / LAMMPS |")
print("|---|---|---|---|---|---|")
for t in threads:
    dem = [json.load(open("%s/demcrete.j%s.r%d.json" % (out, t, r)))["link_updates_per_s"] for r in range(1, rounds + 1)]
    lmp = []
    for r in range(1, rounds + 1):
        log = open("%s/lammps/log.j%s.r%d" % (out, t, r)).read()
        m = re.search(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps", log, re.M)
        lmp.append(bonds * int(m.group(3)) / float(m.group(1)))
    md, ml = statistics.median(dem), statistics.median(lmp)
    fmt = lambda xs: ", ".join("%.3g" % x for x in xs)
    print("| demcrete | %s | %s | %.3g | %.3g | %.2f |" % (t, fmt(dem), md, md / int(t), md / ml))
    print("| LAMMPS harmonic bonds | %s | %s | %.3g | %.3g | - |" % (t, fmt(lmp), ml, ml / int(t)))
hashes = {json.load(open("%s/demcrete.j%s.r%d.json" % (out, t, r)))["state_hash"] for t in threads for r in range(1, rounds + 1)}
path = json.load(open("%s/demcrete.j%s.r1.json" % (out, threads[0])))["simd_path"]
print()
print("demcrete: simd_path %s, state_hash %s in every run" % (path, ", ".join(sorted(hashes))))
EOF
