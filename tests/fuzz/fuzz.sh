#!/usr/bin/env bash
# tests/fuzz/fuzz.sh BUILD_DIR [SECONDS]: runs each libFuzzer target of BUILD_DIR (the `fuzz`
# preset) for SECONDS (default 20) from its seeds (seeds/NAME/; the config target also every
# TOML of examples/, the checkpoint target a checkpoint it writes) and its regression inputs
# (regressions/NAME/). An input that crashes, leaks, times out (10 s) or allocates more than
# 512 MB fails the script; it is left in BUILD_DIR/fuzz-artifacts/ to become a regression
# input (copy it to regressions/NAME/ with the fix). The targets run side by side, one per
# core.
set -u
build=$1
seconds=${2:-20}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts=$build/fuzz-artifacts
mkdir -p "$artifacts"
# one target: its corpus, then libFuzzer; its report in $work/NAME.report, failure in NAME.failed
fuzz_one() {
  local target=$1 binary=$build/tests/fuzz/${1}_fuzz corpus=$work/$1 n=0
  mkdir -p "$corpus"
  for folder in "$here/seeds/$target" "$here/regressions/$target"; do
    [ -d "$folder" ] && find "$folder" -maxdepth 1 -type f -exec cp {} "$corpus/" \;
  done
  case $target in
    config)
      while IFS= read -r f; do n=$((n + 1)); cp "$f" "$corpus/example$n.toml"; done \
        < <(find "$root/examples" -name '*.toml' | sort) ;;
    checkpoint) DEMCRETE_FUZZ_WRITE_SEED=$corpus/seed.checkpoint "$binary" || touch "$work/$target.failed" ;;
  esac
  if "$binary" -max_total_time="$seconds" -timeout=10 -malloc_limit_mb=512 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/$target-" "$corpus" > "$work/$target.log" 2>&1; then
    echo "fuzz $target: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$target.log" |
      grep -o '[0-9]*$') runs in ${seconds} s, $(ls "$corpus" | wc -l) inputs in the corpus" \
      > "$work/$target.report"
  else
    touch "$work/$target.failed"
    { echo "FAIL: fuzz $target: $(ls "$artifacts" | grep "^$target-" | tr '\n' ' ')"
      grep -A 30 -m 1 'ERROR\|==ERROR\|runtime error\|deadly signal' "$work/$target.log" | head -40
    } > "$work/$target.report"
  fi
}

# the targets side by side, one per core (libFuzzer runs one thread)
targets=(config units sample_file target_curves checkpoint)
parallel=$(nproc)
running=0
for target in "${targets[@]}"; do
  fuzz_one "$target" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then wait -n; running=$((running - 1)); fi
done
wait
status=0
for target in "${targets[@]}"; do
  cat "$work/$target.report" 2>/dev/null || echo "FAIL: fuzz $target: no report"
  [ -e "$work/$target.failed" ] && status=1
done
exit $status
