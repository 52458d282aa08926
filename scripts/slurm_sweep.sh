#!/usr/bin/env bash
# Runs a train or ablate sweep as a Slurm job array: array task K runs shard K/N of the run
# matrix, then a merge job (afterok on the whole array) combines the shards into OUT/merged,
# byte-identical to one unsharded run.
#
#   scripts/slurm_sweep.sh [-n SHARDS] [-c train|ablate] [-o OUT] [-p PARTITION] CONFIG [otec-crl flags...]
#   scripts/slurm_sweep.sh -n 8 -o results/sweep configs/paper.yaml --lambda 0,500,1000,2000,5000,10000 --seeds 42-61
#
# Each array task gets CPUS (default 2) cores and runs that many runs at a time. The binary is
# this checkout's build/otec-crl (OTEC_CRL=path for another) on a shared file system;
# SBATCH=... replaces the sbatch command.
set -euo pipefail
repo=$(realpath "$(dirname "$0")/..")

usage() {
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
shards=4 command=ablate out="" partition=""
while getopts "n:c:o:p:h" opt; do
  case "$opt" in
    n) shards=$OPTARG ;;
    c) command=$OPTARG ;;
    o) out=$OPTARG ;;
    p) partition=$OPTARG ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || usage
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "slurm_sweep.sh: -n $shards: expected a number of shards >= 1" >&2; exit 2; }
[[ "$command" == train || "$command" == ablate ]] || { echo "slurm_sweep.sh: -c $command: expected train or ablate" >&2; exit 2; }
[ -f "$1" ] || { echo "slurm_sweep.sh: $1: no such config file" >&2; exit 2; }
config=$(realpath "$1")
shift
out=$(realpath -m "${out:-$repo/results/$(basename "$config" .yaml)_${command}_sweep}")
bin=$(realpath -m "${OTEC_CRL:-$repo/build/otec-crl}")
[ -x "$bin" ] || { echo "slurm_sweep.sh: $bin missing; run scripts/setup.sh first" >&2; exit 2; }
sbatch=${SBATCH:-sbatch}
cpus=${CPUS:-2}
extra=$(printf '%q ' "$@")
part=()
[ -z "$partition" ] || part=(--partition "$partition")
mkdir -p "$out/logs"

array=$($sbatch --parsable "${part[@]}" --array="1-$shards" --cpus-per-task="$cpus" --job-name="otec-$command" \
  --output="$out/logs/shard_%a.log" \
  --wrap "$(printf '%q' "$bin") -q $command $(printf '%q' "$config") $extra --shard \$SLURM_ARRAY_TASK_ID/$shards --threads $cpus --force --out $(printf '%q' "$out")/shard_\$SLURM_ARRAY_TASK_ID")
array=${array%%;*}
dirs=""
for k in $(seq 1 "$shards"); do dirs+="$(printf '%q' "$out/shard_$k") "; done
merge=$($sbatch --parsable "${part[@]}" --dependency="afterok:$array" --job-name="otec-merge" \
  --output="$out/logs/merge.log" --wrap "$(printf '%q' "$bin") merge --force $(printf '%q' "$out/merged") $dirs")
echo "submitted array job $array ($shards shards of $command) and merge job ${merge%%;*}; results in $out/merged"
