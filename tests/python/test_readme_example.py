"""The Python example of docs/python.md, run as printed on checkpoints of configs/paper.yaml's
seed 42 (argv[1]: their directory), must print the line the document says, equal to eval's number in
the committed results/paper/rewards.csv."""

import csv
import os
import re
import subprocess
import sys
import tempfile

SOURCE = os.environ["OTEC_SOURCE_DIR"]


def main(checkpoints):
    readme = open(os.path.join(SOURCE, "docs", "python.md"), encoding="utf-8").read()
    block = re.search(r"<!-- python-example -->\n```python\n(.*?)```", readme, re.S)
    claim = re.search(r"It prints `(T2 average reward [^`]+)`", readme)
    assert block and claim, "docs/python.md: the python-example block or its 'It prints' line is missing"
    with tempfile.TemporaryDirectory() as cwd:
        os.symlink(os.path.join(SOURCE, "configs"), os.path.join(cwd, "configs"))
        os.makedirs(os.path.join(cwd, "results", "paper"))
        os.symlink(os.path.abspath(checkpoints), os.path.join(cwd, "results", "paper", "checkpoints"))
        run = subprocess.run([sys.executable, "-c", block.group(1)], cwd=cwd, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    printed = run.stdout.strip()
    rewards = os.path.join(SOURCE, "results", "paper", "rewards.csv")
    if os.environ.get("OTEC_REFERENCE_BUILD", "1") == "1":
        assert printed == claim.group(1), f"the example printed {printed!r}, the document says {claim.group(1)!r}"
    else:
        # Another build trains other last digits: the example must print what eval gives for
        # these checkpoints (the run's own rewards.csv), in the document's form.
        print("not the reference build, so not the document's number:", os.environ.get("OTEC_NOT_REFERENCE_BECAUSE"))
        assert printed.split()[:3] == claim.group(1).split()[:3], (printed, claim.group(1))
        rewards = os.path.join(os.path.dirname(os.path.abspath(checkpoints)), "rewards.csv")
    with open(rewards, newline="") as f:
        row = next(r for r in csv.DictReader(f) if (r["method"], r["lambda"], r["seed"], r["trained_through"],
                                                    r["task"]) == ("ppo_ewc", "5000", "42", "T4", "T2"))
    mean = float(printed.split()[3])
    assert abs(mean - float(row["avg_reward"])) <= 5e-7, (mean, row["avg_reward"])  # printed to 6 decimals
    print(f"docs/python.md example: {printed} (eval: {row['avg_reward']})")


if __name__ == "__main__":
    main(sys.argv[1])
