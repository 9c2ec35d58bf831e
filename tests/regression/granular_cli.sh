#!/usr/bin/env bash
# The granular triaxial example (examples/quick/granular_triaxial_100k.toml: links = false,
# 100 kPa), shortened: no links, the lateral stresses held at 100 kPa within 1 % while the
# platens load, q rising, a small inertial number, the same state_hash on one and two
# threads; a link key with links = false is refused (one line, exit 2, nothing written).
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"

strain=0.004
sed "s/^axial_strain_limit = .*/axial_strain_limit = $strain/" \
  "$root/examples/quick/granular_triaxial_100k.toml" > "$work/granular.toml"
grep -q "^axial_strain_limit = $strain\$" "$work/granular.toml" || fail "no axial_strain_limit"
grep -q '^links = false$' "$work/granular.toml" || fail "the example is not granular"
for threads in 1 2; do
  "$bin" run "$work/granular.toml" --out "$work/t$threads" --threads $threads --no-plot \
    > /dev/null 2> "$work/log$threads" || fail "$threads threads: $(tail -3 "$work/log$threads")"
done
[ "$(hash_of "$work/t1/summary.json")" = "$(hash_of "$work/t2/summary.json")" ] ||
  fail "1 and 2 threads: $(hash_of "$work/t1/summary.json") $(hash_of "$work/t2/summary.json")"

/usr/bin/python3 - "$work/t1" <<'PY' || fail "granular run: see above"
import csv, json, sys
run = sys.argv[1]
s = json.load(open(f"{run}/summary.json"))
problems = []
for key, want in (("links", False), ("n_links", 0), ("mean_links", 0), ("broken_links", 0),
                  ("interaction_range", None)):
    if s.get(key, "absent") != want:
        problems.append(f"{key} = {s.get(key, 'absent')}, expected {want}")
if not 0 < s["inertial_number"] < 1e-3:
    problems.append(f"inertial_number {s['inertial_number']}")
rows = list(csv.DictReader(open(f"{run}/curve.csv")))
dev = [r for r in rows if r["stage"] == "deviatoric"]
if len(dev) < 5:
    problems.append(f"{len(dev)} rows of the deviatoric stage")
else:
    for r in dev:
        for col in ("s2", "s3"):
            if abs(float(r[col]) - 1e5) > 0.01 * 1e5:
                problems.append(f"step {r['step']}: {col} = {r[col]}, not 100 kPa within 1 %")
                break
        for col in ("n_tension", "n_softening", "n_compression_linear", "n_compression_hardening"):
            if int(float(r[col])) != 0:
                problems.append(f"step {r['step']}: {col} = {r[col]} without links")
    q = [float(r["q"]) for r in dev]
    if not q[-1] > q[0] + 1e4:
        problems.append(f"q did not rise: {q[0]} to {q[-1]}")
    if int(float(dev[-1]["n_contact"])) <= 0:
        problems.append("no contacts")
print("\n".join(problems))
sys.exit(1 if problems else 0)
PY

# a link key of a granular material: refused, the earlier results untouched
sed 's/^links = false$/links = false\ncohesion = "4 MPa"/' "$work/granular.toml" > "$work/bad.toml"
expect_refused "$work/t1/summary.json" 'material.cohesion = "4 MPa"' 'links = false' -- \
  "$bin" run "$work/bad.toml" --out "$work/t1"
"$bin" run "$work/bad.toml" --out "$work/t1" 2> /dev/null
[ $? -eq 2 ] || fail "a link key with links = false: exit status not 2"
echo "granular: ok"
