#!/usr/bin/env bash
# `demcrete bench` end to end on a small generated sample: the documented JSON fields, the
# same state hash for 1 and 2 threads and for every build of the link loop this CPU runs
# (bitwise reproducibility), one-line errors.
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"

"$bin" pack "$root/examples/pack/small.toml" --out "$work/s.sample" > /dev/null || fail "pack"
for t in 1 2; do
  "$bin" bench --sample "$work/s.sample" --steps 30 --threads "$t" > "$work/b$t.json" ||
    fail "bench --threads $t"
done
for key in n_particles n_links n_contacts steps threads wall_s steps_per_s link_updates_per_s \
           particle_steps_per_s dt critical_dt simd_path state_hash ranks ghost_share halo_bytes_per_step; do
  grep -q "\"$key\"" "$work/b1.json" || fail "no $key in the report"
done
h1=$(grep state_hash "$work/b1.json"); h2=$(grep state_hash "$work/b2.json")
[ "$h1" = "$h2" ] || fail "1 and 2 threads differ: $h1 / $h2"
grep -q '"steps": 30' "$work/b1.json" || fail "steps not reported"
for path in scalar avx2 avx512; do
  DEMCRETE_SIMD=$path "$bin" bench --sample "$work/s.sample" --steps 30 --threads 2 \
    > "$work/p.json" 2> "$work/p.err" || fail "bench with DEMCRETE_SIMD=$path"
  if grep -q "\"simd_path\": \"$path\"" "$work/p.json"; then
    hp=$(grep state_hash "$work/p.json")
    [ "$hp" = "$h1" ] || fail "the $path link loop differs: $hp / $h1"
  else  # not on this CPU: the warning names it, and the fastest path runs
    grep -q "DEMCRETE_SIMD=$path is not available" "$work/p.err" || fail "no warning for $path"
  fi
done

"$bin" bench --steps 0 2> "$work/err" && fail "accepted --steps 0"
[ "$(wc -l < "$work/err")" -eq 1 ] || fail "error not one line"
grep -q -- '--steps = 0' "$work/err" || fail "error does not name the option and value"
echo "cli.bench: ok"
