# Sourced by slurm_cli.sh: a one-node Slurm cluster on this machine, for the test only.
# munged, slurmctld and slurmd (Debian's munge and slurm-wlm) run as root from a folder of
# their own ($cluster): their config, keys, sockets, state, spool, logs and pid files, on
# 127.0.0.1 and two free ports; 2 CPUs, partition `test` with a 5 minute limit, a
# job-completion log (jobcomp/filetxt). SLURM_CONF points the Slurm commands at it.
# stop_cluster stops the daemons by their pid files (no systemd here) and is safe to call
# twice or before the start.

# cluster_missing: why this machine cannot run the daemons ("" when it can)
cluster_missing() {
  [ "$(id -u)" -eq 0 ] || { echo "not root (the daemons run as root)"; return; }
  local tool
  for tool in munged mungekey slurmctld slurmd sbatch scontrol scancel squeue; do
    command -v "$tool" > /dev/null || PATH=$PATH:/usr/sbin command -v "$tool" > /dev/null ||
      { echo "$tool is not installed (scripts/install-deps.sh installs it)"; return; }
  done
}

# free_port: a TCP port on 127.0.0.1 that nothing listens on
free_port() {
  local port
  for _ in $(seq 50); do
    port=$((20000 + RANDOM % 20000))
    (echo > "/dev/tcp/127.0.0.1/$port") 2> /dev/null || { echo "$port"; return; }
  done
  return 1
}

# write_cluster_config DIR CTLD_PORT SLURMD_PORT: slurm.conf of the one-node cluster in DIR
write_cluster_config() {
  local dir=$1 node
  node=$(hostname -s)
  cat > "$dir/slurm.conf" <<CONF
ClusterName=demcrete-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$2
SlurmdPort=$3
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/jobcomp.log
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=5 State=UP
CONF
}

# start_cluster DIR: the daemons, once the node is idle; fails with the daemons' logs
start_cluster() {
  cluster=$1
  mkdir -p "$cluster/state" "$cluster/spool"
  chmod 755 "$cluster"  # munged wants its socket's folders open to all
  local ctld slurmd
  ctld=$(free_port) && slurmd=$(free_port) || { echo "no free port"; return 1; }
  while [ "$slurmd" = "$ctld" ]; do slurmd=$(free_port); done
  write_cluster_config "$cluster" "$ctld" "$slurmd"
  export SLURM_CONF=$cluster/slurm.conf
  PATH=$PATH:/usr/sbin
  mungekey --create --keyfile="$cluster/munge.key" || return 1
  chmod 600 "$cluster/munge.key"
  munged --socket="$cluster/munge.socket" --key-file="$cluster/munge.key" \
    --pid-file="$cluster/munged.pid" --log-file="$cluster/munged.log" \
    --seed-file="$cluster/munged.seed" < /dev/null > /dev/null 2>&1 ||
    { cat "$cluster/munged.log"; return 1; }
  slurmctld -c < /dev/null > /dev/null 2>&1 || { tail -5 "$cluster/slurmctld.log"; return 1; }
  slurmd < /dev/null > /dev/null 2>&1 || { tail -5 "$cluster/slurmd.log"; return 1; }
  for _ in $(seq 60); do
    [ "$(sinfo -h -o %t 2> /dev/null)" = "idle" ] && return 0
    sleep 0.5
  done
  echo "the node did not come up: $(sinfo 2>&1)"
  tail -5 "$cluster/slurmctld.log" "$cluster/slurmd.log"
  return 1
}

# stop_pid FILE: ends the daemon whose pid FILE holds and waits for it (SIGKILL after 10 s)
stop_pid() {
  local pid
  [ -s "$1" ] || return 0
  pid=$(cat "$1")
  kill "$pid" 2> /dev/null || return 0
  for _ in $(seq 100); do
    kill -0 "$pid" 2> /dev/null || return 0
    sleep 0.1
  done
  kill -9 "$pid" 2> /dev/null
}

stop_cluster() {
  [ -n "${cluster:-}" ] && [ -d "$cluster" ] || return 0
  # our jobs first, so that no run outlives the test
  if [ -s "$cluster/slurmctld.pid" ]; then
    scancel -u root 2> /dev/null
    for _ in $(seq 50); do
      [ -z "$(squeue -h -o %i 2> /dev/null)" ] && break
      sleep 0.2
    done
  fi
  stop_pid "$cluster/slurmd.pid"
  stop_pid "$cluster/slurmctld.pid"
  stop_pid "$cluster/munged.pid"
}
