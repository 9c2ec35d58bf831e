#!/usr/bin/env bash
# 1 rank x 2 threads against 2 ranks x 1 thread, alternated rounds (docs/PERFORMANCE.md,
# "Scaling"): each round `demcrete bench --threads 2`, then the same under `mpirun -n 2` with
# one thread a rank; the reports go to OUT/t2_R.json and OUT/r2_R.json.
#   scripts/bench_ranks.sh SAMPLE STEPS ROUNDS OUT [DEMCRETE]
set -u
sample=$1 steps=$2 rounds=$3 out=$4
bin=${5:-build/release/demcrete}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
mkdir -p "$out"
for r in $(seq "$rounds"); do
  echo "round $r, load average $(cut -d' ' -f1 /proc/loadavg)"
  "$bin" bench --sample "$sample" --steps "$steps" --threads 2 > "$out/t2_$r.json"
  mpirun -n 2 --bind-to core "$bin" bench --sample "$sample" --steps "$steps" --threads 1 \
    > "$out/r2_$r.json"
done
for f in "$out"/*.json; do
  /usr/bin/python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print(sys.argv[1], \
'%.3e' % d['link_updates_per_s'], 'ghosts', d['ghost_share'], 'halo_s', d['halo_s'], \
d['state_hash'])" "$f"
done
