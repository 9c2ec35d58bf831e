#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: the release build (OpenMP,
# -O3, -ffp-contract=off), the dev build (Debug with ASan and UBSan) and a clang release
# build, plus the clang-format check, then each fuzz target for 20 s (DEMCRETE_FUZZ_SECONDS).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)
# ccache (CMakeLists.txt) shares its objects between clones in any folder: paths under the
# clone are hashed relative to it, and not the build folder (only debug info names it)
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1

# formatting is checked, not fixed
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run -Werror

for preset in release dev clang; do
  cmake --preset "$preset" > /dev/null
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset" -j "$jobs"
done

# the fuzz targets (clang, libFuzzer, ASan, UBSan), each for a short fixed time
# (docs/RELIABILITY.md); their regression inputs ran above, in every build
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j "$jobs"
bash tests/fuzz/fuzz.sh build/fuzz "${DEMCRETE_FUZZ_SECONDS:-20}"
