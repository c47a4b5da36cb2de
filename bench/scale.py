#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The scale benchmark of docs/benchmarks.md, two tables:

1. random products of 50 ... 2000 parts (`asmplan generate`: about 3 predecessors and 2
   collisions per direction per part, a hidden feasible order): for every algorithm, the
   evaluations per second and the direction + tool changes of its sequence after 1 s and 10 s;
2. the largest product each exact solver proves within 10 s, per precedence density.

    python3 bench/scale.py --asmplan build/asmplan --work /tmp/scale [--table 1|2]
"""
import argparse
import json
import pathlib
import subprocess

SIZES = [50, 100, 200, 500, 1000, 2000]
ALGORITHMS = ["bnb", "ga", "sa", "gsa", "cs", "ics", "aco", "aco-shell", "pso", "ihs", "random", "ils"]


def run(cmd):
    done = subprocess.run(cmd, capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def generate(asmplan, work, n, density, interference, seed=11):
    path = work / f"p{n}_{density:g}_{int(interference)}.json"
    if not path.exists():
        cmd = [asmplan, "generate", "--parts", str(n), "--precedence-density", f"{density:g}",
               "--stability-density", f"{min(1.0, 4.0 / n):g}", "--seed", str(seed), "--out", str(path)]
        if interference:
            cmd += ["--interference", "--interference-density", f"{min(1.0, 2.0 / n):g}", "--keep-feasible"]
        code, _, err = run(cmd)
        if code:
            raise SystemExit(err)
    return path


def solve(asmplan, path, algo, seconds, seed=1):
    code, out, err = run([asmplan, "solve", str(path), "--algo", algo, "--objective", "lakshman",
                          "--time-limit", str(seconds), "--seed", str(seed), "--json"])
    if code not in (0, 1) or not out.strip():
        return None, err.strip().splitlines()[-1] if err.strip() else f"exit {code}"
    return json.loads(out), ""


def table_heuristics(asmplan, work):
    print("| parts | algorithm | evaluations/s (1 s) | changes after 1 s | changes after 10 s | seconds used (10 s) |")
    print("|---|---|---|---|---|---|")
    for n in SIZES:
        path = generate(asmplan, work, n, 3.0 / n, True)
        for algo in ALGORITHMS:
            cells = []
            one, err = solve(asmplan, path, algo, 1)
            ten, err10 = solve(asmplan, path, algo, 10)
            if one is None or ten is None:
                print(f"| {n} | {algo} | {err or err10} | | | |", flush=True)
                continue
            m1, m10 = one["metrics"], ten["metrics"]
            rate = one["evaluations"] / max(one["seconds"], 1e-9)
            c1 = m1["direction_changes"] + m1["tool_changes"]
            c10 = m10["direction_changes"] + m10["tool_changes"]
            print(f"| {n} | {algo} | {rate:,.0f} | {c1} | {c10} | {ten['seconds']:.2f} |", flush=True)


def table_exact(asmplan, work):
    print("| precedence density | exact (DP): largest proven in 10 s | bnb: largest proven in 10 s |")
    print("|---|---|---|")
    for density in [0.05, 0.1, 0.2, 0.4]:
        row = []
        for algo in ["exact", "bnb"]:
            proven, n = 0, 8
            while n <= 64:
                path = generate(asmplan, work, n, density, False)
                result, _ = solve(asmplan, path, algo, 10)
                if result is None or result["status"] != "optimal":
                    break
                proven = n
                n += 2
            row.append(str(proven))
        print(f"| {density:g} | {row[0]} | {row[1]} |", flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--asmplan", default="build/asmplan")
    ap.add_argument("--work", default="/tmp/asmplan-scale")
    ap.add_argument("--table", default="1,2")
    args = ap.parse_args()
    work = pathlib.Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    if "1" in args.table.split(","):
        table_heuristics(args.asmplan, work)
    if "2" in args.table.split(","):
        table_exact(args.asmplan, work)


if __name__ == "__main__":
    main()
