#!/usr/bin/env python3
"""The summary of the plant life's PPO sweep (scripts/sweep_life_ppo.sh): OUT/sweep.csv and
OUT/sweep.md from each setting's folder in OUT (its life_annual.csv and life_scores.csv).

Per setting, over the seeds: PPO's annual net MWh on the evaluation year (the criterion), its
cleanings a year (mean, least, most) and availability; the net MWh of each season's evaluation
right after training on it in the last cycle, summed over the seasons; and beside them the same
seeds' best classical controller (esc_schedule) and hindsight bound.

  scripts/summarize_life_sweep.py OUT
"""
import csv
import os
import re
import statistics
import sys


def mean_sd(values):
    return statistics.mean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def summarize(out):
    rows = []
    for name in sorted(os.listdir(out)):
        annual_path = os.path.join(out, name, "life_annual.csv")
        if not os.path.isfile(annual_path):
            continue
        action, gamma, log_std, n_steps, hidden, steps = re.fullmatch(
            r"(\w+?)_g([\d.]+)_ls([-\d.]+)_n(\d+)(?:_h([\dx]+))?(?:_t(\d+))?", name).groups()
        annual = {}  # method -> rows
        for r in csv.DictReader(open(annual_path)):
            annual.setdefault(r["method"], []).append(r)
        ppo = annual["ppo"]
        net = [float(r["net_mwh"]) for r in ppo]
        cleanings = [float(r["cleanings"]) for r in ppo]
        scores = list(csv.DictReader(open(os.path.join(out, name, "life_scores.csv"))))
        last_cycle = max(int(r["position"]) for r in scores) - 3
        own = {}
        for r in scores:
            if r["method"] == "ppo" and int(r["position"]) >= last_cycle and r["trained"] == r["task"]:
                own[r["seed"]] = own.get(r["seed"], 0.0) + float(r["net_mwh"])
        m, s = mean_sd(net)
        om, osd = mean_sd(list(own.values()))
        esc = mean_sd([float(r["net_mwh"]) for r in annual["esc_schedule"]])
        bound = mean_sd([float(r["net_mwh"]) for r in annual["hindsight"]])
        rows.append({
            "setting": name, "cleaning_action": action, "gamma": gamma, "log_std_init": log_std,
            "n_steps": n_steps, "hidden": hidden or "64x64", "steps_per_task": steps or "125000", "n": len(net), "annual_mwh_mean": m, "annual_mwh_sd": s,
            "cleanings_mean": statistics.mean(cleanings), "cleanings_min": min(cleanings),
            "cleanings_max": max(cleanings),
            "availability_mean": statistics.mean(float(r["availability"]) for r in ppo),
            "own_seasons_mwh_mean": om, "own_seasons_mwh_sd": osd,
            "esc_schedule_mwh_mean": esc[0], "esc_schedule_mwh_sd": esc[1],
            "hindsight_mwh_mean": bound[0], "hindsight_mwh_sd": bound[1],
        })
    if not rows:
        sys.exit(f"summarize_life_sweep.py: no setting folders in {out}")
    with open(os.path.join(out, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=rows[0].keys())
        w.writeheader()
        w.writerows(rows)
    lines = [
        "| cleaning action | γ | log σ₀ | n_steps | hidden | steps/task | PPO annual MWh | cleanings/yr (min–max) | availability "
        "| own seasons MWh | PI+ESC+schedule MWh | hindsight MWh |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['cleaning_action']} | {r['gamma']} | {r['log_std_init']} | {r['n_steps']} | {r['hidden']} "
            f"| {r['steps_per_task']} "
            f"| {r['annual_mwh_mean']:.1f} ± {r['annual_mwh_sd']:.1f} "
            f"| {r['cleanings_mean']:.1f} ({r['cleanings_min']:.0f}–{r['cleanings_max']:.0f}) "
            f"| {100 * r['availability_mean']:.1f} % | {r['own_seasons_mwh_mean']:.1f} ± {r['own_seasons_mwh_sd']:.1f} "
            f"| {r['esc_schedule_mwh_mean']:.1f} ± {r['esc_schedule_mwh_sd']:.1f} "
            f"| {r['hindsight_mwh_mean']:.1f} ± {r['hindsight_mwh_sd']:.1f} |")
    with open(os.path.join(out, "sweep.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: summarize_life_sweep.py OUT")
    summarize(sys.argv[1])
