#!/usr/bin/env bash
# `demcrete law` end to end: the examples run and write the documented columns; bad
# configs exit non-zero with a one-line error naming the key; a failed run leaves an
# existing output untouched.
set -u
bin=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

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

# bad input: one line on stderr naming key and value, exit 2, earlier output intact
cp "$work/fig5_link.csv" "$work/keep.csv"
sed 's/^friction_angle_link = .*/friction_angle_link = 95/' "$root/examples/law/fig5_link.toml" > "$work/bad.toml"
"$bin" law "$work/bad.toml" --out "$work/fig5_link.csv" 2> "$work/stderr" && fail "accepted a 95 degree angle"
[ "$(wc -l < "$work/stderr")" -eq 1 ] || fail "error is not one line: $(cat "$work/stderr")"
grep -q 'material.friction_angle_link = 95' "$work/stderr" || fail "error does not name key and value"
grep -q '\[0, 90)' "$work/stderr" || fail "error does not say what is allowed"
cmp -s "$work/fig5_link.csv" "$work/keep.csv" || fail "failed run changed the earlier output"
ls "$work" | grep -q tmp && fail "temporary file left behind"

"$bin" law "$work/missing.toml" --out "$work/x.csv" 2> "$work/stderr" && fail "accepted a missing file"
[ -e "$work/x.csv" ] && fail "missing config still wrote output"
echo "cli.law: ok"
