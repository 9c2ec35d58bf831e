#!/usr/bin/env bash
# Installs the Debian packages demcrete needs to build, test and plot; installs only what
# is missing, so it is cheap to run again.
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config clang-format clang libomp-dev
  ccache            # the four builds of scripts/test.sh reuse what an earlier one compiled
  libclang-rt-14-dev  # libFuzzer and the sanitizers' runtimes for clang 14 (tests/fuzz)
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libgtest-dev libbenchmark-dev libnlopt-cxx-dev
  python3-numpy python3-matplotlib
  pybind11-dev python3-pytest   # the Python module (python/) and its tests
  chromium          # the campaign report test loads report.html headless
  slurm-wlm munge   # the Slurm launcher's test runs a one-node cluster (tests/regression/slurm_cli.sh)
  libopenmpi-dev openmpi-bin   # one run on many ranks (DEMCRETE_MPI, docs/CLUSTER.md)
  help2man dpkg-dev lintian   # the man page, the package's dpkg-shlibdeps and its check (docs/INSTALL.md)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
