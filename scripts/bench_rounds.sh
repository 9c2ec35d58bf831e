#!/usr/bin/env bash
# Alternated rounds of `demcrete bench` for two builds (an older one and this one), so that
# both see the same load on a shared machine: each round runs OLD then NEW on each thread
# count, one after the other. Prints `uptime` before each round, every run, and the medians.
# A measurement tool for docs/PERFORMANCE.md; not part of the test suite.
#
# Usage:  bash scripts/bench_rounds.sh OLD_BINARY [NEW_BINARY=build/release/demcrete]
#
# Environment (all optional):
#   ROUNDS=5  THREADS="1 2"  STEPS=1000  SAMPLE=out/pack/default.sample
#   OUT_DIR=...   keep the JSON here (default: a new folder under /tmp)
#   Any other variable (OMP_WAIT_POLICY, DEMCRETE_SIMD, ...) reaches both binaries.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OLD="${1:?usage: bench_rounds.sh OLD_BINARY [NEW_BINARY]}"
NEW="${2:-$ROOT/build/release/demcrete}"
ROUNDS="${ROUNDS:-5}"
THREADS="${THREADS:-1 2}"
STEPS="${STEPS:-1000}"
SAMPLE="${SAMPLE:-$ROOT/out/pack/default.sample}"
OUT_DIR="${OUT_DIR:-$(mktemp -d /tmp/bench_rounds.XXXXXX)}"
PY=/usr/bin/python3
[[ -x "$PY" ]] || PY=python3
mkdir -p "$OUT_DIR"
for b in "$OLD" "$NEW"; do [[ -x "$b" ]] || { echo "bench_rounds.sh: no binary $b" >&2; exit 1; }; done
[[ -f "$SAMPLE" ]] || { echo "bench_rounds.sh: no sample $SAMPLE (demcrete pack --out ...)" >&2; exit 1; }

echo "== bench_rounds.sh: $ROUNDS rounds, threads $THREADS, $STEPS steps, $SAMPLE"
echo "== old: $OLD"
echo "== new: $NEW"
for ((r = 1; r <= ROUNDS; ++r)); do
  echo "-- round $r: $(uptime)"
  for t in $THREADS; do
    for build in old new; do
      bin=$OLD
      [[ $build == new ]] && bin=$NEW
      json="$OUT_DIR/$build.j$t.r$r.json"
      "$bin" bench --sample "$SAMPLE" --steps "$STEPS" --threads "$t" >"$json"
      "$PY" -c "import json,sys; d=json.load(open(sys.argv[1]));
print('   %s -j%s: %.3g link-updates/s, state_hash %s' % (sys.argv[2], sys.argv[3],
      d['link_updates_per_s'], d['state_hash']))" "$json" "$build" "$t"
    done
  done
done
echo "== end: $(uptime)"

"$PY" - "$OUT_DIR" "$ROUNDS" "$THREADS" <<'EOF'
import json, statistics, sys
out, rounds, threads = sys.argv[1], int(sys.argv[2]), sys.argv[3].split()
def runs(build, t):
    return [json.load(open("%s/%s.j%s.r%d.json" % (out, build, t, r))) for r in range(1, rounds + 1)]
print()
print("| build | threads | link-updates/s, round by round | median | steps/s (median) |")
print("|---|---|---|---|---|")
for t in threads:
    for build in ("old", "new"):
        d = runs(build, t)
        u = [x["link_updates_per_s"] for x in d]
        print("| %s | %s | %s | %.3g | %.0f |" % (build, t, ", ".join("%.3g" % v for v in u),
              statistics.median(u), statistics.median(x["steps_per_s"] for x in d)))
if len(threads) > 1:
    for build in ("old", "new"):
        one = runs(build, threads[0])
        ratios = [b["link_updates_per_s"] / a["link_updates_per_s"]
                  for a, b in zip(one, runs(build, threads[-1]))]
        print("%s: %s threads / %s thread, round by round: %s (median %.2f)" % (build, threads[-1],
              threads[0], ", ".join("%.2f" % x for x in ratios), statistics.median(ratios)))
hashes = {x["state_hash"] for b in ("old", "new") for t in threads for x in runs(b, t)}
print("state_hash: %s" % ", ".join(sorted(hashes)))
EOF
