#!/usr/bin/env bash
# `demcrete law` end to end: the examples run and write the documented columns; bad
# configs exit non-zero with a one-line error naming the key; a failed run leaves an
# existing output untouched.
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"

for example in fig5_link shear_link; do
  "$bin" law "$root/examples/law/$example.toml" --out "$work/$example.csv" > "$work/stdout" ||
    fail "$example did not run"
  head -1 "$work/$example.csv" | grep -q '^step,D,eps,Fn,Fs,M,state,' || fail "$example header"
done
rows=$(($(wc -l < "$work/fig5_link.csv") - 1))
[ "$rows" -eq 1701 ] || fail "fig5_link has $rows rows, expected 1701"
for state in compression-linear compression-hardening tension softening broken; do
  grep -q ",$state," "$work/fig5_link.csv" || fail "fig5_link never in state $state"
done

# the tensile rate law at 100 1/s: the peak is T A_int times MC2010's factor, by hand
# 9e6 pi 1.5e-3^2 x 0.0062 (1e8)^(1/3) = 183.1 N (fig. 5's static 63.6 N), then rupture
"$bin" law "$root/examples/law/rate_link.toml" --out "$work/rate_link.csv" > "$work/stdout" ||
  fail "rate_link did not run"
peak=$(awk -F, 'NR > 1 && -$4 > m { m = -$4 } END { printf "%.1f", m }' "$work/rate_link.csv")
awk -v p="$peak" 'BEGIN { exit !(p > 182.2 && p < 183.2) }' ||
  fail "rate_link peaks at $peak N, not 183.1 N"
for state in tension softening broken; do
  grep -q ",$state," "$work/rate_link.csv" || fail "rate_link never in state $state"
done
sed 's/^tensile_rate_law = .*/tensile_rate_law = "cpm"/' "$root/examples/law/rate_link.toml" > "$work/bad_rate.toml"
expect_refused "$work/rate_link.csv" 'material.tensile_rate_law = "cpm"' 'mc2010' -- \
  "$bin" law "$work/bad_rate.toml" --out "$work/rate_link.csv"

# bad input: one line on stderr naming key and value, exit 2, earlier output intact
sed 's/^friction_angle_link = .*/friction_angle_link = 95/' "$root/examples/law/fig5_link.toml" > "$work/bad.toml"
expect_refused "$work/fig5_link.csv" 'material.friction_angle_link = 95' '[0, 90)' -- \
  "$bin" law "$work/bad.toml" --out "$work/fig5_link.csv"

"$bin" law "$work/missing.toml" --out "$work/x.csv" 2> "$work/stderr" && fail "accepted a missing file"
[ -e "$work/x.csv" ] && fail "missing config still wrote output"
echo "cli.law: ok"
