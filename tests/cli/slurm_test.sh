#!/usr/bin/env bash
# `turf experiment --slurm --submit` on a real engine (issue 11 item 6): starts a one-node Slurm
# cluster on this machine (munged, slurmctld, slurmd as root, every file in one scratch
# directory, localhost only; recipe in shared/reference/experiments-at-scale.md section 1),
# submits a small experiment as a 3-task job array plus its merge job (`turf experiment merge
# DIR`), and checks that the merged episodes.csv equals a local run's byte for byte in every
# reproducible column (all but the two wall-clock replan-time columns at the end). Stops the
# daemons it started by PID.
#   tests/cli/slurm_test.sh TURF_BINARY SOURCE_DIR        (root; packages slurm-wlm, munge)
set -uo pipefail
turf="$1"
src="$2"
if [[ "$(id -u)" -ne 0 ]]; then echo "FAIL needs root (Slurm daemons run as root here)"; exit 1; fi
for b in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$b" >/dev/null || { echo "FAIL $b missing (apt-get install slurm-wlm munge)"; exit 1; }
done
T="$(mktemp -d /tmp/turf_slurm.XXXXXX)"
chmod 0755 "$T"
mkdir -p "$T"/{etc,munge,spool,state,log,run}
chmod 0755 "$T/munge"
export SLURM_CONF="$T/etc/slurm.conf"

stop_pid_file() {  # stop the daemon whose PID the file holds, waiting up to 10 s
  local f="$1" p
  [[ -f "$f" ]] || return 0
  p="$(cat "$f")"
  for _ in $(seq 1 100); do kill -0 "$p" 2>/dev/null || return 0; sleep 0.1; done
  kill "$p" 2>/dev/null
}
cleanup() {
  scontrol shutdown >/dev/null 2>&1
  stop_pid_file "$T/run/slurmctld.pid"
  stop_pid_file "$T/run/slurmd.pid"
  [[ -f "$T/munge/munged.pid" ]] && kill "$(cat "$T/munge/munged.pid")" 2>/dev/null
  rm -rf "$T"
}
trap cleanup EXIT

mungekey --create --keyfile="$T/munge/munge.key" >/dev/null 2>&1 && chmod 0600 "$T/munge/munge.key"
munged --key-file="$T/munge/munge.key" --socket="$T/munge/munge.socket.2" \
  --pid-file="$T/munge/munged.pid" --log-file="$T/munge/munged.log" --seed-file="$T/munge/munged.seed" ||
  { echo "FAIL munged did not start"; exit 1; }
cat > "$SLURM_CONF" <<CONF
ClusterName=turftest
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/munge.socket.2
MailProg=/bin/true
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
SlurmdSpoolDir=$T/spool
StateSaveLocation=$T/state
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$T/log/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=localhost CPUs=2 Sockets=1 CoresPerSocket=2 ThreadsPerCore=1 RealMemory=2000 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF" || { echo "FAIL slurmctld did not start"; exit 1; }
slurmd -f "$SLURM_CONF" -N localhost || { echo "FAIL slurmd did not start"; exit 1; }
for _ in $(seq 1 300); do [[ "$(sinfo -h -o %t 2>/dev/null)" == idle ]] && break; sleep 0.1; done
if [[ "$(sinfo -h -o %t 2>/dev/null)" != idle ]]; then
  echo "FAIL node not idle: $(sinfo 2>&1 | tail -2) $(tail -3 "$T/log/slurmctld.log")"; exit 1
fi
echo "ok   one-node cluster up: $(sinfo -h | head -1)"

cat > "$T/ab.yaml" <<YAML
name: slurm_ab
scenarios: [$src/scenarios/slalom.yaml]
starts: [left, right]
seeds: "1-3"
duration_s: 4
arms:
  - {name: g, planner: go_to_goal}
  - {name: pf, planner: potential_field, planner_params: {repulsion_range_m: 0.3}}
YAML
"$turf" experiment "$T/ab.yaml" --jobs 1 --out "$T/local" >/dev/null 2>"$T/local.err" ||
  { echo "FAIL local run: $(tail -2 "$T/local.err")"; exit 1; }

start=$(date +%s)
"$turf" experiment "$T/ab.yaml" --out "$T/cluster" --slurm --shards 3 --jobs 1 --submit 2>"$T/submit.err" ||
  { echo "FAIL submit: $(cat "$T/submit.err")"; exit 1; }
for _ in $(seq 1 1200); do [[ -z "$(squeue -h 2>/dev/null)" ]] && break; sleep 0.25; done
took=$(( $(date +%s) - start ))
fails=0
if [[ -n "$(squeue -h 2>/dev/null)" ]]; then echo "FAIL jobs still queued after 300 s: $(squeue)"; fails=1; fi
# compared on the reproducible columns (all but the last two, wall-clock replan times)
if cmp -s <(cut -d, -f1-20 "$T/cluster/episodes.csv") <(cut -d, -f1-20 "$T/local/episodes.csv") &&
   [[ -s "$T/cluster/summary.md" ]] && grep -q "experiment merge" "$T/cluster/slurm/merge.sbatch"; then
  echo "ok   3-task array + afterok merge in ${took} s: merged episodes.csv equals the local run's"
else
  echo "FAIL merged episodes.csv differs or is missing"
  cat "$T/submit.err"; tail -5 "$T"/cluster/slurm/*.out 2>/dev/null; cat "$T/log/jobcomp.txt" 2>/dev/null
  fails=1
fi
grep -c "JobState=COMPLETED" "$T/log/jobcomp.txt" | sed 's/^/     completed tasks and jobs: /'
exit $fails
