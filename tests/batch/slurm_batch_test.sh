#!/usr/bin/env bash
# A single-node Slurm on localhost, started and stopped by this test (as root, as CI runs it):
# munged on its own socket, key and pid files, slurmctld and slurmd from a generated slurm.conf on
# free ports, all in a temporary folder. It runs a batch of 4 short runs with --backend slurm, then
# the same batch with the local backend, and compares the runs' state hashes (bit-identical).
#   slurm_batch_test.sh HUDSIM BATCH_FILE WORK_DIR
# Exit 77 (ctest SKIP_RETURN_CODE) only when the Slurm or munge programs are not installed.
set -uo pipefail
hudsim="$1"; batch="$2"; work="$3"

for p in munged slurmctld slurmd sbatch squeue scontrol scancel; do
  if ! command -v "$p" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$p" ]; then
    echo "SKIP: '$p' is not installed (install slurm-wlm and munge: HUDSIM_SLURM=1 tools/setup.sh)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "FAIL: the Slurm test starts munged, slurmctld and slurmd itself and needs root (CI runs as root)"
  exit 1
fi
PATH="$PATH:/usr/sbin"

rm -rf "$work"; mkdir -p "$work"
tmp="$(mktemp -d /tmp/hudsim-slurm.XXXXXX)"
chmod 755 "$tmp"   # the munge socket's folder must be searchable by every user
export SLURM_CONF="$tmp/slurm.conf"   # before any Slurm command: without it they look up DNS
cleanup() {
  scancel --quiet --name=hudsim-batch >/dev/null 2>&1 || true   # jobs first
  for d in slurmd slurmctld munged; do
    [ -f "$tmp/$d.pid" ] && kill "$(cat "$tmp/$d.pid")" 2>/dev/null
  done
  # slurmstepd may outlive slurmd: this test's (its environment names the test's slurm.conf), by PID.
  for pid in $(pgrep -x slurmstepd 2>/dev/null); do
    grep -qa "$tmp" "/proc/$pid/environ" 2>/dev/null && kill -9 "$pid" 2>/dev/null
  done
  wait 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT

# Free ports: ask the kernel for two.
read -r ctld_port slurmd_port < <(python3 -c 'import socket
s=[socket.socket() for _ in range(2)]
[x.bind(("127.0.0.1",0)) for x in s]
print(*[x.getsockname()[1] for x in s])')

# munged with its own key, socket, pid and log.
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge.key"
mkdir -p "$tmp/munge"; chmod 755 "$tmp/munge"
munged -F --force --key-file="$tmp/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge.seed" > "$tmp/munged.out" 2>&1 &
munge_pid=$!
echo $munge_pid > "$tmp/munged.pid"
for _ in $(seq 50); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/munge.socket" ] || { echo "FAIL: munged did not start"; cat "$tmp/munged.log"; exit 1; }

cpus="$(nproc)"
mem="$(awk '/MemTotal/ { print int($2 / 1024 * 0.8) }' /proc/meminfo)"
mkdir -p "$tmp/spool/ctld" "$tmp/spool/d"
cat > "$SLURM_CONF" <<CONF
ClusterName=hudsimtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/spool/ctld
SlurmdSpoolDir=$tmp/spool/d
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobCompType=jobcomp/filetxt
JobCompLoc=$tmp/jobcomp.txt
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
MinJobAge=600
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -D -i -f "$SLURM_CONF" > "$tmp/slurmctld.out" 2>&1 &
echo $! > "$tmp/slurmctld.pid"
slurmd -D -N localhost -f "$SLURM_CONF" > "$tmp/slurmd.out" 2>&1 &
echo $! > "$tmp/slurmd.pid"
up=0
for _ in $(seq 100); do
  if sinfo -h -o '%T' 2>/dev/null | grep -Eq '^(idle|mixed|allocated)'; then up=1; break; fi
  sleep 0.2
done
if [ "$up" != 1 ]; then
  echo "FAIL: the node did not come up"; sinfo 2>&1; tail -20 "$tmp/slurmctld.log" "$tmp/slurmd.log"; exit 1
fi
echo "slurm: node up ($(sinfo -h -o '%N %T %c CPUs'))"

start0=$(date +%s.%N)
"$hudsim" batch "$batch" --backend slurm --out "$work/slurm"
slurm_rc=$?
end=$(date +%s.%N)
echo "slurm backend: exit $slurm_rc, $(python3 -c "print(f'{$end - $start0:.1f}')") s from submission to all results gathered"
start=$(date +%s.%N)
"$hudsim" batch "$batch" --backend local --jobs "$cpus" --out "$work/local"
local_rc=$?
lend=$(date +%s.%N)
echo "local backend ($cpus jobs): exit $local_rc, $(python3 -c "print(f'{$lend - $start:.1f}')") s"
echo "slurm overhead over the local pool: $(python3 -c "print(f'{($end - $start0) - ($lend - $start):.1f}')") s"

python3 - "$work/slurm/results.csv" "$work/local/results.csv" <<'PY'
import csv, sys
def rows(p):
    with open(p) as f:
        return {r["id"]: r for r in csv.DictReader(f)}
s, l = rows(sys.argv[1]), rows(sys.argv[2])
ok = len(s) == 4 and s.keys() == l.keys()
for k in sorted(s):
    same = s[k]["state_hash"] == l[k]["state_hash"] and s[k]["state_hash"].startswith("0x") and s[k]["status"] == "completed" == l[k]["status"]
    same = same and s[k]["score"] == l[k]["score"]
    print(f"{k} slurm {s[k]['status']} {s[k]['state_hash']} score {s[k]['score']}  local {l[k]['status']} {l[k]['state_hash']} score {l[k]['score']}  {'same' if same else 'DIFFERENT'}")
    ok = ok and same
print("slurm and local summaries identical" if ok else "FAIL: the backends differ")
sys.exit(0 if ok else 1)
PY
cmp_rc=$?
[ $slurm_rc -le 1 ] && [ $local_rc -le 1 ] && [ $cmp_rc -eq 0 ]
