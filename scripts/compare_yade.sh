#!/usr/bin/env bash
# Side-by-side time-loop benchmark: demcrete's `bench` against YADE (Debian package `yade`)
# on the same sample and the same number of steps, one run after the other, on this machine.
# A measurement tool for docs/PERFORMANCE.md; not part of the test suite.
#
# Usage:  bash scripts/compare_yade.sh [NSTEPS=1000] [SAMPLE=../shared/peers/yade/pack_10k.spheres]
#
# Runs, for each thread count (THREADS, default "1 2"):
#   demcrete bench --import SAMPLE --interaction-range 1.37 --steps NSTEPS --threads T
#   SAMPLE=... RESULTS=... yade -jT -n -x bench_cpm.py NSTEPS             (YADE CPM)
#   SAMPLE=... RESULTS=... yade -jT -n -x bench_cohfrict.py NSTEPS eqdist (YADE CohFrict, moments)
# and prints `uptime` first and a table at the end (the ratio column is demcrete / that YADE
# row, at the same thread count). The machines are noisy: compare ratios, not times.
#
# Environment (all optional):
#   THREADS="1 2"         thread counts
#   COHFRICT=1            0 skips the CohFrict runs
#   DEMCRETE=build/release/demcrete
#   YADE=yade             the yade launcher
#   YADE_PEER_DIR=../shared/peers/yade   where bench_cpm.py, bench_cohfrict.py, common.py are
#   YADE_TIMING_STEPS=50  steps of YADE's separate, untimed cost-breakdown run (not in wall_s)
#   RUN_TIMEOUT=1800      seconds per run before it is killed
#   DEMCRETE_RETRIES=3    tries of a demcrete run (the binary may be mid-rebuild), RETRY_WAIT=60 s apart
#   OUT_DIR=...           keep the logs and JSON here (default: a new folder under /tmp)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NSTEPS="${1:-1000}"
PEER_DIR="${YADE_PEER_DIR:-$ROOT/../shared/peers/yade}"
SAMPLE="${2:-$PEER_DIR/pack_10k.spheres}"
THREADS="${THREADS:-1 2}"
COHFRICT="${COHFRICT:-1}"
DEMCRETE="${DEMCRETE:-$ROOT/build/release/demcrete}"
YADE="${YADE:-yade}"
YADE_TIMING_STEPS="${YADE_TIMING_STEPS:-50}"
RUN_TIMEOUT="${RUN_TIMEOUT:-1800}"
DEMCRETE_RETRIES="${DEMCRETE_RETRIES:-3}"
RETRY_WAIT="${RETRY_WAIT:-60}"
PY=/usr/bin/python3
[[ -x "$PY" ]] || PY=python3

die() { echo "compare_yade.sh: error: $*" >&2; exit 1; }

[[ "$NSTEPS" =~ ^[1-9][0-9]*$ ]] || die "NSTEPS must be a positive integer, got '$NSTEPS'"
command -v "$YADE" >/dev/null 2>&1 ||
  die "'$YADE' not found: YADE is not installed (Debian: apt-get install -y yade)"
[[ -f "$SAMPLE" ]] || die "sample file not found: $SAMPLE"
SAMPLE="$(cd "$(dirname "$SAMPLE")" && pwd)/$(basename "$SAMPLE")"
for f in bench_cpm.py bench_cohfrict.py common.py; do
  [[ -f "$PEER_DIR/$f" ]] || die "YADE script not found: $PEER_DIR/$f (set YADE_PEER_DIR)"
done

OUT_DIR="${OUT_DIR:-$(mktemp -d /tmp/compare_yade.XXXXXX)}"
mkdir -p "$OUT_DIR/yade"
OUT_DIR="$(cd "$OUT_DIR" && pwd)"
# the YADE scripts read common.py beside themselves: run copies in the scratch folder
cp "$PEER_DIR"/bench_cpm.py "$PEER_DIR"/bench_cohfrict.py "$PEER_DIR"/common.py "$OUT_DIR/yade/"

echo "== compare_yade.sh: $NSTEPS steps, threads: $THREADS, sample: $SAMPLE"
echo "== date: $(date)"
echo "== uptime: $(uptime)"
echo "== host: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
echo "== yade: $(command -v "$YADE"); logs and JSON in $OUT_DIR"

run_demcrete() {  # T -> $OUT_DIR/demcrete_jT.json
  local t="$1" json="$OUT_DIR/demcrete_j$1.json" log="$OUT_DIR/demcrete_j$1.log" try
  for ((try = 1; try <= DEMCRETE_RETRIES; ++try)); do
    if [[ -x "$DEMCRETE" ]] &&
      timeout "$RUN_TIMEOUT" "$DEMCRETE" bench --import "$SAMPLE" --interaction-range 1.37 \
        --steps "$NSTEPS" --threads "$t" >"$json" 2>"$log"; then
      return 0
    fi
    echo "   demcrete run failed or binary missing ($DEMCRETE), try $try/$DEMCRETE_RETRIES" >&2
    [[ -s "$log" ]] && tail -3 "$log" >&2
    ((try < DEMCRETE_RETRIES)) && sleep "$RETRY_WAIT"
  done
  rm -f "$json"
  die "demcrete bench failed $DEMCRETE_RETRIES times (build it: cmake --preset release && cmake --build --preset release)"
}

run_yade() {  # NAME T SCRIPT ARGS... -> $OUT_DIR/NAME_jT.json (from the RESULT line)
  local name="$1" t="$2" script="$3"
  shift 3
  local log="$OUT_DIR/${name}_j$t.log" json="$OUT_DIR/${name}_j$t.json" rc=0
  (cd "$OUT_DIR/yade" && SAMPLE="$SAMPLE" RESULTS="$OUT_DIR/yade" \
    timeout "$RUN_TIMEOUT" "$YADE" -j"$t" -n -x "$script" "$@") >"$log" 2>&1 || rc=$?
  if ! grep -m1 '^RESULT ' "$log" | sed 's/^RESULT //' >"$json" || [[ ! -s "$json" ]]; then
    rm -f "$json"
    echo "   $name -j$t gave no RESULT line (exit status $rc); last lines of $log:" >&2
    tail -5 "$log" >&2
    return 1
  fi
  ((rc == 0)) || echo "   note: $name -j$t exited with status $rc after printing its RESULT" >&2
}

failed=()
for t in $THREADS; do
  echo "-- threads $t: demcrete bench ($(uptime | sed 's/.*load average/load average/'))"
  run_demcrete "$t"
  echo "-- threads $t: YADE CPM ($(uptime | sed 's/.*load average/load average/'))"
  run_yade yade_cpm "$t" bench_cpm.py "$NSTEPS" "$YADE_TIMING_STEPS" || failed+=("yade_cpm -j$t")
  if [[ "$COHFRICT" != 0 ]]; then
    echo "-- threads $t: YADE CohFrict eqdist ($(uptime | sed 's/.*load average/load average/'))"
    run_yade yade_cohfrict "$t" bench_cohfrict.py "$NSTEPS" eqdist "$YADE_TIMING_STEPS" ||
      failed+=("yade_cohfrict -j$t")
  fi
done
echo "== uptime at the end: $(uptime)"

"$PY" - "$OUT_DIR" "$THREADS" <<'EOF'
import json, os, sys
out, threads = sys.argv[1], sys.argv[2].split()
rows = []  # (code, threads, steps, wall, steps/s, updates/s, interactions)
def load(name):
    p = os.path.join(out, name)
    return json.load(open(p)) if os.path.exists(p) else None
for t in threads:
    d = load("demcrete_j%s.json" % t)
    if d:
        rows.append(("demcrete", t, d["steps"], d["wall_s"], d["steps_per_s"], d["link_updates_per_s"],
                     "%d links" % d["n_links"], d))
    for name, label in (("yade_cpm", "YADE CPM"), ("yade_cohfrict", "YADE CohFrict eqdist")):
        y = load("%s_j%s.json" % (name, t))
        if y:
            rows.append((label, t, y["nsteps"], y["wall_s"], y["steps_per_s"], y["interaction_updates_per_s"],
                         "%d-%d interactions" % (y["nInteractions_start"], y["nInteractions_end"]), y))
dem = {r[1]: r for r in rows if r[0] == "demcrete"}
print()
print("| code | threads | steps | wall_s | steps/s | interaction updates/s | interactions | demcrete/YADE steps/s | demcrete/YADE updates/s |")
print("|---|---|---|---|---|---|---|---|---|")
for code, t, steps, wall, sps, ups, inter, _ in rows:
    r1 = r2 = "-"
    if code != "demcrete" and t in dem:
        r1 = "%.2f" % (dem[t][4] / sps)
        r2 = "%.2f" % (dem[t][5] / ups)
    print("| %s | %s | %d | %.3f | %.1f | %.3g | %s | %s | %s |" % (code, t, steps, wall, sps, ups, inter, r1, r2))
print()
for code, t, *_, j in rows:
    if code == "demcrete":
        print("demcrete -j%s: state_hash %s, broken_links %s, n_contacts %s at the end" %
              (t, j.get("state_hash"), j.get("broken_links"), j.get("n_contacts")))
    else:
        print("%s -j%s: %d links after step 1, loadavg %s -> %s, cost shares %s" %
              (code, t, j.get("nLinks_afterStep1", 0), j.get("loadavg_before"), j.get("loadavg_after"),
               j.get("breakdown_share")))
EOF

if ((${#failed[@]})); then
  die "these runs failed: ${failed[*]} (see the logs in $OUT_DIR)"
fi
