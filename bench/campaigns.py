#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Throughput of a 1,000-run campaign (docs/campaigns.md, docs/benchmarks.md): locally on
threads, through GNU parallel, and as Slurm job arrays with several runs per array task, on the
same cores. Short runs (the punching machine, 2,000 evaluations) so that what is measured is
the overhead per run: claiming, writing the result, starting a process, scheduling a task.

    python3 bench/campaigns.py build/asmplan [--runs-per-task 10,100] [--threads 2]

The Slurm rows need SLURM_CONF (a cluster, e.g. scripts/slurm-cluster.sh start DIR); without it
they are left out, saying so.
"""
import argparse
import json
import os
import shutil
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PRODUCT = os.path.join(HERE, "..", "data", "products", "punching_machine.json")


def manifest(folder, name):
    path = os.path.join(folder, name + ".json")
    # 4 algorithms x 250 seeds = 1,000 runs, plus the exact run.
    with open(path, "w") as f:
        json.dump({"name": name, "products": [PRODUCT], "algorithms": ["cs", "ihs", "ga", "sa"], "runs": 250, "seed": 1,
                   "max_evaluations": 2000}, f)
    return path


def run(*args):
    subprocess.run(args, check=True, capture_output=True, text=True)


def wait_done(asmplan, campaign, total, seconds=3600):
    deadline = time.time() + seconds
    while time.time() < deadline:
        status = json.loads(subprocess.run([asmplan, "campaign", "status", campaign, "--json"], check=True,
                                           capture_output=True, text=True).stdout)
        if status["done"] == total:
            return
        time.sleep(0.2)
    raise SystemExit(f"{campaign}: not done after {seconds} s")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("asmplan")
    parser.add_argument("--runs-per-task", default="10,100")
    parser.add_argument("--threads", type=int, default=2)
    a = parser.parse_args()
    work = tempfile.mkdtemp(prefix="asmplan-campaign-bench-")
    rows = []
    try:
        start = time.time()
        run(a.asmplan, "compare", PRODUCT, "--algos", "cs,ihs,ga,sa", "--runs", "250", "--max-evaluations", "2000",
            "--threads", str(a.threads), "--json")
        compare_seconds = time.time() - start
        rows.append(("compare (in memory, the reference)", compare_seconds))
        m = manifest(work, "local")
        start = time.time()
        run(a.asmplan, "campaign", "run", m, "--threads", str(a.threads), "--quiet")
        rows.append((f"campaign run, {a.threads} threads", time.time() - start))
        if shutil.which("parallel"):
            m = manifest(work, "parallel")
            start = time.time()
            run(a.asmplan, "campaign", "run", m, "--executor", "parallel", "--jobs", str(a.threads))
            rows.append((f"campaign run --executor parallel, {a.threads} jobs", time.time() - start))
        if os.environ.get("SLURM_CONF"):
            for per_task in [int(k) for k in a.runs_per_task.split(",")]:
                m = manifest(work, f"slurm{per_task}")
                start = time.time()
                run(a.asmplan, "campaign", "submit", m, "--slurm", "--runs-per-task", str(per_task))
                wait_done(a.asmplan, os.path.join(work, f"slurm{per_task}.campaign"), 1001)
                rows.append((f"Slurm job array, {per_task} runs per task", time.time() - start))
        else:
            print("SLURM_CONF is not set: no Slurm rows")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"| 1,001 runs ({a.threads} cores) | seconds | runs per second | overhead per run over compare (ms) |")
    print("|---|---|---|---|")
    for name, seconds in rows:
        print(f"| {name} | {seconds:.2f} | {1001 / seconds:.0f} | {1000 * (seconds - compare_seconds) / 1001:.1f} |")


if __name__ == "__main__":
    main()
