#!/usr/bin/env bash
# The sweep that chose each method's default strength (docs/methods.md): `ablate --method M` over a
# λ grid on configs/paper.yaml with seeds 100-109 (never the reporting seeds 42-46), scored by
# average performance A = mean over tasks of the normalized final reward
# s = (R − R_random) / (R_oracle − R_random) after the last task. Writes
# results/strengths/<method>/ (the ablate outputs but checkpoints), strengths.csv (method, lambda, A mean, std,
# n, best) and strengths.md (the table of docs/methods.md).
#   scripts/sweep_strengths.sh [METHOD...]     default: every method with a strength
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
out=results/strengths
seeds=100-109
# Decades around each method's scale, widened at an edge where the best value sat on it.
declare -A grid=(
  [ppo_ewc]=1,3,10,30,100,300,1000,5000,10000,100000
  [ppo_online_ewc]=1,3,10,30,100,300,1000,5000,10000,100000
  [ppo_l2]=0.01,0.1,1,10,100
  [ppo_l2_init]=0.00001,0.0001,0.001,0.01,0.1,1,10
  [ppo_mas]=0.1,1,10,100,1000
  [ppo_si]=0.1,1,10,100,1000
  [ppo_bc]=0.001,0.01,0.1,1,10,100,1000
)
methods=("$@")
[ ${#methods[@]} -gt 0 ] || methods=(ppo_ewc ppo_online_ewc ppo_l2 ppo_l2_init ppo_mas ppo_si ppo_bc)
start=$(date +%s)
mkdir -p "$out"
for m in "${methods[@]}"; do
  [ -n "${grid[$m]:-}" ] || { echo "sweep_strengths.sh: no λ grid for '$m' (have: ${!grid[*]})" >&2; exit 2; }
  echo "== $m: λ in ${grid[$m]}, seeds $seeds"
  build/otec-crl -q ablate configs/paper.yaml --method "$m" --lambda "0,${grid[$m]}" --seeds "$seeds" \
    --out "$out/$m" --force >/dev/null
  rm -rf "${out:?}/$m/checkpoints"  # about 0.7 GB a method; A is in continual_metrics.csv
done
/usr/bin/python3 - "$out" <<'PY'
import csv, math, os, statistics, sys
out = sys.argv[1]
rows = []
for method in sorted(os.listdir(out)):
    path = os.path.join(out, method, "continual_metrics.csv")
    if not os.path.isfile(path):
        continue
    # One row per (λ, seed), A as otec-crl computed it.
    by_lambda = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            by_lambda.setdefault(float(r["lambda"]), []).append(float(r["A"]))
    best = max((lam for lam in by_lambda if lam > 0), key=lambda lam: statistics.mean(by_lambda[lam]))
    for lam in sorted(by_lambda):
        values = by_lambda[lam]
        rows.append({"method": method, "lambda": f"{lam:g}", "A_mean": statistics.mean(values),
                     "A_std": statistics.stdev(values) if len(values) > 1 else math.nan,
                     "n": len(values), "best": int(lam == best)})
with open(os.path.join(out, "strengths.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=["method", "lambda", "A_mean", "A_std", "n", "best"])
    w.writeheader()
    w.writerows(rows)
lines = ["| method | " + " | ".join(["λ", "A (mean ± std, n = 10)"]) + " |", "|---|---|---|"]
for r in rows:
    mark = " **← best A**" if r["best"] else (" (= PPO)" if r["lambda"] == "0" else "")
    lines.append(f"| {r['method']} | {r['lambda']} | {r['A_mean']:.4f} ± {r['A_std']:.4f}{mark} |")
with open(os.path.join(out, "strengths.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
# The machine of the runs, beside the summary (each setting's folder has its own).
machine=$(find "$out" -mindepth 2 -name machine.yaml | sort | head -1)
[ -z "$machine" ] || cp "$machine" "$out/machine.yaml"
echo "swept in $(($(date +%s) - start)) s; results in $out/strengths.csv and strengths.md"
