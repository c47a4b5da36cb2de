#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Dead-end-heavy products for the exact DP: the sets its layers keep with the old pruning (a set
is dropped only when some remaining part is blocked along every candidate direction) and with the
exact one (a set is kept only when it can be completed, docs/feasibility.md), counted here by a
breadth-first walk over the feasible prefixes of each product, independently of asmplan; then
asmplan's own `solve --algo exact` on the same product (its DP states, status and time).

    bench/dead_ends.py [--asmplan build/asmplan] [--parts 25 30 35 40] [--seeds 1 2 3]

Products: `asmplan generate -n N --interference --interference-density 0.35 --keep-feasible`.
"""
import argparse
import json
import subprocess
import tempfile
import time
from pathlib import Path

DIRECTIONS = ["+x", "-x", "+y", "-y", "+z", "-z"]


def load(path):
    doc = json.loads(Path(path).read_text())
    n = len(doc["parts"])
    pred = [0] * n
    for i, row in enumerate(doc["precedence"]):
        for j, v in enumerate(row):
            if v:
                pred[i] |= 1 << j
    masks = []
    for part in doc["parts"]:
        dirs = part.get("directions") or DIRECTIONS
        masks.append([DIRECTIONS.index(d) for d in dirs])
    blockers = [[0] * n for _ in DIRECTIONS]
    for label, matrix in doc.get("interference", {}).items():
        d = DIRECTIONS.index(label)
        for i, row in enumerate(matrix):
            for j, v in enumerate(row):
                if v:
                    blockers[d][i] |= 1 << j
    return n, pred, masks, blockers


def free(i, assembled, masks, blockers):
    return any(not (blockers[d][i] & assembled) for d in masks[i])


def addable(i, assembled, pred, masks, blockers):
    return (pred[i] & ~assembled) == 0 and free(i, assembled, masks, blockers)


def completable(assembled, n, pred, masks, blockers):
    """Greedy disassembly of the whole product down to `assembled`."""
    succ = [0] * n
    for q in range(n):
        for p in range(n):
            if pred[q] >> p & 1:
                succ[p] |= 1 << q
    in_place = (1 << n) - 1
    left = in_place & ~assembled
    while left:
        progress = False
        for p in range(n):
            if not (left >> p & 1) or succ[p] & in_place:
                continue
            others = in_place & ~(1 << p)
            if free(p, others, masks, blockers):
                in_place, left, progress = others, left & ~(1 << p), True
        if not progress:
            return False
    return True


def sets_kept(n, pred, masks, blockers, exact):
    layer, total = {0}, 0
    for _ in range(n):
        nxt = set()
        for s in layer:
            for p in range(n):
                if s >> p & 1 or not addable(p, s, pred, masks, blockers):
                    continue
                t = s | 1 << p
                if t in nxt:
                    continue
                if exact:
                    ok = completable(t, n, pred, masks, blockers)
                else:
                    ok = all(free(r, t, masks, blockers) for r in range(n) if not t >> r & 1)
                if ok:
                    nxt.add(t)
        total += len(nxt)
        layer = nxt
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--asmplan", default="build/asmplan")
    ap.add_argument("--parts", type=int, nargs="+", default=[25, 30, 35, 40])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    args = ap.parse_args()
    print("| parts | seed | sets kept, old pruning | sets kept, exact pruning | asmplan DP states | status | time |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        for n in args.parts:
            for seed in args.seeds:
                path = Path(work) / f"dead_ends_{n}_{seed}.json"
                subprocess.run([args.asmplan, "generate", "-n", str(n), "--interference", "--interference-density", "0.35",
                                "--keep-feasible", "--seed", str(seed), "--out", str(path)], check=True, capture_output=True)
                model = load(path)
                old = sets_kept(*model, exact=False)
                new = sets_kept(*model, exact=True)
                start = time.perf_counter()
                out = subprocess.run([args.asmplan, "solve", str(path), "--algo", "exact", "--json"], capture_output=True,
                                     text=True, check=True).stdout
                seconds = time.perf_counter() - start
                j = json.loads(out)
                print(f"| {n} | {seed} | {old} | {new} | {j['exact']['states']} | {j['status']} | {seconds:.2f} s |")


if __name__ == "__main__":
    main()
