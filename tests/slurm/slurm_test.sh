#!/usr/bin/env bash
# A one-node Slurm cluster on this machine: munged, slurmctld and slurmd with a slurm.conf naming
# this host as controller and node; a 4-shard campaign submitted with examples/slurm's scripts
# (sbatch --wait, the merge as a dependent job); its merged bytes against a single-process run.
# Every daemon it started is stopped on exit.
#   slurm_test.sh QUAD_SIM SOURCE_DIR WORK_DIR      exit 0 passed, 77 skipped, else failed
set -u
exe=$1 source=$2 work=$3
fail() { echo "FAILED: $*"; for f in "$work"/log/*.log; do echo "== $f"; tail -n 20 "$f"; done; exit 1; }
skip() { echo "SKIPPED: $*"; exit 77; }
for tool in munged slurmctld slurmd sbatch sinfo scontrol; do
  command -v $tool >/dev/null || [ -x /usr/sbin/$tool ] || skip "$tool not installed (apt-get install slurm-wlm munge)"
done
[ "$(id -u)" = 0 ] || skip "the one-node cluster runs as root (SlurmUser=root)"
export PATH=$PATH:/usr/sbin
rm -rf "$work" && mkdir -p "$work"/{munge,state,spool,log,results} && cd "$work" || exit 1
pids=()
stop() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
}
trap stop EXIT

# munge: a key of our own and a socket in the work directory
dd if=/dev/urandom of=munge/munge.key bs=1024 count=1 status=none
chmod 400 munge/munge.key
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/log/munged.log" --seed-file="$work/munge/seed" 2>log/munged.out &
pids+=($!)
for _ in $(seq 50); do [ -S munge/munge.socket ] && break; sleep 0.1; done
[ -S munge/munge.socket ] || fail "munged did not start"

host=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF=$work/slurm.conf
cat >slurm.conf <<CONF
ClusterName=quadsmc-ci
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
SlurmctldPort=16817
SlurmdPort=16818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i -f "$SLURM_CONF" >log/slurmctld.out 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >log/slurmd.out 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -o %T 2>/dev/null | grep -qE "^idle" && break
  sleep 0.2
done
sinfo -h -o %T 2>/dev/null | grep -qE "^idle" || fail "the node did not come up: $(sinfo 2>&1)"

cp "$source/tests/quad_sim/small_campaign.toml" campaign.toml  # 30 flights of 1 s
"$exe" campaign campaign.toml --threads 2 --out single.csv 2>log/single.txt || fail "single run: $(cat log/single.txt)"
"$exe" merge --out single_merged.csv single.csv >/dev/null 2>>log/single.txt || fail "single merge"

export QUAD_SIM=$exe
array=$(sbatch --parsable --array=0-3 --cpus-per-task=1 --output="$work/log/shard-%a.log" \
  --export=ALL,CAMPAIGN="$work/campaign.toml",OUT_DIR="$work/results" "$source/examples/slurm/campaign.sbatch") ||
  fail "sbatch of the array refused"
sbatch --wait --parsable --dependency=afterok:"$array" --output="$work/log/merge.log" \
  --export=ALL,OUT_DIR="$work/results" "$source/examples/slurm/merge.sbatch" >/dev/null || fail "the merge job failed"
[ "$(ls results/shard_*of4.csv | wc -l)" = 4 ] || fail "shards written: $(ls results)"
cmp single_merged.csv results/merged.csv || fail "the 4 Slurm shards do not merge to the single run's bytes"
[ -s results/report/points.csv ] || fail "no report"
echo passed
