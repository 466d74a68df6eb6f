#!/usr/bin/env bash
# A sweep as a Slurm array job on the live single-node cluster of the slurm_cluster fixture
# (scripts/slurm-local.sh; SLURM_CONF set by tests/crossval/CMakeLists.txt). The README's
# "Beyond one machine" shows these commands. Usage: slurm_sweep.sh STIFFX CASE WORKDIR
#  1. `stiffx sweep CASE --slurm 4`: 4 array tasks and the dependent merge; the merged sweep.json
#     equals the unsharded run's byte for byte.
#  2. Again with --partition, one shard killed (scancel of array task 2 while the partition is
#     held down, so that it is killed before it ran, whatever the machine's speed): the merge
#     never starts (DependencyNeverSatisfied); submitted alone it refuses, naming shard 2/4;
#     rerunning that one shard (sbatch --array=2) and then the merge completes the sweep, byte
#     for byte the unsharded run.
# Nothing is skipped: without a running cluster the test fails, printing the daemons' logs.
set -euo pipefail
stiffx="$1"
case_file="$2"
work="$3"
state="$(dirname "${SLURM_CONF:-/nonexistent/slurm.conf}")"
folder=zhang2018_2rpu2spr_home_sweep_fig4_alpha_beta
timeout=90 # seconds per wait: a job starts within about 1 s here (scripts/slurm-local.sh)

fail() {
  echo "FAIL: $*"
  echo "----- squeue -----"
  squeue 2>&1 || true
  for f in "$work"/*/slurm/*.log "$state"/log/*.log; do
    [ -f "$f" ] || continue
    echo "----- $f (last 30 lines) -----"
    tail -n 30 "$f"
  done
  exit 1
}

[ -f "${SLURM_CONF:-}" ] || fail "SLURM_CONF ('${SLURM_CONF:-}') is no file: the slurm_cluster fixture did not start"
sinfo -h -o %T >/dev/null 2>&1 || fail "sinfo cannot reach the cluster of $SLURM_CONF"
partition=$(sinfo -h -o %R | head -n 1)

job_field() { { scontrol show job -o "$1" 2>/dev/null || true; } | sed -n "s/.* $2=\([^ ]*\).*/\1/p" | head -n 1; }

# Waits until job $1 is in state $2 (failing on any final state but $2).
wait_state() {
  local t=0 st
  while :; do
    st=$(job_field "$1" JobState)
    [ "$st" = "$2" ] && return 0
    case "$st" in COMPLETED | FAILED | CANCELLED | TIMEOUT | OUT_OF_MEMORY | NODE_FAIL | BOOT_FAIL)
      fail "job $1 ended $st, expected $2" ;;
    esac
    [ "$t" -lt $((timeout * 5)) ] || fail "job $1 is '$st' after ${timeout} s, expected $2"
    sleep 0.2
    t=$((t + 1))
  done
}

# The job id that `stiffx sweep --slurm` printed for $2 (shards or merge) in file $1.
printed_job() { sed -n "s/^slurm: $2: job \([0-9][0-9]*\) .*/\1/p" "$1"; }

rm -rf "$work"
mkdir -p "$work"
cd "$work"
sweep=(sweep "$case_file" --sweep fig4_alpha_beta --models analytic,beam)

"$stiffx" "${sweep[@]}" --threads 1 --out serial >serial.log || fail "the unsharded sweep failed: $(cat serial.log)"

# 1. The array job and its dependent merge.
"$stiffx" "${sweep[@]}" --slurm 4 --out array >submit.log || fail "submission: $(cat submit.log)"
cat submit.log
shards=$(printed_job submit.log shards)
merge=$(printed_job submit.log merge)
[ -n "$shards" ] && [ -n "$merge" ] || fail "no job ids printed: $(cat submit.log)"
wait_state "$merge" COMPLETED
for i in 0 1 2 3; do wait_state "${shards}_$i" COMPLETED; done
cmp serial/$folder/sweep.json array/$folder/sweep.json || fail "merged sweep.json differs from the unsharded one"
echo "ok: 4 shards (job $shards) and the merge (job $merge): sweep.json byte-identical to the unsharded run"

# 2. One shard killed: submitted while the partition is down, task 2 cancelled before it runs.
scontrol update PartitionName="$partition" State=DOWN
"$stiffx" "${sweep[@]}" --slurm 4 --partition "$partition" --out killed >submit2.log ||
  { scontrol update PartitionName="$partition" State=UP; fail "submission: $(cat submit2.log)"; }
shards=$(printed_job submit2.log shards)
merge=$(printed_job submit2.log merge)
dep=$(job_field "$merge" Dependency)
[[ "$dep" == "afterok:${shards}_"* ]] || fail "merge job $merge depends on '$dep', expected afterok:$shards"
scancel "${shards}_2"
scontrol update PartitionName="$partition" State=UP
for i in 0 1 3; do wait_state "${shards}_$i" COMPLETED; done
# A pending array task that is cancelled leaves the array: Slurm knows no job ${shards}_2.
[ -z "$(job_field "${shards}_2" JobState)" ] || fail "task ${shards}_2 ran: $(job_field "${shards}_2" JobState)"
t=0
until [ "$(job_field "$merge" Reason)" = DependencyNeverSatisfied ]; do
  [ "$t" -lt $((timeout * 5)) ] || fail "merge job $merge: reason '$(job_field "$merge" Reason)', expected DependencyNeverSatisfied"
  sleep 0.2
  t=$((t + 1))
done
[ "$(job_field "$merge" JobState)" = PENDING ] || fail "merge job $merge ran without shard 2"
echo "ok: shard 2 killed (job ${shards}_2 cancelled); merge job $merge pending: DependencyNeverSatisfied"
scancel "$merge"

# The merge submitted alone refuses, naming the missing shard, and writes nothing.
alone=$(sbatch --parsable killed/slurm/merge.sbatch)
wait_state "$alone" FAILED
grep -F "error: merge: shard 2/4 is missing" "killed/slurm/merge_$alone.log" ||
  fail "merge job $alone did not name shard 2/4: $(cat "killed/slurm/merge_$alone.log")"
[ ! -e killed/$folder ] || fail "the refused merge wrote killed/$folder"

# Shard 2 alone, then the merge.
rerun=$(sbatch --parsable --array=2 killed/slurm/shards.sbatch)
rerun=${rerun%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$rerun" killed/slurm/merge.sbatch)
merge=${merge%%;*}
wait_state "$merge" COMPLETED
[ "$(scontrol show job -o "$rerun" | grep -c JobState=COMPLETED)" = 1 ] || fail "the rerun $rerun ran other than one task"
cmp serial/$folder/sweep.json killed/$folder/sweep.json || fail "sweep.json after the rerun differs from the unsharded one"
echo "ok: shard 2 rerun alone (job $rerun), merge (job $merge): sweep.json byte-identical to the unsharded run"
