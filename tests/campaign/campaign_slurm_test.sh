#!/usr/bin/env bash
# The Slurm recipe of docs/campaigns.md on a private one-node cluster: munged with its own key and
# socket, slurmctld and slurmd (Debian's packages) with their own slurm.conf, ports and state under
# the build folder. The small campaign goes out as the document's job array of
# docs/campaign.sbatch, one element per task, merged by a dependent job, and beside it as an array
# of ranges of three tasks; each element's log and exit status, one result per task, and a table
# equal to the reference `campaign run -j 1`'s. The daemons are stopped however the test ends.
#
# usage: campaign_slurm_test.sh BINARY_DIR SOURCE_DIR
set -euo pipefail
binary_dir=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
source "$source_dir/tests/campaign/recipe_lib.sh"

work=$binary_dir/test_scratch/campaign_slurm_test
cluster=$work/cluster
socket=$cluster/munge/munge.socket
export SLURM_CONF=$cluster/slurm.conf
timeout_s=30
recipe_timeout_s=120

for tool in munged mungekey slurmctld slurmd sbatch sinfo squeue scancel python3; do
  command -v "$tool" >/dev/null || fail "$tool is not installed (scripts/setup installs it)"
done
(($(id -u) == 0)) || fail "slurmd must run as root: run this test as root (the CI container does)"
((${#socket} < 108)) || fail "$socket: longer than a Unix socket path may be"
# docs/campaigns.md shows the script the test runs.
script=$source_dir/docs/campaign.sbatch
shown=$(doc_block \
  '<!-- docs/campaign.sbatch, compared with the file by tests/campaign/campaign_slurm_test.sh. -->')
[ "$shown" = "$(cat "$script")" ] ||
  fail "docs/campaigns.md shows another script than $script: $(diff <(echo "$shown") "$script")"

# Daemons a killed earlier run of this test left behind: those whose command line names its folder.
for pid_file in "$cluster"/*.pid; do
  [ -f "$pid_file" ] || continue
  pid=$(cat "$pid_file")
  if tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null | grep -qF "$cluster/"; then
    kill -KILL "$pid" 2>/dev/null || true
  fi
done

make_recipe_folder "$work"
mkdir -p "$cluster/munge" "$cluster/state" "$cluster/spool"
chmod 700 "$cluster/state" "$cluster/spool"
chmod 755 "$cluster/munge"
ln -s "$script" "$work/campaign.sbatch"

munged_pid=""
slurmctld_pid=""
slurmd_pid=""
recipe_pid=""
ranges_pid=""

print_logs() {
  local log
  for log in "$cluster"/*.log "$cluster"/*.out "$work"/slurm-*.out "$work"/{recipe,ranges}.log; do
    [ -f "$log" ] || continue
    echo "--- $log"
    tail -n 60 "$log"
  done
}

# Stops `pid` (TERM, then KILL after 10 s) and waits for it.
stop() {
  local pid=$1 tries=0
  [ -n "$pid" ] || return 0
  kill -TERM "$pid" 2>/dev/null || return 0
  while kill -0 "$pid" 2>/dev/null && ((tries < 100)); do
    sleep 0.1
    tries=$((tries + 1))
  done
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}

# The slurmstepd processes of this cluster: those started under its configuration.
job_steps() {
  local pid
  for pid in $(pgrep -x slurmstepd || true); do
    if { tr '\0' '\n' <"/proc/$pid/environ"; } 2>/dev/null |
      grep -qxF "SLURM_CONF=$SLURM_CONF"; then
      echo "$pid"
    fi
  done
}

# Cancels every job of the private cluster, stops its daemons, and prints their logs on failure.
cleanup() {
  local status=$? tries=0 pid
  trap - EXIT INT TERM
  stop "$recipe_pid"
  stop "$ranges_pid"
  if [ -n "$slurmctld_pid" ] && kill -0 "$slurmctld_pid" 2>/dev/null; then
    squeue -h -o %A 2>/dev/null | xargs -r scancel 2>/dev/null || true
    while [ -n "$(squeue -h -o %A 2>/dev/null)" ] && ((tries < 100)); do
      sleep 0.1
      tries=$((tries + 1))
    done
  fi
  tries=0
  while [ -n "$(job_steps)" ] && ((tries < 50)); do
    sleep 0.1
    tries=$((tries + 1))
  done
  stop "$slurmd_pid"
  stop "$slurmctld_pid"
  for pid in $(job_steps); do
    echo "stopping the job step $pid" >&2
    kill -KILL "$pid" 2>/dev/null || true
  done
  stop "$munged_pid"
  if ((status != 0)); then
    print_logs
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# Waits up to timeout_s for the command to succeed.
wait_for() {
  local what=$1 start=$SECONDS
  shift
  until "$@"; do
    ((SECONDS - start < timeout_s)) || fail "$what: not within ${timeout_s} s"
    sleep 0.2
  done
}

# munge: a private key and socket.
mungekey --create --keyfile="$cluster/munge/munge.key"
chmod 600 "$cluster/munge/munge.key"
munged --foreground --socket="$socket" --key-file="$cluster/munge/munge.key" \
  --pid-file="$cluster/munged.pid" --log-file="$cluster/munged.log" \
  --seed-file="$cluster/munge/munged.seed" >"$cluster/munged.out" 2>&1 &
munged_pid=$!
wait_for "munged's socket $socket" test -S "$socket"

# slurm.conf: one node on 127.0.0.1 with two CPUs, no cgroups, no accounting, two free ports.
read -r slurmctld_port slurmd_port < <(python3 -c '
import socket
sockets = [socket.socket() for _ in range(2)]
for s in sockets:
    s.bind(("127.0.0.1", 0))
print(*(s.getsockname()[1] for s in sockets))')
cat >"$SLURM_CONF" <<EOF
ClusterName=marsupialtest
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$slurmctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
# A finished job is forgotten after 4 s, so that sbatch --wait polls every 2 s; pending jobs are
# tried every second, so that a freed CPU takes the next element within a second, not 3.
MinJobAge=4
SchedulerParameters=sched_interval=1
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 RealMemory=1024 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
# In the foreground (-D) with their logs on stderr.
slurmctld -D -f "$SLURM_CONF" >"$cluster/slurmctld.log" 2>&1 &
slurmctld_pid=$!
slurmd -D -N localhost -f "$SLURM_CONF" >"$cluster/slurmd.log" 2>&1 &
slurmd_pid=$!
node_idle() { [ "$(sinfo -h -n localhost -o %T 2>/dev/null)" = idle ]; }
wait_for "the node localhost idle in sinfo" node_idle
echo "--- the cluster is up (${SECONDS} s)"

# The recipe as docs/campaigns.md writes it, but for two options: the node has 1024 MiB, so the
# array asks for --mem=1G (the command line overrides the script's #SBATCH lines), and the merge
# job's sbatch waits for it to end.
block=$(doc_block '<!-- Run by tests/campaign/campaign_slurm_test.sh. -->')
recipe=$(sed -e 's/^job=$(sbatch /job=$(sbatch --mem=1G /' \
  -e 's/^sbatch --dependency=/sbatch --wait --dependency=/' <<<"$block")
grep -q -- '--mem=1G' <<<"$recipe" ||
  fail "docs/campaigns.md: the Slurm recipe has no 'job=\$(sbatch ' line"
grep -q -- '--wait' <<<"$recipe" ||
  fail "docs/campaigns.md: the Slurm recipe has no 'sbatch --dependency=' line"
cd "$work"
printf '%s\necho "$job" >array_job\n' "$recipe" >recipe.sh
echo "--- $work/recipe.sh"
cat recipe.sh
# Meanwhile, ranges: an array of three tasks per element (0-2, 3-3), waited for by sbatch, into
# OUT3. Both in the background, so that a signal to the test stops them at once.
n=$(task_count)
timeout "$recipe_timeout_s" sbatch --parsable --wait --mem=1G --array=0-$(((n + 2) / 3 - 1)) \
  campaign.sbatch C.yaml OUT3 3 >ranges_job 2>ranges.log &
ranges_pid=$!
timeout "$recipe_timeout_s" bash -euo pipefail recipe.sh >recipe.log 2>&1 &
recipe_pid=$!
wait "$recipe_pid" ||
  fail "the recipe failed (exit status $?; 124: not within ${recipe_timeout_s} s)"
recipe_pid=""
cat recipe.log
wait "$ranges_pid" ||
  fail "the array of ranges failed (exit status $?; 124: not within ${recipe_timeout_s} s)"
ranges_pid=""
echo "--- both arrays ran (${SECONDS} s)"

# Checks the logs of the array `job`, K tasks per element: each element's range, the tasks it
# ran, and its exit status 0 in slurmctld's log (there is no accounting to ask).
check_array() {
  local job=$1 per_element=$2 n elements element first last out logs exited
  n=$(task_count)
  elements=$(((n + per_element - 1) / per_element))
  for ((element = 0; element < elements; ++element)); do
    first=$((element * per_element))
    last=$((first + per_element - 1 < n ? first + per_element - 1 : n - 1))
    out=slurm-${job}_${element}.out
    [ -f "$out" ] || fail "no $out for array element $element"
    grep -q "^array element $element on .*: tasks $first-$last of $n\$" "$out" ||
      fail "$out: not element $element's range $first-$last: $(cat "$out")"
    grep -qx "$((last - first + 1)) run, 0 already finished" "$out" ||
      fail "$out: not $((last - first + 1)) tasks run: $(cat "$out")"
  done
  logs=$(find . -maxdepth 1 -name "slurm-${job}_*.out" | wc -l)
  ((logs == elements)) || fail "$logs logs of array $job for $elements elements"
  exited=$(grep -c "_job_complete: JobId=${job}_[0-9]*([0-9]*) WEXITSTATUS 0\$" \
    "$cluster/slurmctld.log" || true)
  ((exited == elements)) ||
    fail "$exited of the $elements elements of array $job exited with status 0"
}

# The recipe's array: one task per element, merged by its dependent job.
check_array "$(cat array_job)" 1
check_against_reference "$work/OUT"

# The array of ranges, merged here.
check_array "$(cat ranges_job)" 3
marsupial campaign merge OUT3
check_against_reference "$work/OUT3"
echo "slurm: $n tasks in $n array elements, and in ranges of 3, merged equal to the -j 1 run's"
