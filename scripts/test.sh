#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: the release build (OpenMP,
# -O3, -ffp-contract=off), the dev build (Debug with ASan and UBSan) and a clang release
# build, plus the clang-format check.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)

# formatting is checked, not fixed
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run -Werror

for preset in release dev clang; do
  cmake --preset "$preset" > /dev/null
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset" -j "$jobs"
done
