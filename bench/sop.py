#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The TSPLIB SOP benchmark of docs/benchmarks.md: runs `asmplan solve` on every instance of a
folder, several seeds, and prints a Markdown table of the median TSPLIB path cost, its gap to
the best known value, the status and the time.

    python3 bench/sop.py --asmplan build/asmplan --dir SOP_DIR --algo ils --seconds 10 --runs 3
    python3 bench/sop.py --dir SOP_DIR --algo bnb --threads 2 --only p43.4,rbg109a --seconds 600 --runs 1

SOP_DIR holds NAME.sop files; the best known values are read from a README.md table in it
(| instance | nodes | best known | status |) when there is one.
"""
import argparse
import json
import pathlib
import re
import statistics
import subprocess
import time


def best_known(folder):
    values = {}
    readme = folder / "README.md"
    if readme.exists():
        for line in readme.read_text().splitlines():
            m = re.match(r"\|\s*([\w.]+)\s*\|\s*(\d+)\s*\|\s*(\d+)\s*\|\s*(\w+)", line)
            if m:
                values[m.group(1)] = (int(m.group(3)), m.group(4))
    return values


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--asmplan", default="build/asmplan")
    ap.add_argument("--dir", required=True)
    ap.add_argument("--algo", default="ils")
    ap.add_argument("--seconds", type=float, default=10)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--only", default="", help="comma-separated instance names")
    ap.add_argument("--threads", type=int, default=1, help="threads per run (bnb uses them)")
    ap.add_argument("--param", action="append", default=[], help="key=value for the algorithm (repeatable)")
    args = ap.parse_args()
    folder = pathlib.Path(args.dir)
    known = best_known(folder)
    names = [p.stem for p in sorted(folder.glob("*.sop"))]
    if args.only:
        names = [n for n in names if n in args.only.split(",")]
    threads = f", {args.threads} threads" if args.threads > 1 else ""
    print(f"| instance | best known | {args.algo} {args.seconds:g} s{threads}: median (runs) | gap | status | seconds (median) | lower bound |")
    print("|---|---|---|---|---|---|---|")
    for name in names:
        costs, statuses, seconds, bounds = [], [], [], []
        error = ""
        for seed in range(1, args.runs + 1):
            cmd = [args.asmplan, "solve", str(folder / f"{name}.sop"), "--algo", args.algo,
                   "--time-limit", str(args.seconds), "--seed", str(seed), "--threads", str(args.threads), "--json"]
            for kv in args.param:
                cmd += ["--param", kv]
            started = time.monotonic()
            done = subprocess.run(cmd, capture_output=True, text=True)
            wall = time.monotonic() - started
            if done.returncode not in (0, 1) or not done.stdout.strip():
                error = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit {done.returncode}"
                break
            result = json.loads(done.stdout)
            costs.append(result["tsplib_cost"])
            statuses.append(result["status"])
            seconds.append(result.get("seconds", wall))
            if "exact" in result:
                bounds.append(result["exact"]["lower_bound"])
        best = known.get(name, (None, ""))[0]
        if error:
            print(f"| {name} | {best} | {error} | | | | |")
            continue
        median = statistics.median(costs)
        gap = f"{100 * (median - best) / best:.2f} %" if best else ""
        print(f"| {name} | {best} | {median:g} ({'/'.join(f'{c:g}' for c in costs)}) | {gap} | "
              f"{'/'.join(sorted(set(statuses)))} | {statistics.median(seconds):.3f} | "
              f"{'/'.join(f'{b:g}' for b in bounds)} |", flush=True)


if __name__ == "__main__":
    main()
