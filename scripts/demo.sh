#!/usr/bin/env bash
# Installs what is missing, builds the release, runs the main examples and plots them.
# Today: the two-sphere law driver on the paper's fig. 5 path and a shear path, the
# 2,000-sphere sample with its report, a short timed run of the time loop on it, and the
# quick campaign of lab tests with its report.
set -euo pipefail
cd "$(dirname "$0")/.."
# threads that wait sleep instead of spinning: far faster on a shared machine
# (docs/PERFORMANCE.md), about the same on a quiet one
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
bash scripts/install-deps.sh
cmake --preset release > /dev/null
cmake --build --preset release -j "$(nproc)"
mkdir -p out/law
for example in fig5_link shear_link; do
  build/release/demcrete law "examples/law/$example.toml" --out "out/law/$example.csv"
  /usr/bin/python3 scripts/plot_law.py "out/law/$example.csv" "out/law/$example.png" > /dev/null
done
mkdir -p out/pack
build/release/demcrete pack examples/pack/small.toml --out out/pack/small.sample > out/pack/small.json
/usr/bin/python3 scripts/plot_sample.py out/pack/small.json out/pack/small.png > /dev/null
build/release/demcrete bench --sample out/pack/small.sample --steps 500 > out/pack/small_bench.json
# the quick campaign on a 2,000-sphere sample (uniaxial compression, hydrostatic to
# 650 MPa, triaxial at 50 and 200 MPa), two tests at a time, with its report, plots and
# ParaView snapshots, with the calibrated parameters (examples/paper/calibrated.toml)
build/release/demcrete campaign examples/quick/campaign.toml --out out/quick/campaign > /dev/null
echo "demo: results in $(pwd)/out/"
echo "  law/fig5_link.csv .png, law/shear_link.csv .png   two-sphere law (paper fig. 5)"
echo "  pack/small.sample .json .png                       2,000-sphere sample and its report"
echo "  pack/small_bench.json                              500 steps of the time loop on it"
echo "  quick/campaign/report.html                         the quick campaign's report"
echo "  quick/campaign/TEST/   each test: curve.csv, summary.json, plots/*.png .svg,"
echo "      spheres.pvd and interactions.pvd (open them in ParaView)"
