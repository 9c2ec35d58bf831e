#!/usr/bin/env bash
# The Debian package, as a user without the source tree gets it: cpack -G DEB makes
# demcrete_VERSION_ARCH.deb, which is unpacked into a scratch root (dpkg -x); from a
# folder outside the source and build trees, in a clean environment (no PYTHONPATH, no
# DEMCRETE_* variable), the unpacked demcrete prints its build record, runs a quick
# example from its share/demcrete/examples with its plots, runs the quick campaign with its
# report, and the unpacked Python module runs a quick example; none of them may use the
# source or build tree. Usage: package_cli.sh BINARY SOURCE_DIR BUILD_DIR
set -u
bin=$1
root=$2
build=$3
source "$(dirname "$0")/common.sh"

# the package, made in the scratch folder (the build folder's own packages stay as they are)
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/pkg" > "$work/cpack.log" 2>&1 ||
  fail "cpack: $(tail -5 "$work/cpack.log")"
version=$("$bin" --version | head -1 | cut -d' ' -f2)
arch=$(dpkg --print-architecture)
deb="$work/pkg/demcrete_${version}_${arch}.deb"
[ -f "$deb" ] || fail "no $(basename "$deb"): $(ls "$work/pkg")"
# Debian's checker: no errors (its warnings and notes: docs/INSTALL.md)
if command -v lintian > /dev/null; then
  lintian --fail-on error "$deb" > "$work/lintian.log" 2>&1 ||
    fail "lintian: $(grep -m3 '^E:' "$work/lintian.log")"
fi

# what it declares: the shared libraries dpkg-shlibdeps found, the interpreter, the plots'
depends=$(dpkg-deb -f "$deb" Depends)
for d in libc6 libgomp1 libstdc++6 libfmt python3-numpy python3-matplotlib 'python3 (<<'; do
  grep -qF "$d" <<< "$depends" || fail "Depends lacks $d: $depends"
done
# its prerm takes the byte code Python writes beside its files (apt-get remove leaves nothing)
dpkg-deb -I "$deb" prerm | grep -q 'dist-packages/demcrete/__pycache__' || fail "no prerm"
# what it holds
dpkg-deb -c "$deb" > "$work/contents"
for f in ./usr/bin/demcrete ./usr/share/demcrete/scripts/plot_run.py \
  ./usr/share/demcrete/scripts/report.py ./usr/share/demcrete/examples/quick/triaxial_50.toml \
  ./usr/lib/python3/dist-packages/demcrete/__init__.py ./usr/share/man/man1/demcrete.1.gz \
  ./usr/share/bash-completion/completions/demcrete ./usr/share/doc/demcrete/copyright \
  ./usr/share/doc/demcrete/docs/CLI.md; do
  grep -q " $f\$" "$work/contents" || fail "the package lacks $f"
done
grep -q ' ./usr/lib/python3/dist-packages/demcrete/_demcrete.*\.so$' "$work/contents" ||
  fail "the package lacks the Python extension"
! grep -q '__pycache__\|\.pyc$' "$work/contents" || fail "the package holds compiled Python"

dpkg -x "$deb" "$work/root" || fail "dpkg -x"
usr="$work/root/usr"
# no path of the source or build tree inside the installed programs
for f in "$usr/bin/demcrete" "$usr"/lib/python3/dist-packages/demcrete/_demcrete*.so; do
  ! grep -qaF -e "$root/scripts" -e "$build/demcrete" "$f" || fail "$f names the source tree"
done

# a clean environment: PATH with the unpacked bin first, a HOME of its own, nothing else
mkdir -p "$work/home" "$work/elsewhere"
cd "$work/elsewhere" || fail "cd"
clean() {
  env -i PATH="$usr/bin:/usr/bin:/bin" HOME="$work/home" OMP_NUM_THREADS=2 MPLBACKEND=Agg "$@"
}
[ "$(clean sh -c 'command -v demcrete')" = "$usr/bin/demcrete" ] || fail "demcrete on PATH"
# every installed script imports: none needs a module the package left out
for s in "$usr"/share/demcrete/scripts/*.py; do
  m=$(basename "$s" .py)
  (cd "$usr/share/demcrete/scripts" && clean /usr/bin/python3 -c "import $m") > import.log 2>&1 ||
    fail "installed script $m does not import: $(tail -1 import.log)"
done

# the build record
clean demcrete --version > version.txt || fail "--version"
for key in "demcrete $version" "commit: " "compiler: " "simd paths: scalar"; do
  grep -q "^$key" version.txt || fail "--version lacks '$key': $(cat version.txt)"
done

# a quick lab test from the installed examples, with its plots
clean demcrete run "$usr/share/demcrete/examples/quick/triaxial_50.toml" --out t \
  > run.log 2>&1 || fail "run: $(tail -3 run.log)"
for f in curve.csv summary.json plots/overview.png; do
  [ -s "t/$f" ] || fail "run: no t/$f ($(ls t t/plots 2>&1 | tr '\n' ' '))"
done
/usr/bin/python3 - t/summary.json version.txt <<'PY' || fail "summary.json's build record"
import json, sys
build = json.load(open(sys.argv[1]))["build"]
lines = dict(l.split(": ", 1) for l in open(sys.argv[2]).read().splitlines()[1:])
assert build["version"] == open(sys.argv[2]).readline().split()[1], build
assert build["commit"] == lines["commit"] and build["compiler"] == lines["compiler"], build
assert " ".join(build["simd_paths"]) == lines["simd paths"], build
PY
rm -rf t/plots
clean demcrete plot t > plot.log 2>&1 || fail "plot: $(tail -3 plot.log)"
[ -s t/plots/overview.png ] || fail "plot: no plots"

# the quick campaign from the installed examples (its material file is relative to it), with
# its child runs started from the unpacked binary and its report
clean demcrete campaign "$usr/share/demcrete/examples/quick/campaign.toml" --out c --jobs 2 \
  > campaign.log 2>&1 || fail "campaign: $(tail -3 campaign.log)"
[ -s c/report.html ] || fail "campaign: no report.html"
for t in uniaxial_compression hydrostatic_650 triaxial_50 triaxial_200; do
  [ -s "c/$t/summary.json" ] || fail "campaign: no $t/summary.json"
done

# the Python module of the package: its dist-packages is the only folder added to the path
clean /usr/bin/python3 - "$usr" <<'PY' > python.log 2>&1 || fail "python: $(tail -5 python.log)"
import os, sys
usr = sys.argv[1]
sys.path.insert(0, os.path.join(usr, "lib/python3/dist-packages"))  # before an installed one
import demcrete
assert demcrete.__file__.startswith(usr), demcrete.__file__
assert demcrete.program == os.path.join(usr, "bin/demcrete"), demcrete.program
assert demcrete.build["version"] == demcrete.__version__, demcrete.build
r = demcrete.run_test(os.path.join(usr, "share/demcrete/examples/quick/uniaxial_tension.toml"),
                      out="py")
assert r.finished and r.summary["build"] == demcrete.build, r.summary["build"]
assert os.path.exists("py/curve.csv")
PY
echo "package: ok ($(basename "$deb"))"
