#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""When turning segments around pays: `ils` under travel alone with and without turned segments
(`turn_asymmetry` 1 and -1) on random 1,000-node SOP files whose costs go from symmetric to
independent in each direction, each run its own seed and time limit. docs/sop.md has the table.

    python3 bench/turns.py --asmplan build/asmplan --work /tmp/turns [--seconds 10] [--seeds 1]

The files: costs 1-1000, symmetric, then each entry scaled by an independent random factor
1 +- p (p = 0, 0.3, 0.6, 0.9), and one with every entry drawn on its own; 400 random
precedences consistent with a hidden order, node 1 first and node 1000 last. The asymmetry
printed is that of solvers/sop_exchange.hpp (TravelExchange::asymmetry).
"""
import argparse
import json
import pathlib
import random
import subprocess

NODES = 1000


def write_instance(path, spread, independent, seed=7):
    rnd = random.Random(seed)
    n = NODES
    cost = [[0] * n for _ in range(n)]
    for i in range(n):
        for j in range(n):
            if i != j and (independent or j > i):
                cost[i][j] = rnd.randint(1, 1000)
    if not independent:
        for i in range(n):
            for j in range(i):
                cost[i][j] = cost[j][i]
        noise = random.Random(seed + 1)
        for i in range(n):
            for j in range(n):
                if i != j:
                    cost[i][j] = max(1, round(cost[i][j] * (1 + noise.uniform(-spread, spread))))
    order = list(range(1, n - 1))
    rnd.shuffle(order)
    for _ in range(400):
        a, b = sorted(rnd.sample(range(len(order)), 2))
        cost[order[b]][order[a]] = -1  # order[a] comes before order[b]
    for j in range(1, n):
        cost[j][0] = -1
    for i in range(n - 1):
        cost[n - 1][i] = -1
    cost[0][n - 1] = 1000000
    path.write_text("\n".join(" ".join(map(str, row)) for row in cost) + "\n")
    return cost


def asymmetry(cost):
    n = len(cost)
    difference = total = 0
    for i in range(n):
        for j in range(i + 1, n):
            a, b = cost[i][j], cost[j][i]
            if a < 0 or b < 0:
                continue  # ordered by precedence
            if a >= 1000000 or b >= 1000000:
                continue
            difference += abs(a - b)
            total += a + b
    return difference / total


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--asmplan", default="build/asmplan")
    ap.add_argument("--work", default="/tmp/turns")
    ap.add_argument("--seconds", type=float, default=10)
    ap.add_argument("--seeds", type=int, default=1)
    args = ap.parse_args()
    work = pathlib.Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    print("| costs | asymmetry | without turns | with turns | change |")
    print("|---|---|---|---|---|")
    cases = [("symmetric", 0.0, False), ("symmetric x (1 +- 0.3)", 0.3, False),
             ("symmetric x (1 +- 0.6)", 0.6, False), ("symmetric x (1 +- 0.9)", 0.9, False),
             ("independent", 0.0, True)]
    for label, spread, independent in cases:
        path = work / f"turns_{spread:g}_{int(independent)}.sop"
        cost = write_instance(path, spread, independent)
        results = {}
        for setting in ("-1", "1"):
            values = []
            for seed in range(1, args.seeds + 1):
                out = subprocess.run([args.asmplan, "solve", str(path), "--algo", "ils", "--time-limit",
                                      f"{args.seconds:g}", "--seed", str(seed), "-p", f"turn_asymmetry={setting}",
                                      "--json"], capture_output=True, text=True, check=True).stdout
                values.append(json.loads(out)["tsplib_cost"])
            results[setting] = sorted(values)[len(values) // 2]
        change = (results["1"] - results["-1"]) / results["-1"] * 100
        print(f"| {label} | {asymmetry(cost):.2f} | {results['-1']} | {results['1']} | {change:+.1f} % |")


if __name__ == "__main__":
    main()
