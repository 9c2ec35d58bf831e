#!/usr/bin/env bash
# The bench at 10^4, 10^5 and 10^6 spheres (the paper's box, compacity 0.615, seed 1, radii
# shrinking with the count): link-updates/s and the peak resident memory (/usr/bin/time -v)
# of `demcrete bench --sample`, for one or more builds, one after the other per size. Makes
# the samples first where they are missing (10^6: minutes). A measurement tool for
# docs/PERFORMANCE.md; not part of the test suite.
#
# Usage:  bash scripts/bench_scale.sh [BINARY...]   (default: build/release/demcrete)
#
# Environment (all optional):
#   SIZES="10000 100000 1000000"   STEPS="1000 1000 300" (one per size)   THREADS=1
#   SAMPLES=out/scale   where the samples are (and go)
#   OUT_DIR=...         keep the JSON and the time reports here (default: under /tmp)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BINARIES=("$@")
((${#BINARIES[@]})) || BINARIES=("$ROOT/build/release/demcrete")
read -r -a SIZES <<<"${SIZES:-10000 100000 1000000}"
read -r -a STEPS <<<"${STEPS:-1000 1000 300}"
THREADS="${THREADS:-1}"
SAMPLES="${SAMPLES:-$ROOT/out/scale}"
OUT_DIR="${OUT_DIR:-$(mktemp -d /tmp/bench_scale.XXXXXX)}"
PY=/usr/bin/python3
[[ -x "$PY" ]] || PY=python3
((${#STEPS[@]} == ${#SIZES[@]})) || { echo "bench_scale.sh: one STEPS per size" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "bench_scale.sh: needs /usr/bin/time (Debian: time)" >&2; exit 1; }
mkdir -p "$SAMPLES" "$OUT_DIR"

echo "== bench_scale.sh: sizes ${SIZES[*]}, steps ${STEPS[*]}, threads $THREADS"
for n in "${SIZES[@]}"; do
  sample="$SAMPLES/$n.sample"
  [[ -f "$sample" ]] && continue
  printf '[pack]\nn_particles = %s\n' "$n" >"$SAMPLES/$n.toml"
  echo "-- packing $n spheres ($(uptime | sed 's/.*load average/load average/'))"
  /usr/bin/time -v "${BINARIES[0]}" pack "$SAMPLES/$n.toml" --out "$sample" \
    >"$SAMPLES/$n.pack.json" 2>"$SAMPLES/$n.pack.time"
  grep -E "Elapsed|Maximum resident" "$SAMPLES/$n.pack.time" | sed 's/^\s*/   /'
done

for i in "${!SIZES[@]}"; do
  n=${SIZES[$i]}
  for b in "${!BINARIES[@]}"; do
    tag="b$b.n$n"
    echo "-- $n spheres, ${BINARIES[$b]} ($(uptime | sed 's/.*load average/load average/'))"
    /usr/bin/time -v "${BINARIES[$b]}" bench --sample "$SAMPLES/$n.sample" --steps "${STEPS[$i]}" \
      --threads "$THREADS" >"$OUT_DIR/$tag.json" 2>"$OUT_DIR/$tag.time"
  done
done
echo "== end: $(uptime)"

"$PY" - "$OUT_DIR" "${#BINARIES[@]}" "${SIZES[@]}" <<'EOF'
import json, re, sys
out, builds, sizes = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
print()
print("| build | spheres | links | steps | link-updates/s | peak RSS [MB] | per sphere [KB] | state_hash |")
print("|---|---|---|---|---|---|---|---|")
for b in range(builds):
    for n in sizes:
        d = json.load(open("%s/b%d.n%s.json" % (out, b, n)))
        rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)",
                            open("%s/b%d.n%s.time" % (out, b, n)).read()).group(1)) * 1024
        print("| %d | %s | %d | %d | %.3g | %.0f | %.2f | %s |" % (b, n, d["n_links"], d["steps"],
              d["link_updates_per_s"], rss / 1e6, rss / 1e3 / int(n), d["state_hash"]))
EOF
