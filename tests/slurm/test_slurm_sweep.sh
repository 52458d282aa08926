#!/usr/bin/env bash
# scripts/slurm_sweep.sh on a real Slurm: a private single-node cluster (munged, slurmctld,
# slurmd from Debian's slurm-wlm and munge, started by scripts/local_slurm.sh on its own
# ports, key and folders) runs the sweeps a cluster user would submit, and the merged results
# are compared byte for byte with unsharded runs. Every daemon it started is stopped by PID,
# whatever happens. Exit 77 (ctest: skipped) when Slurm is not installed, or when slurmd
# cannot run here (no cgroup filesystem: scripts/local_slurm.sh check).
#
#   tests/slurm/test_slurm_sweep.sh build/otec-crl
set -uo pipefail
[ $# -eq 1 ] || { echo "usage: $0 OTEC_CRL_BINARY" >&2; exit 2; }
bin=$(realpath "$1")
src=$(realpath "$(dirname "$0")/../..")
smoke=$src/configs/smoke.yaml
sweep=$src/scripts/slurm_sweep.sh
for program in munged slurmctld slurmd sbatch squeue scontrol scancel; do
  if ! command -v "$program" >/dev/null; then
    echo "SKIPPED: $program is not installed (scripts/setup.sh --slurm installs slurm-wlm and munge)"
    exit 77
  fi
done
if ! reason=$("$src/scripts/local_slurm.sh" check); then
  echo "SKIPPED: $reason"
  exit 77
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/otec-slurm-test.XXXXXX")
cluster=$tmp/cluster
cleanup() {
  "$src/scripts/local_slurm.sh" stop "$cluster"
  if [ "${failed:-1}" -eq 0 ]; then rm -rf "$tmp"; else echo "kept $tmp for inspection"; fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM
"$src/scripts/local_slurm.sh" start "$cluster" || exit 1
export SLURM_CONF=$cluster/slurm.conf OTEC_CRL=$bin
unset SBATCH SQUEUE CPUS

passed=0 failed=0
ok() {
  passed=$((passed + 1))
  echo "ok - $1"
}
not_ok() {
  failed=$((failed + 1))
  echo "not ok - $1"
}
check() {
  local what=$1
  shift
  if "$@"; then ok "$what"; else not_ok "$what"; fi
}

# The state of every task of job $1 (one line each), also after it ended.
job_states() {
  squeue --noheader --array --states=all --jobs="$1" --format=%T 2>/dev/null
}
finished() {
  local states
  states=$(job_states "$1")
  [ -n "$states" ] && ! grep -qE '^(PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED|REQUEUED)$' <<<"$states"
}
# Waits (at most $2 s) until every task of job $1 has ended; prints their states.
wait_job() {
  [ -n "$1" ] || { echo "no job id"; return; }
  for _ in $(seq 1 $(($2 * 5))); do
    finished "$1" && break
    sleep 0.2
  done
  job_states "$1" | sort | uniq -c | tr -s ' ' | tr '\n' ';'
}
# "submitted array job A (...) and merge job M" -> "A M"
job_ids() {
  sed -n 's/^submitted array job \([0-9]*\) .* merge job \([0-9]*\)$/\1 \2/p' <<<"$1"
}
# The result files of otec-crl in $1 and $2 are the same bytes.
same_results() {
  local file status=0
  for file in config.resolved.yaml regimes.csv rewards.csv forgetting.csv stability_plasticity.csv \
    learning_curves.csv summary.csv runs.csv; do
    if ! cmp -s "$1/$file" "$2/$file"; then
      echo "  $file differs: $1 vs $2" >&2
      status=1
    fi
  done
  return $status
}
job_field() {
  scontrol show job "$1" | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1
}

echo "# 1. no extra otec-crl flags (the default ablate sweep of the smoke config)"
"$bin" -q ablate "$smoke" --out "$tmp/whole_plain" >/dev/null &
reference=$!
submitted=$(CPUS=1 "$sweep" -n 2 -o "$tmp/plain" "$smoke" 2>&1)
check "a sweep without otec-crl flags is submitted" test $? -eq 0
read -r array merge < <(job_ids "$submitted")
echo "  $(wait_job "$merge" 240)"
check "its two shards completed" test "$(job_states "$array" | sort -u)" = COMPLETED
check "its merge completed" test "$(job_states "$merge")" = COMPLETED
wait "$reference"
check "merged = unsharded, byte for byte" same_results "$tmp/whole_plain" "$tmp/plain/merged"

echo "# 2. flags, sbatch options, and an output path with non-ASCII bytes, quotes and \$ (C locale)"
flags=(--methods ppo,ppo_ewc --lambda 50 --seeds 1,2 --tasks T1,T2 --set "experiment.sp_alpha=0.25")
"$bin" -q train "$smoke" "${flags[@]}" --out "$tmp/whole_flags" >/dev/null &
reference=$!
odd="$tmp/sweep λ 'q' \$HOME %a"
mkdir -p "$tmp/cwd"
submitted=$(cd "$tmp/cwd" && LC_ALL=C CPUS=1 "$sweep" -n 3 -c train -o "$odd" -t 10 --mem 64 -A otec-test \
  --sbatch-arg=--comment=otec-crl-test "$smoke" "${flags[@]}" 2>&1)
check "a sweep with flags into an odd path is submitted" test $? -eq 0
read -r array merge < <(job_ids "$submitted")
check "-t reaches sbatch" test "$(job_field "${array}_1" TimeLimit)" = 00:10:00
check "-A reaches sbatch" test "$(job_field "${array}_1" Account)" = otec-test
check "--mem reaches sbatch" test "$(job_field "${array}_1" MinMemoryNode)" = 64M
check "--sbatch-arg reaches sbatch" test "$(job_field "$merge" Comment)" = otec-crl-test
echo "  $(wait_job "$merge" 240)"
check "its merge completed" test "$(job_states "$merge")" = COMPLETED
wait "$reference"
check "merged = unsharded, byte for byte" same_results "$tmp/whole_flags" "$odd/merged"
check "nothing was written outside the output folder" test -z "$(ls -A "$tmp/cwd")"
check "the shard logs are in the output folder" test -s "$odd/logs/shard_3.log"

echo "# 3. a cancelled shard: the merge is cancelled, --resubmit completes the sweep"
long=(--methods ppo,ppo_ewc --lambda 50 --seeds 1,2,3 --set experiment.timesteps_per_task=250000)
"$bin" -q train "$smoke" "${long[@]}" --out "$tmp/whole_long" >/dev/null &
reference=$!
submitted=$(CPUS=1 "$sweep" -n 3 -c train -o "$tmp/cancel" "$smoke" "${long[@]}" 2>&1)
check "a sweep of 3 shards is submitted" test $? -eq 0
read -r array merge < <(job_ids "$submitted")
for _ in $(seq 1 600); do
  compgen -G "$tmp/cancel/shard_2/.checkpoints.partial/*/after_T1.nc" >/dev/null && break
  sleep 0.1
done
check "shard 2 checkpointed its first task" compgen -G "$tmp/cancel/shard_2/.checkpoints.partial/*/after_T1.nc" >/dev/null
early=$("$sweep" --resubmit "$tmp/cancel" 2>&1)
check "--resubmit while the shards run is status 2" test $? -eq 2
check "... and says they are still running" grep -q "still queued or running" <<<"$early"
scancel "${array}_2" "${array}_3"
echo "  shards: $(wait_job "$array" 120)"
echo "  merge: $(wait_job "$merge" 60)"
check "shard 1 completed" test "$(squeue -h --states=all -j "${array}_1" -o %T)" = COMPLETED
check "shard 2 was cancelled" test "$(squeue -h --states=all -j "${array}_2" -o %T)" = CANCELLED
check "the merge job was cancelled, not left pending" test "$(job_states "$merge")" = CANCELLED
check "shard 2 saw SIGTERM and saved its checkpoints" grep -q "interrupted by SIGTERM" "$tmp/cancel/logs/shard_2.log"
resubmitted=$("$sweep" --resubmit "$tmp/cancel" -t 20 2>&1)
check "--resubmit succeeds" test $? -eq 0
check "--resubmit names the unfinished shards" grep -q "shard(s) 2 3 of 3 did not complete" <<<"$resubmitted"
read -r array2 merge2 < <(job_ids "$resubmitted")
check "only those shards are resubmitted" test "$(job_states "$array2" | wc -l)" -eq 2
check "resubmitted shards get the new -t" test "$(job_field "${array2}_2" TimeLimit)" = 00:20:00
echo "  $(wait_job "$merge2" 300)"
check "the new merge completed" test "$(job_states "$merge2")" = COMPLETED
check "shard 2 resumed from its checkpoints" grep -q "resuming, [1-9][0-9]* task(s) already done" "$tmp/cancel/logs/shard_2.log"
wait "$reference"
check "merged after resubmission = unsharded, byte for byte" same_results "$tmp/whole_long" "$tmp/cancel/merged"
again=$("$sweep" --resubmit "$tmp/cancel" 2>&1)
check "a complete sweep has nothing to resubmit" grep -q "nothing to resubmit" <<<"$again"

echo "# 4. input errors are caught before anything is submitted"
jobs_before=$(squeue --noheader --states=all --format=%i | wc -l)
too_many=$(CPUS=1 "$sweep" -n 5 -c train -o "$tmp/too_many" "$smoke" --methods ppo,ppo_ewc --lambda 50 2>&1)
check "-n above the run count is status 2" test $? -eq 2
check "... and says how many runs there are" grep -q "makes 4 run(s); use -n 4 or fewer" <<<"$too_many"
bad_flag=$("$sweep" -n 2 -o "$tmp/bad_flag" "$smoke" --lambda x 2>&1)
check "a flag otec-crl rejects is status 2" test $? -eq 2
check "... with otec-crl's message" grep -q -- "--lambda" <<<"$bad_flag"
"$sweep" -n 2 -o "$tmp/own_flag" "$smoke" --out elsewhere >/dev/null 2>&1
check "--out among the otec-crl flags is status 2" test $? -eq 2
backslash=$("$sweep" -n 2 -o "$tmp/back\\slash" "$smoke" 2>&1)
check "an output path with a backslash (Slurm ignores %a there) is status 2" test $? -eq 2
check "... and says why" grep -q "backslash" <<<"$backslash"
check "no job was submitted for them" test "$(squeue --noheader --states=all --format=%i | wc -l)" -eq "$jobs_before"
check "no output folder was made for them" test -z "$(ls -d "$tmp"/too_many "$tmp"/bad_flag "$tmp"/own_flag "$tmp"/back* 2>/dev/null)"
help=$("$sweep" -h)
check "-h is status 0" test $? -eq 0
check "-h explains the options, not the code" bash -c 'grep -q -- "--resubmit OUT" <<<"$1" && ! grep -q "set -euo" <<<"$1"' _ "$help"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
