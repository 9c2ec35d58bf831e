#!/usr/bin/env bash
# Side-by-side time-loop benchmark: demcrete's `bench` against LAMMPS (Debian package
# `lammps`) on the same pairs of the same sample for the same number of steps, in
# alternated rounds on this machine, with two LAMMPS laws: plain harmonic bonds (a spring
# that keeps no state) and pair style granular with tangential history, rolling and
# twisting (the contact law of LAMMPS nearest to a link's work). A measurement tool for
# docs/PERFORMANCE.md; not part of the test suite.
#
# Usage:  bash scripts/compare_lammps.sh [NSTEPS=1000] [SAMPLE=out/pack/default.sample]
#
# The pairs are demcrete's links (D <= gamma (R_a + R_b), gamma as demcrete solves it for 12
# links per sphere), the atoms started with demcrete bench's affine axial compression:
# scripts/lammps_bonds.py writes the data files and inputs (what each law holds: there).
# Per round and thread count T: `demcrete bench --sample SAMPLE --steps NSTEPS --threads T`,
# then LAMMPS on T MPI ranks for each law (its Debian build has no OpenMP styles).
# Interaction updates/s: demcrete's link_updates_per_s (links x steps / wall of the steps),
# LAMMPS' pairs x steps / its "Loop time". Prints `uptime` before and after, every run, and
# the medians; per core = updates/s / T.
#
# Environment (all optional):
#   THREADS="1 2"   ROUNDS=5   RATE=10 (the bench's strain rate [1/s])
#   LAWS="bonds granular" (the LAMMPS laws, either or both)
#   DEMCRETE=build/release/demcrete   LMP=lmp   MPIRUN=mpirun
#   OUT_DIR=...     keep the inputs, logs and JSON here (default: a new folder under /tmp)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NSTEPS="${1:-1000}"
SAMPLE="${2:-$ROOT/out/pack/default.sample}"
THREADS="${THREADS:-1 2}"
ROUNDS="${ROUNDS:-5}"
RATE="${RATE:-10}"
LAWS="${LAWS:-bonds granular}"
DEMCRETE="${DEMCRETE:-$ROOT/build/release/demcrete}"
LMP="${LMP:-lmp}"
MPIRUN="${MPIRUN:-mpirun}"
PY=/usr/bin/python3
[[ -x "$PY" ]] || PY=python3

die() { echo "compare_lammps.sh: error: $*" >&2; exit 1; }

[[ "$NSTEPS" =~ ^[1-9][0-9]*$ ]] || die "NSTEPS must be a positive integer, got '$NSTEPS'"
[[ "$ROUNDS" =~ ^[1-9][0-9]*$ ]] || die "ROUNDS must be a positive integer, got '$ROUNDS'"
[[ -n "${LAWS//[[:space:]]/}" ]] || die "LAWS is empty: allowed: bonds, granular or both"
for law in $LAWS; do
  [[ "$law" == bonds || "$law" == granular ]] ||
    die "LAWS = '$LAWS': '$law' is not a law here: allowed: bonds, granular"
done
[[ "$(tr ' ' '\n' <<<"$LAWS" | sed '/^$/d' | sort | uniq -d)" == "" ]] ||
  die "LAWS = '$LAWS' names a law twice"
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
BONDS=""
for law in $LAWS; do
  pairs=$("$PY" "$ROOT/scripts/lammps_bonds.py" "$SAMPLE" "$GAMMA" "$DT" "$NSTEPS" "$RATE" \
    "$OUT_DIR/lammps" "$law")
  [[ -z "$BONDS" || "$pairs" == "$BONDS" ]] || die "the laws' inputs hold $BONDS and $pairs pairs"
  BONDS="$pairs"
done
echo "== $LINKS links in demcrete, $BONDS pairs written for LAMMPS (gamma $GAMMA, dt $DT s)"
[[ "$BONDS" == "$LINKS" ]] || echo "   note: the pair and link counts differ" >&2

run_lammps() {  # LAW T R -> $OUT_DIR/lammps/log.LAW.jT.rR
  local law="$1" t="$2" r="$3" log="$OUT_DIR/lammps/log.$1.j$2.r$3"
  if [[ "$t" == 1 ]]; then
    (cd "$OUT_DIR/lammps" && "$LMP" -in "in.$law" -log "$log" >/dev/null) ||
      die "LAMMPS ($law, 1 rank) failed: $(grep -m1 ERROR "$log" || true) (see $log)"
  else
    (cd "$OUT_DIR/lammps" && "$MPIRUN" --allow-run-as-root -np "$t" "$LMP" -in "in.$law" \
      -log "$log" >/dev/null) ||
      die "LAMMPS ($law, $t ranks) failed: $(grep -m1 ERROR "$log" || true) (see $log)"
  fi
  grep -q "^Loop time of" "$log" || die "LAMMPS ($law, $t ranks) gave no loop time (see $log)"
}

for ((r = 1; r <= ROUNDS; ++r)); do
  for t in $THREADS; do
    echo "-- round $r, threads $t ($(uptime | sed 's/.*load average/load average/'))"
    "$DEMCRETE" bench --sample "$SAMPLE" --steps "$NSTEPS" --threads "$t" --strain-rate "$RATE" \
      >"$OUT_DIR/demcrete.j$t.r$r.json"
    for law in $LAWS; do run_lammps "$law" "$t" "$r"; done
  done
done
echo "== uptime at the end: $(uptime)"

"$PY" - "$OUT_DIR" "$THREADS" "$ROUNDS" "$BONDS" "$NSTEPS" "$LAWS" <<'EOF'
import json, re, statistics, sys
out, threads, rounds, bonds, nsteps = sys.argv[1], sys.argv[2].split(), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
laws = sys.argv[6].split()
names = {"bonds": "LAMMPS harmonic bonds", "granular": "LAMMPS granular (history, rolling, twisting)"}
print()
print("| code | threads | interaction updates/s, each round | median | per core (median) | demcrete / LAMMPS |")
print("|---|---|---|---|---|---|")
fmt = lambda xs: ", ".join("%.3g" % x for x in xs)
for t in threads:
    dem = [json.load(open("%s/demcrete.j%s.r%d.json" % (out, t, r)))["link_updates_per_s"] for r in range(1, rounds + 1)]
    md = statistics.median(dem)
    print("| demcrete | %s | %s | %.3g | %.3g | - |" % (t, fmt(dem), md, md / int(t)))
    for law in laws:
        lmp = []
        for r in range(1, rounds + 1):
            log = open("%s/lammps/log.%s.j%s.r%d" % (out, law, t, r)).read()
            m = re.search(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps", log, re.M)
            lmp.append(bonds * int(m.group(3)) / float(m.group(1)))
        ml = statistics.median(lmp)
        print("| %s | %s | %s | %.3g | %.3g | %.2f |" % (names[law], t, fmt(lmp), ml, ml / int(t), md / ml))
if "granular" in laws:
    # LAMMPS' own count of touching spheres (twice the pairs) at the first and last step
    log = open("%s/lammps/log.granular.j%s.r1" % (out, threads[0])).read()
    rows = re.findall(r"^\s*(\d+)\s+\S+\s+([0-9.eE+-]+)\s*$", log, re.M)
    if len(rows) >= 2:
        print()
        print("LAMMPS granular: %d pairs in contact at step %s, %d at step %s (the rate counts %d)"
              % (float(rows[0][1]) / 2, rows[0][0], float(rows[-1][1]) / 2, rows[-1][0], bonds))
hashes = {json.load(open("%s/demcrete.j%s.r%d.json" % (out, t, r)))["state_hash"] for t in threads for r in range(1, rounds + 1)}
path = json.load(open("%s/demcrete.j%s.r1.json" % (out, threads[0])))["simd_path"]
print()
print("demcrete: simd_path %s, state_hash %s in every run" % (path, ", ".join(sorted(hashes))))
EOF
