#!/usr/bin/env bash
# Stands in for Slurm's sbatch in tests of scripts/slurm_sweep.sh: runs the --wrap command at
# once (each index of --array=1-N in turn, with SLURM_ARRAY_TASK_ID and SLURM_CPUS_PER_TASK
# set) and prints a job id as `sbatch --parsable` does. Fails like sbatch if a task fails.
set -euo pipefail
array="" wrap="" cpus=1
while [ $# -gt 0 ]; do
  case "$1" in
    --array=*) array=${1#--array=} ;;
    --cpus-per-task=*) cpus=${1#--cpus-per-task=} ;;
    --wrap) wrap=$2; shift ;;
    *) ;;
  esac
  shift
done
[ -n "$wrap" ] || { echo "fake sbatch: no --wrap" >&2; exit 1; }
if [ -n "$array" ]; then
  for k in $(seq "${array%-*}" "${array#*-}"); do
    SLURM_ARRAY_TASK_ID=$k SLURM_CPUS_PER_TASK=$cpus bash -c "$wrap" >&2
  done
else
  bash -c "$wrap" >&2
fi
echo "$RANDOM"
