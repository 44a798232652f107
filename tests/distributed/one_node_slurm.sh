#!/usr/bin/env bash
# A one-node Slurm cluster in a folder, for the distributed tests (the recipe of
# /work/shared/notes/one-node-slurm.md): munged, slurmctld and slurmd on free ports,
# configured, logged and stopped inside DIR only.
#   one_node_slurm.sh start DIR   prints the SLURM_CONF to use; exit 3 with the reason when
#                                 the daemons cannot run here (not root, missing, no idle node)
#   one_node_slurm.sh stop DIR    stops the daemons by the PIDs in their pid files
set -uo pipefail
cmd=${1:?start or stop}; S=${2:?folder}
why() { echo "one_node_slurm: $*" >&2; exit 3; }

if [ "$cmd" = stop ]; then
  for pidfile in "$S/run/slurmd.pid" "$S/run/slurmctld.pid" "$S/munge/munged.pid"; do
    [ -s "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  exit 0
fi

[ "$(id -u)" -eq 0 ] || why "needs root (munged and slurmd run as root here), running as $(id -un)"
for tool in munged slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$tool" >/dev/null || why "$tool is not installed (scripts/install-deps.sh)"
done
H=$(hostname -s)
mkdir -p "$S"/{state,spool,log,munge,run} || why "cannot create $S"
dd if=/dev/urandom of="$S/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$S/munge/munge.key"; chmod 700 "$S/munge"
munged --key-file="$S/munge/munge.key" --socket="$S/munge/munge.socket" \
  --pid-file="$S/munge/munged.pid" --log-file="$S/munge/munged.log" --seed-file="$S/munge/seed" -f \
  || why "munged does not start: $(tail -3 "$S/munge/munged.log" 2>/dev/null)"
# Two free ports next to each other, away from Slurm's defaults (another Slurm may run).
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
ctl=0
for p in $(seq $((26817 + ($$ % 200) * 2)) 2 27999); do
  if port_free "$p" && port_free $((p + 1)); then ctl=$p; break; fi
done
[ "$ctl" -gt 0 ] || why "no two free ports in 26817..27999"
cat > "$S/slurm.conf" <<CONF
ClusterName=opensimtest
SlurmctldHost=$H
AuthType=auth/munge
AuthInfo=socket=$S/munge/munge.socket
CredType=cred/munge
SlurmUser=root
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/run/slurmctld.pid
SlurmdPidFile=$S/run/slurmd.pid
SlurmctldLogFile=$S/log/slurmctld.log
SlurmdLogFile=$S/log/slurmd.log
SlurmctldPort=$ctl
SlurmdPort=$((ctl + 1))
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$H CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=main Nodes=$H Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$S/slurm.conf
slurmctld -f "$SLURM_CONF" || why "slurmctld does not start: $(tail -3 "$S/log/slurmctld.log" 2>/dev/null)"
sleep 1
slurmd -f "$SLURM_CONF" || why "slurmd does not start: $(tail -3 "$S/log/slurmd.log" 2>/dev/null)"
for _ in $(seq 60); do
  state=$(sinfo -h -o %T 2>/dev/null | head -1)
  [ "$state" = idle ] && { echo "$SLURM_CONF"; exit 0; }
  sleep 0.5
done
why "the node did not become idle in 30 s (state '${state:-none}'): $(tail -3 "$S/log/slurmd.log" 2>/dev/null)"
