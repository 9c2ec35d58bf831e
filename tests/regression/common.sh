# Sourced by the regression scripts: a scratch folder removed on exit, and `fail`.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# expect_refused FILE FRAGMENT... -- COMMAND...: COMMAND must fail with one line on stderr
# holding every FRAGMENT, leave FILE (an earlier result) as it was and no temporary file
expect_refused() {
  local kept=$1 fragments=()
  shift
  while [ "$1" != "--" ]; do fragments+=("$1"); shift; done
  shift
  cp "$kept" "$work/kept.copy"
  "$@" 2> "$work/stderr" && fail "accepted: $*"
  [ "$(wc -l < "$work/stderr")" -eq 1 ] || fail "error is not one line: $(cat "$work/stderr")"
  for f in "${fragments[@]}"; do
    grep -qF -- "$f" "$work/stderr" || fail "error lacks '$f': $(cat "$work/stderr")"
  done
  cmp -s "$kept" "$work/kept.copy" || fail "failed run changed the earlier output"
  ! ls "$work" | grep -q '\.tmp' || fail "temporary file left behind"
}

# tiny_pack: the [pack] table of a 300-sphere sample that packs in a fraction of a second
tiny_pack() {
  printf '[pack]\nn_particles = 300\nbox = ["20 mm", "40 mm", "20 mm"]\ncompacity = 0.55\nseed = 2\n'
}

# report_images REPORT: the number of images REPORT embeds, each decoded (report_check.py)
# and, where Chromium is installed, loaded by a headless browser; fails otherwise
report_images() {
  local report=$1 images loaded
  images=$(/usr/bin/python3 "$root/tests/regression/report_check.py" "$report") ||
    fail "report images: $images"
  if command -v chromium > /dev/null; then
    loaded=$(timeout 120 chromium --headless --no-sandbox --disable-gpu --virtual-time-budget=5000 \
      --dump-dom "file://$report" 2> /dev/null | grep -o 'data-images-ok="[^"]*"')
    [ "$loaded" = "data-images-ok=\"$images/$images\"" ] || fail "Chromium loaded $loaded of $images"
  fi
  echo "$images"
}

# hash_of SUMMARY: the state_hash a summary.json gives
hash_of() {
  grep -o '"state_hash": "[0-9a-f]*"' "$1"
}
