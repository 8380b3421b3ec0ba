#!/bin/sh
# A throwaway single-node Slurm (munge + slurmctld + slurmd, no systemd, no accounting) for the
# tests:  slurm_cluster.sh start DIR  |  slurm_cluster.sh stop DIR
# On start it writes DIR/env, to be sourced for SLURM_CONF. Exit 77 when Slurm cannot run here.
set -u
cmd=$1
DIR=$2
skip() { echo "slurm: $*" >&2; exit 77; }

stop() {
    for p in slurmd slurmctld munged; do
        [ -f "$DIR/$p.pid" ] && kill "$(cat "$DIR/$p.pid")" 2>/dev/null
    done
    sleep 0.5
    for p in slurmd slurmctld munged; do
        [ -f "$DIR/$p.pid" ] && kill -9 "$(cat "$DIR/$p.pid")" 2>/dev/null
        rm -f "$DIR/$p.pid"
    done
    return 0
}

if [ "$cmd" = stop ]; then
    stop
    exit 0
fi

for b in munged slurmctld slurmd sbatch squeue sinfo; do
    command -v "$b" >/dev/null 2>&1 || [ -x "/usr/sbin/$b" ] || skip "'$b' is not installed"
done
[ "$(id -u)" -eq 0 ] || skip "the test cluster needs root (munged runs as the munge user)"
id munge >/dev/null 2>&1 || skip "no 'munge' user"
PATH=$PATH:/usr/sbin

mkdir -p "$DIR/munge" "$DIR/state" "$DIR/spool" "$DIR/log"
chmod 755 "$DIR"
# munged runs as munge; its socket folder must be world-executable and its key mode 0400.
chown munge:munge "$DIR/munge"
chmod 711 "$DIR/munge"
dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 2>/dev/null
chown munge:munge "$DIR/munge/munge.key"
chmod 0400 "$DIR/munge/munge.key"
SOCK="$DIR/munge/munge.socket"
su -s /bin/sh munge -c "munged --key-file=$DIR/munge/munge.key --socket=$SOCK \
    --pid-file=$DIR/munge/munged.pid --log-file=$DIR/munge/munged.log \
    --seed-file=$DIR/munge/munged.seed" || skip "munged did not start"
cp "$DIR/munge/munged.pid" "$DIR/munged.pid" 2>/dev/null

cat > "$DIR/slurm.conf" <<CONF
ClusterName=hanimkit-test
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$SOCK
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$DIR/slurm.conf"
echo "export SLURM_CONF=$DIR/slurm.conf" > "$DIR/env"
slurmctld -f "$SLURM_CONF" || { stop; skip "slurmctld did not start (see $DIR/log)"; }
slurmd -f "$SLURM_CONF" -N localhost || { stop; skip "slurmd did not start (see $DIR/log)"; }
i=0
while [ $i -lt 100 ]; do
    state=$(sinfo -h -o %T 2>/dev/null | head -n 1)
    case "$state" in idle*|mixed*|allocated*) echo "slurm: up ($state)"; exit 0 ;; esac
    sleep 0.2
    i=$((i + 1))
done
stop
skip "the node never became idle (state '$state'; see $DIR/log)"
