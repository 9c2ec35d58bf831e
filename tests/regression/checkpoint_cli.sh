#!/usr/bin/env bash
# Checkpoints of `demcrete run` end to end (docs/RELIABILITY.md), on the 300-sphere pack:
# every interrupted run, once resumed, must end with the same bytes as a run never
# interrupted (curve.csv, summary.json but its wall_s and threads, every snapshot and both
# .pvd lists), with no row repeated or torn and no checkpoint or temporary left:
# - a planned stop (--stop-at-step) on 1 thread resumed on 2 in a new process; four segments;
# - SIGTERM and SIGINT mid-run: a checkpoint, exit status 4, a resume;
# - kill -9 at random moments (three seeds) with checkpoints every 0.3 s, and at each point
#   inside the checkpoint write (DEMCRETE_CHECKPOINT_FAULT);
# - a checkpoint cut short, one bit flipped in each section, a foreign file: one line naming
#   the section, nothing run; a damaged one beside an intact previous one: resumed, warned;
# - another config, sample or build: refused;
# - a file size limit (ulimit -f) during a checkpoint and during a row: a clear error, the
#   previous checkpoint intact, then resumed;
# - an output folder that cannot be written, or that another run writes: refused at the start;
# - the second rename of a checkpoint failing: the error names the previous one, resumed;
# - the blow-up guard: the step, the sphere, the likely cause and the last checkpoint.
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1

{ tiny_pack; cat <<'TOML'; } > "$work/tension.toml"
[protocol]
type = "uniaxial-tension"
strain_rate = "2 1/s"
[simulation]
time_step_safety = 0.8   # the splits and kills below are placed for its step count
record_interval = 20
[output]
snapshot_interval = 500
TOML
# about 13,000 steps (a few seconds): time for signals and kills; checkpoints every 0.3 s
{ tiny_pack; cat <<'TOML'; } > "$work/long.toml"
[protocol]
type = "hydrostatic"
p_max = "650 MPa"
pressure_rate = "800 GPa/s"
unload = true
[simulation]
time_step_safety = 0.8
record_interval = 50
[output]
snapshot_interval = 4000
checkpoint_interval = "0.3 s"
TOML

run() { "$bin" run "$@" --no-plot > /dev/null 2>> "$work/log"; }

# same_as REFERENCE DIR: every output byte of DIR is REFERENCE's, and nothing is left over
same_as() {
  local ref=$1 dir=$2 f
  cmp -s "$ref/curve.csv" "$dir/curve.csv" || fail "$dir: curve.csv differs from $ref's"
  diff <(grep -v '"wall_s"\|"threads"' "$ref/summary.json") \
    <(grep -v '"wall_s"\|"threads"' "$dir/summary.json") > /dev/null ||
    fail "$dir: summary.json differs from $ref's"
  for f in spheres.pvd interactions.pvd sample.sample; do
    cmp -s "$ref/$f" "$dir/$f" || fail "$dir: $f differs"
  done
  # but where its own sample.sample is
  diff <(grep -v '^file = ' "$ref/config.resolved.toml") \
    <(grep -v '^file = ' "$dir/config.resolved.toml") > /dev/null ||
    fail "$dir: config.resolved.toml differs"
  [ "$(ls "$ref/snapshots")" = "$(ls "$dir/snapshots")" ] || fail "$dir: other snapshot files"
  for f in "$ref"/snapshots/*; do
    cmp -s "$f" "$dir/snapshots/$(basename "$f")" || fail "$dir: $(basename "$f") differs"
  done
  [ ! -e "$dir/checkpoint" ] && [ ! -e "$dir/checkpoint.previous" ] || fail "$dir: checkpoint left"
  ! ls "$dir" "$dir/snapshots" | grep -q '\.tmp' || fail "$dir: temporary file left"
}

# wait_until PID TEST...: TEST run every 0.02 s until it holds; fails when the process PID
# ended first or after 120 s, so that a run that died makes the script fail, not hang
wait_until() {
  local pid=$1 deadline=$((SECONDS + 120))
  shift
  until "$@"; do
    kill -0 "$pid" 2> /dev/null || fail "run $pid ended before: $*"
    [ $SECONDS -lt $deadline ] || fail "run $pid: no $* after 120 s"
    sleep 0.02
  done
}
rows_at_least() { [ "$(wc -l 2> /dev/null < "$2" || echo 0)" -ge "$1" ]; }

# whole_rows DIR: every line of curve.csv complete (the header's fields, a line end), no step twice
whole_rows() {
  local curve=$1/curve.csv
  [ -z "$(tail -c 1 "$curve")" ] || fail "$curve: torn last line"
  awk -F, 'NR == 1 { n = NF } NF != n { exit 1 }' "$curve" || fail "$curve: a torn row"
  [ -z "$(tail -n +2 "$curve" | cut -d, -f1 | uniq -d)" ] || fail "$curve: a step twice"
}

run "$work/tension.toml" --out "$work/ref" --threads 1 || fail "reference run: $(tail -2 "$work/log")"
[ ! -e "$work/ref/checkpoint" ] || fail "a finished run left its checkpoint"
grep -q '"state_hash"' "$work/ref/summary.json" || fail "no state hash"

# a planned stop: exit 4, a checkpoint, the rows so far; resumed on 2 threads in a new process
"$bin" run "$work/tension.toml" --out "$work/split" --threads 1 --no-plot --stop-at-step 1200 \
  > "$work/split.out" 2> "$work/split.err"
[ $? -eq 4 ] || fail "a planned stop: not exit status 4: $(tail -2 "$work/split.err")"
grep -q 'stopped by a planned stop at step 1200.*--resume' "$work/split.err" ||
  fail "no stop message: $(tail -1 "$work/split.err")"
[ -s "$work/split/checkpoint" ] && [ ! -e "$work/split/summary.json" ] || fail "stop: checkpoint"
whole_rows "$work/split"
[ "$(tail -1 "$work/split/curve.csv" | cut -d, -f1)" = 1200 ] || fail "stop: rows up to 1200"
run "$work/tension.toml" --out "$work/split" --threads 2 --resume || fail "resume: $(tail -1 "$work/log")"
same_as "$work/ref" "$work/split"
grep -q 'resumed from .*checkpoint at step 1200' "$work/log" || fail "no resume line"

# four segments against one
for step in 600 1200 1800; do
  resume=$([ $step = 600 ] || echo --resume)
  "$bin" run "$work/tension.toml" --out "$work/four" --no-plot $resume --stop-at-step $step \
    > /dev/null 2>> "$work/log"
  [ $? -eq 4 ] || fail "four segments: no stop at $step"
done
run "$work/tension.toml" --out "$work/four" --resume || fail "four segments: last"
same_as "$work/ref" "$work/four"

# --resume with nothing to resume from
expect_refused "$work/ref/curve.csv" 'no checkpoint to resume from' -- \
  "$bin" run "$work/tension.toml" --out "$work/ref" --resume --no-plot

# signals mid-run: a checkpoint at the end of the step, exit 4, then a resume
run "$work/long.toml" --out "$work/long" || fail "long reference: $(tail -1 "$work/log")"
for signal in TERM INT; do
  rm -rf "$work/sig"
  set -m  # its own process group: a background job's SIGINT is not ignored
  "$bin" run "$work/long.toml" --out "$work/sig" --no-plot > /dev/null 2> "$work/sig.err" &
  pid=$!
  set +m
  wait_until $pid rows_at_least 60 "$work/sig/curve.csv"
  # a second run into the same folder meanwhile: refused, the first one untouched
  if [ $signal = TERM ]; then
    expect_refused "$work/long/curve.csv" \
      "run --out: $work/sig: another demcrete run is writing there (pid $pid)" -- \
      "$bin" run "$work/long.toml" --out "$work/sig" --no-plot
  fi
  kill -s $signal $pid
  wait $pid
  status=$?
  [ $status -eq 4 ] || fail "SIG$signal: exit status $status, not 4: $(tail -1 "$work/sig.err")"
  grep -q "stopped by SIG$signal" "$work/sig.err" || fail "SIG$signal: $(tail -1 "$work/sig.err")"
  whole_rows "$work/sig"
  run "$work/long.toml" --out "$work/sig" --resume || fail "SIG$signal resume: $(tail -1 "$work/log")"
  same_as "$work/long" "$work/sig"
done

# kill -9 at random moments once a checkpoint exists, twice per run, then resumed to the end
for seed in 1 2 3; do
  RANDOM=$seed
  rm -rf "$work/kill"
  resume=""
  for round in 1 2; do
    "$bin" run "$work/long.toml" --out "$work/kill" --no-plot $resume > /dev/null 2>> "$work/log" &
    pid=$!
    if [ $round = 1 ]; then
      wait_until $pid test -e "$work/kill/checkpoint"
    else
      sleep 0.5
    fi
    sleep "0.$(printf %02d $((RANDOM % 100)))"
    { kill -9 $pid && wait $pid; } 2> /dev/null
    [ -e "$work/kill/summary.json" ] && break  # it ended before the kill
    whole_rows "$work/kill"
    resume=--resume
  done
  [ -e "$work/kill/summary.json" ] || run "$work/long.toml" --out "$work/kill" --resume ||
    fail "kill -9, seed $seed: $(tail -1 "$work/log")"
  same_as "$work/long" "$work/kill"
done

# kill -9 inside the checkpoint write, at each of its points: the run dies there, the next
# resume finds a whole checkpoint (or the previous one) and ends the same
for point in open write fsync rename-previous rename folder; do
  rm -rf "$work/fault"
  "$bin" run "$work/tension.toml" --out "$work/fault" --no-plot --stop-at-step 900 \
    > /dev/null 2>> "$work/log"
  status=$( (DEMCRETE_CHECKPOINT_FAULT=$point "$bin" run "$work/tension.toml" --out "$work/fault" \
    --no-plot --resume --stop-at-step 1500 > /dev/null 2>> "$work/log"; echo $?) 2> /dev/null)
  [ $status -eq 137 ] || fail "fault at $point: exit status $status, not killed"
  whole_rows "$work/fault"
  run "$work/tension.toml" --out "$work/fault" --resume || fail "fault at $point: $(tail -1 "$work/log")"
  same_as "$work/ref" "$work/fault"
done
grep -q 'checkpoint: missing; resumed from .*checkpoint.previous (step 900)' "$work/log" ||
  fail "after a kill between the renames: no warning of the previous checkpoint"

# the second rename failing: the error names the previous checkpoint, which is what is left
rm -rf "$work/fault"
"$bin" run "$work/tension.toml" --out "$work/fault" --no-plot --stop-at-step 900 > /dev/null 2>&1
DEMCRETE_CHECKPOINT_FAULT=rename-fails "$bin" run "$work/tension.toml" --out "$work/fault" \
  --no-plot --resume --stop-at-step 1500 > /dev/null 2> "$work/fault.err"
[ $? -eq 2 ] || fail "a failed rename: not exit status 2: $(tail -1 "$work/fault.err")"
grep -q "error: the checkpoint at step 1500 was not written (.*the one before is now checkpoint.previous); the last checkpoint is $work/fault/checkpoint.previous (step 900)" \
  "$work/fault.err" || fail "a failed rename: $(grep error "$work/fault.err")"
run "$work/tension.toml" --out "$work/fault" --resume || fail "after a failed rename: $(tail -1 "$work/log")"
same_as "$work/ref" "$work/fault"

# a damaged checkpoint, nothing beside it: one line naming the section, nothing run
rm -rf "$work/bad"
"$bin" run "$work/tension.toml" --out "$work/bad" --no-plot --stop-at-step 900 > /dev/null 2>&1
cp "$work/bad/checkpoint" "$work/good.checkpoint"
damage() {  # damage FILE HOW: cut at a byte, flip a bit of a section's middle, or foreign
  /usr/bin/python3 - "$@" << 'PY'
import struct, sys
path, how = sys.argv[1], sys.argv[2]
data = bytearray(open(path, 'rb').read())
if how.startswith('cut:'):
    data = data[:int(how[4:])]
elif how == 'foreign':
    data = bytearray(b'#!/bin/sh\necho not a checkpoint\n' * 100)
else:  # flip:K, the middle of section K's payload
    k, at = int(how[5:]), 20
    for _ in range(k - 1):
        n = data[at]
        at += 1 + n + 8 + struct.unpack_from('<Q', data, at + 1 + n)[0] + 4
    n = data[at]
    length = struct.unpack_from('<Q', data, at + 1 + n)[0]
    data[at + 1 + n + 8 + length // 2] ^= 0x10
open(path, 'wb').write(data)
PY
}
sections=("identity" "time loop" "bodies" "particles" "links" "contacts" "body contacts" \
  "detection" "membrane" "energy" "run log" "runner" "outputs")
for k in "${!sections[@]}"; do
  cp "$work/good.checkpoint" "$work/bad/checkpoint"
  damage "$work/bad/checkpoint" "flip:$((k + 1))"
  expect_refused "$work/bad/curve.csv" "section $((k + 1)) \"${sections[$k]}\": checksum mismatch" \
    'nothing run' -- "$bin" run "$work/tension.toml" --out "$work/bad" --resume --no-plot
done
size=$(stat -c %s "$work/good.checkpoint")
for cut in 10 100 5000 $((size / 2)) $((size - 1)); do
  cp "$work/good.checkpoint" "$work/bad/checkpoint"
  damage "$work/bad/checkpoint" "cut:$cut"
  expect_refused "$work/bad/curve.csv" 'truncated' 'nothing run' -- \
    "$bin" run "$work/tension.toml" --out "$work/bad" --resume --no-plot
done
cp "$work/good.checkpoint" "$work/bad/checkpoint"
damage "$work/bad/checkpoint" foreign
expect_refused "$work/bad/curve.csv" 'header: not a demcrete checkpoint' -- \
  "$bin" run "$work/tension.toml" --out "$work/bad" --resume --no-plot

# another config, sample or build: refused, whatever the checkpoint holds
cp "$work/good.checkpoint" "$work/bad/checkpoint"
sed 's/^strain_rate = .*/strain_rate = "3 1\/s"/' "$work/tension.toml" > "$work/other_config.toml"
expect_refused "$work/bad/curve.csv" 'written for another config' -- \
  "$bin" run "$work/other_config.toml" --out "$work/bad" --resume --no-plot
# (a sample file and gamma given, so that only the sample differs)
{ printf '[sample]\nfile = "%s"\n[material]\ninteraction_range = 1.4\n' "$work/ref/sample.sample"
  sed -n '/^\[protocol\]/,$p' "$work/tension.toml"; } > "$work/from_file.toml"
/usr/bin/python3 - "$work/ref/sample.sample" "$work/other.sample" << 'PY'
import sys  # the first sphere 0.1 % smaller
lines = open(sys.argv[1]).read().split('\n')
x, y, z, r = lines[4].split()
lines[4] = '%s %s %s %.17g' % (x, y, z, 0.999 * float(r))
open(sys.argv[2], 'w').write('\n'.join(lines))
PY
cmp -s "$work/ref/sample.sample" "$work/other.sample" && fail "the other sample is the same"
sed "s|$work/ref/sample.sample|$work/other.sample|" "$work/from_file.toml" > "$work/other_sample.toml"
rm -rf "$work/sample"
"$bin" run "$work/from_file.toml" --out "$work/sample" --no-plot --stop-at-step 300 > /dev/null 2>&1
expect_refused "$work/sample/curve.csv" 'written for another sample' -- \
  "$bin" run "$work/other_sample.toml" --out "$work/sample" --resume --no-plot
cp "$bin" "$work/other-demcrete" && printf 'x' >> "$work/other-demcrete"
expect_refused "$work/bad/curve.csv" 'written for another build of demcrete' -- \
  "$work/other-demcrete" run "$work/tension.toml" --out "$work/bad" --resume --no-plot
# the checkpoint interval is no part of what it belongs to
printf 'checkpoint_interval = "1 h"\n' | cat "$work/tension.toml" - > "$work/interval.toml"
"$bin" run "$work/interval.toml" --out "$work/bad" --resume --no-plot --stop-at-step 1000 \
  > /dev/null 2>> "$work/log"
[ $? -eq 4 ] || fail "another checkpoint_interval refused: $(tail -1 "$work/log")"
cp "$work/good.checkpoint" "$work/bad/checkpoint"

# a damaged checkpoint beside an intact previous one: resumed from that, with a warning
"$bin" run "$work/tension.toml" --out "$work/bad" --resume --no-plot --stop-at-step 1500 \
  > /dev/null 2>&1
[ -e "$work/bad/checkpoint.previous" ] || fail "no previous checkpoint kept"
damage "$work/bad/checkpoint" "flip:5"
"$bin" run "$work/tension.toml" --out "$work/bad" --resume --no-plot > /dev/null 2> "$work/fallback.err" ||
  fail "fallback: $(tail -1 "$work/fallback.err")"
grep -q 'warning: .*section 5 "links": checksum mismatch (damaged); resumed from .*checkpoint.previous (step 900)' \
  "$work/fallback.err" || fail "fallback: no warning: $(cat "$work/fallback.err")"
[ "$(grep -c 'warning' "$work/fallback.err")" -eq 1 ] || fail "fallback: not one warning: $(grep warning "$work/fallback.err")"
same_as "$work/ref" "$work/bad"

# a file size limit while the checkpoint is written: a clear error, the previous one intact
rm -rf "$work/full"
"$bin" run "$work/tension.toml" --out "$work/full" --no-plot --stop-at-step 600 > /dev/null 2>&1
cp "$work/full/checkpoint" "$work/full.checkpoint"
limit=$(( $(stat -c %s "$work/full.checkpoint") / 1024 - 20 ))
bash -c "ulimit -f $limit; exec \"\$@\"" _ "$bin" run "$work/tension.toml" --out "$work/full" \
  --no-plot --resume --stop-at-step 1200 > /dev/null 2> "$work/full.err"
[ $? -eq 2 ] || fail "size limit: not exit status 2"
[ "$(grep -c 'error' "$work/full.err")" -eq 1 ] || fail "size limit: $(cat "$work/full.err")"
grep -q 'error: the checkpoint at step 1200 was not written (.*File too large); the last checkpoint is .*(step 600)' \
  "$work/full.err" || fail "size limit: $(grep error "$work/full.err")"
cmp -s "$work/full/checkpoint" "$work/full.checkpoint" || fail "size limit: checkpoint changed"
! ls "$work/full" | grep -q '\.tmp' || fail "size limit: temporary left"
run "$work/tension.toml" --out "$work/full" --resume || fail "after the size limit: $(tail -1 "$work/log")"
same_as "$work/ref" "$work/full"

# ... and while a row is appended (no snapshots, which would hit it first)
sed 's/^snapshot_interval = .*/snapshots = false/' "$work/tension.toml" > "$work/rows.toml"
run "$work/rows.toml" --out "$work/rows.ref" || fail "rows reference"
rm -rf "$work/rows"
"$bin" run "$work/rows.toml" --out "$work/rows" --no-plot --stop-at-step 300 > /dev/null 2>&1
bash -c 'ulimit -f 24; exec "$@"' _ "$bin" run "$work/rows.toml" --out "$work/rows" --no-plot \
  --resume > /dev/null 2> "$work/rows.err"
[ $? -eq 2 ] || fail "size limit on rows: not exit status 2"
grep -q 'error: .*curve.csv: write failed: File too large; the last checkpoint is .*(step 300)' \
  "$work/rows.err" || fail "size limit on rows: $(grep error "$work/rows.err")"
run "$work/rows.toml" --out "$work/rows" --resume || fail "after the row limit: $(tail -1 "$work/log")"
cmp -s "$work/rows.ref/curve.csv" "$work/rows/curve.csv" || fail "after the row limit: curve differs"

# an output folder that cannot be written is refused before the sample is made
touch "$work/a-file"
"$bin" run "$work/tension.toml" --out "$work/a-file/out" --no-plot > /dev/null 2> "$work/ro.err" &&
  fail "an unwritable --out accepted"
[ "$(wc -l < "$work/ro.err")" -eq 1 ] || fail "unwritable --out: $(cat "$work/ro.err")"
grep -q 'error: run --out: .*a-file/out: cannot make the folder' "$work/ro.err" ||
  fail "unwritable --out: $(cat "$work/ro.err")"

# the blow-up guard: a loading far too fast
{ tiny_pack; cat <<'TOML'; } > "$work/blow.toml"
[protocol]
type = "path"
[[protocol.stage]]
name = "crush"
axial = { strain_rate = "30000 1/s" }
lateral = { fixed = true }
until = { steps = 1000 }
[output]
snapshots = false
TOML
"$bin" run "$work/blow.toml" --out "$work/blow" --no-plot --stop-at-step 100 > /dev/null 2>&1
"$bin" run "$work/blow.toml" --out "$work/blow" --no-plot --resume > /dev/null 2> "$work/blow.err" &&
  fail "the blow-up ran on"
grep -q 'error: blow-up at step 200: sphere [0-9]* (sample index [0-9]*) moved .* in one step, more than 0.5 of the skin .*; likely cause: the loading rate .*; the last checkpoint is .*(step 100)' \
  "$work/blow.err" || fail "blow-up: $(grep error "$work/blow.err")"
echo "checkpoint: ok"
