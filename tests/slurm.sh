#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# A sweep as a Slurm job array: a single-node Slurm (munged, slurmctld,
# slurmd, all in a temporary folder) is started, four array tasks each run one
# shard, `merge` joins them and the result must equal the single-process run
# byte for byte. The daemons started here are stopped by their pid.
# Needs root and the Debian packages slurm-wlm and munge; exits 77 (skip) only
# when they are missing or the daemons cannot start.
# Usage: slurm.sh RIDECOMFORT SOURCE_DIR
set -u
rc=$1
src=$2
skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "not root (the test starts munged, slurmctld and slurmd)"
for p in munged slurmctld slurmd sbatch sinfo; do command -v $p >/dev/null 2>&1 || skip "$p not installed (Debian slurm-wlm, munge)"; done
case "$rc" in /*) ;; *) rc=$(pwd)/$rc ;; esac
tmp=$(mktemp -d /tmp/rc-slurm-XXXXXX)
chmod 755 "$tmp"
stop() {
    for f in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munged.pid"; do
        [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null
    done
    sleep 1
    for f in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munged.pid"; do
        [ -s "$f" ] && kill -9 "$(cat "$f")" 2>/dev/null
    done
    rm -rf "$tmp"
}
trap stop EXIT

# munged with our own socket, pid, log and seed files; the key of /etc/munge
key=/etc/munge/munge.key
if [ ! -s "$key" ]; then
    mkdir -p /etc/munge && dd if=/dev/urandom of="$key" bs=128 count=1 2>/dev/null && chmod 400 "$key"
fi
munged --force --socket="$tmp/munge.sock" --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" \
    --seed-file="$tmp/munged.seed" --key-file="$key" 2>"$tmp/munged.err" || skip "munged does not start: $(cat "$tmp/munged.err")"

host=$(hostname -s)
port=$((20000 + $$ % 20000))
cpus=$(nproc)
mkdir -p "$tmp/state" "$tmp/spool"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=rctest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge.sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=rctest Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -f "$SLURM_CONF" 2>"$tmp/ctld.err" || skip "slurmctld does not start: $(cat "$tmp/ctld.err")"
slurmd -f "$SLURM_CONF" 2>"$tmp/d.err" || skip "slurmd does not start: $(cat "$tmp/d.err")"
i=0
until sinfo -h -o %T 2>/dev/null | grep -Eq '^(idle|mixed|allocated)'; do
    i=$((i + 1))
    [ $i -gt 60 ] && skip "the node did not come up: $(sinfo -h 2>&1; tail -n 5 "$tmp/slurmctld.log" "$tmp/slurmd.log")"
    sleep 1
done

veh=$src/vehicles/scooter150.yaml
ms=$src/vehicles/missions
set -- sweep "$veh" --set suspension.front.damping=500:1000:4 --set suspension.rear.damping=900:1800:3 \
    --mission "$ms/main-road.yaml" --mission "$ms/urban.yaml" --jobs 1
"$rc" "$@" -o "$tmp/single" || { echo "FAIL: single-process sweep"; exit 1; }
cat > "$tmp/job.sh" <<JOB
#!/bin/sh
k=\$((SLURM_ARRAY_TASK_ID + 1))
exec "$rc" $(printf '"%s" ' "$@") --shard \$k/4 -o "$tmp/shard\$k"
JOB
chmod +x "$tmp/job.sh"
sbatch --wait --array=0-3 --output="$tmp/task-%a.out" --chdir="$tmp" "$tmp/job.sh" >"$tmp/sbatch.out" 2>&1 \
    || { echo "FAIL: the array job failed"; cat "$tmp/sbatch.out" "$tmp"/task-*.out; exit 1; }
"$rc" merge "$tmp/shard1" "$tmp/shard2" "$tmp/shard3" "$tmp/shard4" -o "$tmp/merged" \
    || { echo "FAIL: merge"; exit 1; }
diff -r "$tmp/single" "$tmp/merged" || { echo "FAIL: the Slurm array's merge differs from the single run"; exit 1; }
echo "slurm: $(cat "$tmp/sbatch.out"); 4 array tasks merged equal the single run byte for byte"
exit 0
