#!/usr/bin/env bash
# A real single-node Slurm (slurmctld + slurmd + munged, private ports, sockets and state in a
# temporary folder, stopped on exit) runs a sweep as a job array through
# scripts/slurm/sweep.sbatch, whose dependent job merges the shards. The merged run must equal a
# single-process run apart from timing and provenance columns, and record every shard's host.
# Exit 77 (skipped) when Slurm or munge is not installed. Run from the repository root.
set -euo pipefail
VOXLAB=$(realpath "${1:-build/bin/voxlab}")
for t in slurmctld slurmd munged mungekey sbatch squeue python3; do
  command -v "$t" >/dev/null || { echo "array_sweep: $t not installed (slurm-wlm, munge): skipped"; exit 77; }
done
T=$(mktemp -d /tmp/voxlab-slurm.XXXXXX)
cleanup() {
  for p in "$T"/slurmd.pid "$T"/slurmctld.pid "$T"/munged.pid; do
    [ -f "$p" ] && kill "$(cat "$p")" 2>/dev/null || true
  done
  sleep 1
  rm -rf "$T"
}
trap cleanup EXIT
H=$(hostname -s)
mkdir -p "$T/spool" "$T/state" "$T/out"
mungekey --create --keyfile="$T/munge.key" >/dev/null 2>&1
chmod 600 "$T/munge.key"
munged --force --key-file="$T/munge.key" --socket="$T/munge.socket" --pid-file="$T/munged.pid" \
  --log-file="$T/munged.log" --seed-file="$T/munged.seed"
cat > "$T/slurm.conf" <<CONF
ClusterName=voxlabtest
SlurmctldHost=$H
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$T/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SlurmUser=root
SlurmdUser=root
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmdSpoolDir=$T/spool
StateSaveLocation=$T/state
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$H CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$T/slurm.conf
slurmctld -i
slurmd
for i in $(seq 1 100); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 0.2
done
sinfo -h -o %t | grep -q idle || { echo "array_sweep: the node never became idle"; tail -20 "$T"/slurm*.log; exit 1; }

CFG=tests/configs/tiny.yaml
OUT=$T/out/merged
job=$(VOXLAB="$VOXLAB" VOXLAB_SLURM_LOGS="$T" sbatch --parsable --array=0-2 --output="$T/task-%a.out" \
  scripts/slurm/sweep.sbatch "$CFG" "$OUT" --quick)
echo "array_sweep: array job $job"
# The array's first task submits the merge; wait until no job of ours is left.
for i in $(seq 1 600); do
  [ -f "$OUT/summary.csv" ] && [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 0.5
done
[ -f "$OUT/summary.csv" ] || { echo "array_sweep: no merged run"; tail -n 20 "$T"/task-*.out "$T"/voxlab-*-merge.out; exit 1; }
"$VOXLAB" run "$CFG" --quick --no-progress --out "$T/out/single" >/dev/null
python3 - "$T/out/single" "$OUT" "$H" <<'PY'
import csv, re, sys
single, merged, host = sys.argv[1:4]
def stable(p):
    rows = list(csv.reader(open(p)))
    keep = [i for i, h in enumerate(rows[0]) if not h.endswith("_ms") and h not in ("host", "worker", "started")]
    return [[r[i] for i in keep] for r in rows]
assert stable(single + "/runs.csv") == stable(merged + "/runs.csv"), "merged Slurm run differs from the single run"
assert stable(single + "/summary.csv") == stable(merged + "/summary.csv"), "summaries differ"
workers = {r["worker"] for r in csv.DictReader(open(merged + "/runs.csv"))}
assert workers == {"shard 0/3", "shard 1/3", "shard 2/3"}, workers
resolved = open(merged + "/resolved.yaml").read()
hosts = re.search(r"\n  hosts:\n((?:    - .*\n)+)", resolved)
assert hosts and host in hosts.group(1), resolved
print("array_sweep: 3 array tasks merged by the dependent job = the single run; workers", sorted(workers))
PY
