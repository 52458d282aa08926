#!/usr/bin/env bash
# Stands in for Slurm's sbatch in the quick test of scripts/slurm_sweep.sh (the real-Slurm
# test is tests/slurm/test_slurm_sweep.sh): runs the job script at once, by its #! line, in
# the current folder, for each index of --array (1-N or a,b,c) with SLURM_ARRAY_TASK_ID and
# SLURM_CPUS_PER_TASK set, appending to --output (%a and %% expanded), and prints a job id as
# `sbatch --parsable` does. Fails like sbatch if a task fails. Every call is logged to
# $FAKE_SBATCH_LOG when that is set.
set -euo pipefail
array="" cpus=1 output=slurm-%a.out
# An --output pattern with %a the array index and %% a literal %.
expand() {
  local pattern=$1 name=""
  while [ -n "$pattern" ]; do
    case "$pattern" in
      %%*) name+=%; pattern=${pattern:2} ;;
      %a*) name+=$2; pattern=${pattern:2} ;;
      *) name+=${pattern:0:1}; pattern=${pattern:1} ;;
    esac
  done
  printf '%s' "$name"
}
[ -z "${FAKE_SBATCH_LOG:-}" ] || printf '%s\n' "$*" >>"$FAKE_SBATCH_LOG"
while [ $# -gt 0 ]; do
  case "$1" in
    --array=*) array=${1#--array=} ;;
    --cpus-per-task=*) cpus=${1#--cpus-per-task=} ;;
    --output=*) output=${1#--output=} ;;
    --wrap*) echo "fake sbatch: --wrap is not used by slurm_sweep.sh" >&2; exit 1 ;;
    -*) ;;
    *) break ;;
  esac
  shift
done
[ $# -ge 1 ] || { echo "fake sbatch: no job script" >&2; exit 1; }
script=$1
shift
if [ -n "$array" ]; then
  tasks=$array
  [[ "$array" != *-* ]] || tasks=$(seq -s, "${array%-*}" "${array#*-}")
  for k in ${tasks//,/ }; do
    SLURM_ARRAY_TASK_ID=$k SLURM_CPUS_PER_TASK=$cpus "$script" "$@" >>"$(expand "$output" "$k")" 2>&1
  done
else
  "$script" "$@" >>"$(expand "$output" "")" 2>&1
fi
echo "$RANDOM"
