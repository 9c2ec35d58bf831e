#!/usr/bin/env bash
# Installs what is missing, builds the release, runs the main example and plots it.
# Today that is the two-sphere law driver on the paper's fig. 5 path and a shear path.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release > /dev/null
cmake --build --preset release -j "$(nproc)"
mkdir -p out/law
for example in fig5_link shear_link; do
  build/release/demcrete law "examples/law/$example.toml" --out "out/law/$example.csv"
  /usr/bin/python3 scripts/plot_law.py "out/law/$example.csv" "out/law/$example.png" > /dev/null
done
echo "demo: results in $(pwd)/out/law/ (fig5_link.csv/.png, shear_link.csv/.png)"
