#!/usr/bin/env bash
# Campaigns and calibration runs through Slurm (issue 16), on a one-node cluster started
# for this test (slurm_cluster.sh: munged, slurmctld, slurmd as root, 2 CPUs), stopped and
# removed at the end, also when the test fails. Checks:
# - bad launcher input is one line, exit status 2, before anything is made or submitted:
#   an unknown type or key, a Slurm key with type local, a bad time limit, sbatch not on
#   PATH, a controller that does not answer, a partition the controller refuses;
# - the tiny campaign of campaign_cli.sh through Slurm ([launcher] in the file) gives the
#   local run's state_hash and curve.csv bytes; the controller's records and the job
#   completion log list its jobs; campaign.json holds each job's id and state;
# - `demcrete targets` through Slurm (--launcher, 2 CPUs per run: --threads 2) gives the
#   local targets and runs; run again on the local folder it submits nothing (the cache);
# - `demcrete calibrate` through Slurm records each evaluation's job and state in
#   calibration.json; run again locally it takes every simulation from its cache;
# - a bad config caught only at run time (no gamma gives 60 links per sphere) is reported
#   with each job's state FAILED and its stderr;
# - scancel of one job mid-run is reported as CANCELLED; SIGTERM on the campaign cancels
#   the other job (scancel) and ends it with status 143;
# - one run on 2 ranks started by `srun --mpi=pmix` gives the bits of one process, and
#   srun's singletons (no PMIx) are refused, one line each;
# - the tiny campaign with 2 ranks a run (srun in each job) gives the local runs' bits, and a
#   run on 2 ranks killed mid-run resumes from its checkpoint when the campaign runs again.
# Exit status 77 (skipped) only where the daemons cannot run: not root, or not installed.
set -u
bin=$1
root=$2
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/slurm_cluster.sh"
export OMP_WAIT_POLICY=passive
why=$(cluster_missing)
if [ -n "$why" ]; then
  echo "SKIPPED: no Slurm cluster can run here: $why"
  exit 77
fi
trap 'stop_cluster; rm -rf "$work"' EXIT
cd "$work"

# refused DIR FRAGMENT... -- COMMAND...: exit status 2, one line holding every FRAGMENT,
# and DIR (the command's output folder) not made
refused() {
  local dir=$1 fragments=() rc
  shift
  while [ "$1" != "--" ]; do fragments+=("$1"); shift; done
  shift
  "$@" > /dev/null 2> "$work/stderr"
  rc=$?
  [ "$rc" -eq 2 ] || fail "exit status $rc, not 2, for $*: $(cat "$work/stderr")"
  [ "$(wc -l < "$work/stderr")" -eq 1 ] || fail "error is not one line: $(cat "$work/stderr")"
  for f in "${fragments[@]}"; do
    grep -qF -- "$f" "$work/stderr" || fail "error lacks '$f': $(cat "$work/stderr")"
  done
  [ ! -e "$dir" ] || fail "$* made $dir before refusing"
}
# state TASK: the state of a job (or array task) in the controller's records
state() { scontrol show job -o "$1" 2> /dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2; }
# cancelled TASK: whether the controller has TASK as CANCELLED
cancelled() { [ "$(state "$1")" = "CANCELLED" ]; }
# jobs_known: how many jobs the controller holds, in any state
jobs_known() { squeue -h -t all -o %i | wc -l; }
# wait_for SECONDS COMMAND...: until COMMAND succeeds, at most SECONDS
wait_for() {
  local end=$((SECONDS + $1))
  shift
  until "$@"; do
    [ "$SECONDS" -lt "$end" ] || return 1
    sleep 0.2
  done
}

# the tiny campaign of campaign_cli.sh, and the same with a [launcher] table
{ tiny_pack; cat <<'TOML'; } > c.toml
[material]
tensile_strength = "5 MPa"
[simulation]
record_interval = 20
[output]
snapshots = false
[[test]]
name = "tension"
[test.protocol]
type = "uniaxial-tension"
strain_rate = "2 1/s"
[[test]]
name = "hydrostatic"
[test.protocol]
type = "hydrostatic"
p_max = "50 MPa"
pressure_rate = "200 GPa/s"
[[test]]
name = "triaxial_10"
[test.protocol]
type = "triaxial"
confinement = "10 MPa"
axial_strain_limit = 0.003
TOML
launcher='[launcher]\ntype = "slurm"\npartition = "test"\ntime_limit = "5"\npoll_interval = "0.5 s"\n'
{ cat c.toml; printf "$launcher"; } > slurm.toml
# targets: the four tests of a calibration, short
{ tiny_pack; printf '[simulation]\nrecord_interval = 20\n[tests.hydrostatic]\n'
  printf 'p_max = "50 MPa"\npressure_rate = "200 GPa/s"\n[tests.triaxial]\nconfinement = "10 MPa"\n'
  printf 'axial_strain_limit = 0.002\n'; } > truth.toml

# bad input, before a cluster runs: nothing made
refused bad1 'launcher.type = "pbs": allowed: one of "local", "slurm"' -- \
  "$bin" campaign c.toml --out bad1 --launcher pbs
sed 's/^partition = /partiton = /' slurm.toml > typo.toml
refused bad2 'launcher.partiton = "test": unknown key' 'partition' -- \
  "$bin" campaign typo.toml --out bad2
refused bad3 'launcher.partition = "test": allowed only with launcher.type = "slurm"' -- \
  "$bin" targets truth.toml --out bad3 --partition test
refused bad4 'launcher.time_limit = "1h": allowed: a Slurm time limit' -- \
  "$bin" campaign c.toml --out bad4 --launcher slurm --time-limit 1h
refused bad5 'launcher.cpus_per_run = "two": allowed: an integer > 0' -- \
  "$bin" campaign c.toml --out bad5 --launcher slurm --cpus-per-run two
mkdir empty
refused bad6 'launcher.type = "slurm": sbatch is not on PATH' -- \
  env PATH="$work/empty" "$bin" campaign slurm.toml --out bad6
mkdir down
write_cluster_config "$work/down" "$(free_port)" "$(free_port)"
refused bad7 'the Slurm controller does not answer' -- \
  env SLURM_CONF="$work/down/slurm.conf" "$bin" targets truth.toml --out bad7 --launcher slurm

# the local runs
start=$SECONDS
"$bin" campaign c.toml --out local > /dev/null 2> local.log || fail "local campaign: $(tail -3 local.log)"
local_s=$((SECONDS - start))
"$bin" targets truth.toml --out targets_local > /dev/null 2> tl.log || fail "local targets: $(tail -3 tl.log)"

chmod 755 "$work"  # munged wants every folder above its socket open to all
start_cluster "$work/cluster" || fail "the test cluster did not start"
echo "slurm: cluster up: $(sinfo -h -o '%P %c CPUs %l %t')"

# one run on 2 ranks through srun with PMIx (docs/CLUSTER.md): the bits of one process (and
# so of mpirun: cli.ranks); srun's tasks without it are singletons, each refused in a line
if "$bin" --version | grep -q "mpi: yes"; then
  "$bin" pack "$root/examples/pack/small.toml" --out s.sample > /dev/null || fail "pack"
  bench=(bench --sample s.sample --steps 300 --strain-rate -2000 --threads 1)
  "$bin" "${bench[@]}" > one.json || fail "bench on one process"
  timeout 300 srun -n 2 --mpi=pmix "$bin" "${bench[@]}" > srun.json 2> srun.err ||
    fail "srun -n 2 --mpi=pmix: $(tail -3 srun.err)"
  grep -q '"ranks": 2,' srun.json || fail "srun -n 2 --mpi=pmix: not 2 ranks"
  [ "$(grep state_hash srun.json)" = "$(grep state_hash one.json)" ] ||
    fail "srun -n 2 --mpi=pmix: $(grep state_hash srun.json), one process $(grep state_hash one.json)"
  timeout 120 srun -n 2 --mpi=none "$bin" "${bench[@]}" > /dev/null 2> singles.err &&
    fail "srun's singletons accepted"
  [ "$(grep -c 'but it runs alone, one MPI rank' singles.err)" -eq 2 ] ||
    fail "srun's singletons: $(cat singles.err)"
  echo "slurm: srun -n 2 --mpi=pmix: the bits of one process"
fi

before=$(jobs_known)
refused bad8 'launcher: Slurm refuses a job with' '--partition=nope' 'invalid partition' -- \
  "$bin" campaign c.toml --out bad8 --launcher slurm --partition nope
[ "$(jobs_known)" -eq "$before" ] || fail "a refused launcher submitted a job"

# the campaign through Slurm: the same bits as the local run
start=$SECONDS
"$bin" campaign slurm.toml --out slurm > /dev/null 2> slurm.log || fail "Slurm campaign: $(tail -5 slurm.log)"
echo "slurm: tiny campaign: local ${local_s} s, through Slurm $((SECONDS - start)) s"
grep -q 'campaign: 3 run(s) submitted as Slurm job [0-9]* (array 0-2), 1 CPU(s) each, partition test' \
  slurm.log || fail "no submission line: $(cat slurm.log)"
for t in tension hydrostatic triaxial_10; do
  cmp -s "local/$t/curve.csv" "slurm/$t/curve.csv" || fail "$t: curve.csv differs from the local run's"
  a=$(grep -o '"state_hash": "[0-9a-f]*"' "local/$t/summary.json")
  b=$(grep -o '"state_hash": "[0-9a-f]*"' "slurm/$t/summary.json")
  [ -n "$a" ] && [ "$a" = "$b" ] || fail "$t: $b through Slurm, $a locally"
  read -r id st < <(/usr/bin/python3 -c "import json, sys
t = [t for t in json.load(open('slurm/campaign.json'))['tests'] if t['name'] == sys.argv[1]][0]
print(t['job'], t['job_state'])" "$t")
  [ "${st:-}" = "COMPLETED" ] || fail "$t: campaign.json says job '${id:-} ${st:-}'"
  grep -q "campaign: $t done in .* (job $id COMPLETED)" slurm.log || fail "$t: no done line for job $id"
  [ "$(state "$id")" = "COMPLETED" ] || fail "$t: the controller has job $id as '$(state "$id")'"
  scontrol show job -o "$id" | grep -q "StdOut=$work/slurm/slurm/$id.log" ||
    fail "$t: job $id is not the campaign's"
done
[ "$(grep -c 'Name=demcrete-campaign JobState=COMPLETED' cluster/jobcomp.log)" -eq 3 ] ||
  fail "the job completion log lacks the campaign's 3 jobs: $(cat cluster/jobcomp.log)"
grep -q "Slurm jobs" slurm/report.html || fail "the report does not say the runs were Slurm jobs"

if "$bin" --version | grep -q "mpi: yes"; then
  # the campaign with 2 ranks a run ([launcher] ranks, here --ranks): each job's run started by
  # srun --mpi=pmix on its 2 tasks, the bits of the local runs
  "$bin" campaign slurm.toml --out ranks2 --ranks 2 > /dev/null 2> ranks2.log ||
    fail "Slurm campaign on 2 ranks a run: $(tail -5 ranks2.log)"
  grep -q 'campaign: 3 run(s) submitted as Slurm job [0-9]* (array 0-2), 2 ranks x 1 CPU(s) each' \
    ranks2.log || fail "no submission line on 2 ranks: $(cat ranks2.log)"
  grep -q '^  0) exec srun --mpi=pmix --ntasks=2 --cpus-per-task=1 ' ranks2/slurm/*.sh ||
    fail "the job script does not start its runs by srun: $(cat ranks2/slurm/*.sh)"
  for t in tension hydrostatic triaxial_10; do
    cmp -s "local/$t/curve.csv" "ranks2/$t/curve.csv" || fail "$t on 2 ranks: another curve.csv"
    [ "$(grep -o '"state_hash": "[0-9a-f]*"' "local/$t/summary.json")" = \
      "$(grep -o '"state_hash": "[0-9a-f]*"' "ranks2/$t/summary.json")" ] || fail "$t on 2 ranks: another state"
    grep -q '"ranks": 2,' "ranks2/$t/summary.json" || fail "$t: not run on 2 ranks"
  done
  echo "slurm: tiny campaign on 2 ranks a run: the bits of the local runs"

  # a run on 2 ranks killed mid-run (scancel -s KILL), and the campaign run again: it resumes
  # from its checkpoint on 2 ranks, to the bits of a local run never stopped
  { tiny_pack; printf '[output]\nsnapshots = false\ncheckpoint_interval = "0.3 s"\n'
    printf '[[test]]\nname = "slow"\n[test.protocol]\ntype = "triaxial"\nconfinement = "50 MPa"\n'
    printf 'strain_rate = "10 1/s"\naxial_strain_limit = 0.05\n'; } > slow.toml
  "$bin" campaign slow.toml --out slow_local > /dev/null 2> slow_local.log ||
    fail "the slow campaign locally: $(tail -3 slow_local.log)"
  { cat slow.toml; printf "$launcher"; printf 'ranks = 2\n'; } > slow_slurm.toml
  "$bin" campaign slow_slurm.toml --out slow > /dev/null 2> slow.log &
  pid=$!
  wait_for 120 test -e slow/slow/checkpoint || fail "no checkpoint of the run on 2 ranks: $(cat slow.log)"
  job=$(grep -o 'Slurm job [0-9]*' slow.log | cut -d' ' -f3)
  scancel -s KILL "${job}_0"
  wait "$pid" && fail "the campaign succeeded with its run killed"
  [ -e slow/slow/summary.json ] && fail "the run ended before it was killed"
  "$bin" campaign slow_slurm.toml --out slow > /dev/null 2> slow2.log ||
    fail "the campaign run again: $(tail -5 slow2.log)"
  grep -q 'campaign: slow resumes from its checkpoint at step' slow2.log ||
    fail "the killed run did not resume: $(cat slow2.log)"
  cmp -s slow_local/slow/curve.csv slow/slow/curve.csv || fail "killed on 2 ranks and resumed: another curve"
  [ "$(grep -o '"state_hash": "[0-9a-f]*"' slow_local/slow/summary.json)" = \
    "$(grep -o '"state_hash": "[0-9a-f]*"' slow/slow/summary.json)" ] ||
    fail "killed on 2 ranks and resumed: another state"
  echo "slurm: a run on 2 ranks killed, resumed by the campaign: the bits of one never stopped"
fi

# targets through Slurm on 2 CPUs per run: the local targets, each run with 2 threads
"$bin" targets truth.toml --out targets_slurm --launcher slurm --cpus-per-run 2 > /dev/null \
  2> ts.log || fail "Slurm targets: $(tail -5 ts.log)"
cmp -s targets_local/targets.toml targets_slurm/targets.toml || fail "targets.toml differs"
for f in targets_local/evaluations/*/summary.json; do
  g=targets_slurm/${f#targets_local/}
  [ "$(grep -o '"state_hash": "[0-9a-f]*"' "$f")" = "$(grep -o '"state_hash": "[0-9a-f]*"' "$g")" ] ||
    fail "$g: not the local run's state_hash"
  grep -q '"threads": 2' "$g" || fail "$g: not run on the job's 2 CPUs"
done
# the local folder's cache: nothing to submit
before=$(jobs_known)
"$bin" targets truth.toml --out targets_local --launcher slurm > /dev/null 2> again.log ||
  fail "cached targets through Slurm: $(tail -3 again.log)"
[ "$(jobs_known)" -eq "$before" ] || fail "cached runs were submitted again"

# a calibration through Slurm ([launcher] in its config): each evaluation's job in
# calibration.json and in the controller; run again locally, all from its cache
young=$(grep '^young' targets_local/targets.toml | cut -d' ' -f3)
{ printf '[sample]\nfile = "%s"\n[simulation]\nrecord_interval = 20\n' "$work/local/sample.sample"
  printf '[targets]\nyoung = %s\n' "$(/usr/bin/python3 -c "print(1.08 * $young)")"
  printf '[calibration]\nmax_evaluations = 3\npasses = 1\nsensitivity_step = 0\n'
  printf '[stages.elastic]\nfree = ["alpha"]\n'; printf "$launcher"; } > cal.toml
"$bin" calibrate cal.toml --out cal > /dev/null 2> cal.log || fail "Slurm calibrate: $(tail -5 cal.log)"
/usr/bin/python3 - cal/calibration.json > cal.jobs <<'PY' || fail "calibration.json lacks the jobs"
import json, re, sys
j = json.load(open(sys.argv[1]))
evaluations = j["stages"][0]["evaluations"]
assert len(evaluations) >= 2, evaluations
jobs = [e["jobs"]["elastic"] for e in evaluations] + [j["verification_jobs"]["compression"]]
for job in jobs:
    assert re.fullmatch(r"[0-9]+_0 COMPLETED", job), job
    print(job.split()[0])
PY
for id in $(cat cal.jobs); do
  [ "$(state "$id")" = "COMPLETED" ] || fail "calibration job $id is '$(state "$id")' in the controller"
done
cp cal/calibrated.toml calibrated.first
"$bin" calibrate cal.toml --out cal --launcher local > /dev/null 2> again.log ||
  fail "local calibrate on the Slurm folder: $(tail -3 again.log)"
grep -E '\[[0-9.]+ s\]' again.log && fail "the local calibration ran what Slurm had run"
cmp -s calibrated.first cal/calibrated.toml || fail "calibrated.toml changed on the local resume"

# a bad config that only the runs see: each job FAILED, with the run's stderr
printf '[sample]\nfile = "%s"\nmean_links = 60\n' "$work/local/sample.sample" > gamma.toml
"$bin" targets gamma.toml --out gamma --launcher slurm > /dev/null 2> gamma.log &&
  fail "targets with an impossible mean_links succeeded"
grep -q 'demcrete: error: targets: evaluations/compression-[0-9a-f]* failed: job [0-9]*_0 FAILED, exit status 2; run.log: demcrete: error: mean_links = 60' \
  gamma.log || fail "the failed job is not reported with its state: $(cat gamma.log)"
job=$(grep -o 'Slurm job [0-9]*' gamma.log | head -1 | cut -d' ' -f3)
for i in 0 1 2 3; do
  [ "$(state "${job}_$i")" = "FAILED" ] || fail "job ${job}_$i is $(state "${job}_$i"), not FAILED"
done

# scancel of a job mid-run, then SIGTERM on the campaign: both jobs cancelled
{ tiny_pack; printf "$launcher"; printf '[output]\nsnapshots = false\n'
  for t in slow_a slow_b; do
    printf '[[test]]\nname = "%s"\n[test.protocol]\ntype = "hydrostatic"\npressure_rate = "1 GPa/s"\n' "$t"
  done; } > long.toml
"$bin" campaign long.toml --out long > /dev/null 2> long.log &
pid=$!
wait_for 60 grep -q 'slow_b started' long.log || fail "the long jobs did not start: $(cat long.log)"
job=$(grep -o 'Slurm job [0-9]*' long.log | cut -d' ' -f3)
scancel "${job}_0"
wait_for 30 grep -q 'slow_a FAILED' long.log || fail "the cancelled job was not reported: $(cat long.log)"
grep -q "campaign: slow_a FAILED in .* (job ${job}_0 CANCELLED, exit status .*CANCELLED" long.log ||
  fail "the cancelled job's line: $(grep slow_a long.log)"
kill -TERM "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 143 ] || fail "the campaign ended with status $rc after SIGTERM, not 143"
grep -q "interrupted by SIGTERM: Slurm job $job cancelled" long.log || fail "no cancel line: $(tail -3 long.log)"
wait_for 15 cancelled "${job}_1" || fail "slow_b's job is $(state "${job}_1") after SIGTERM"
[ -z "$(squeue -h -o %i)" ] || fail "jobs left in the queue: $(squeue)"
echo "slurm: ok"
