#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Independent check of the rocker-arm figures asserted in tests/constraints/rocker_arm_test.cpp.

A separate transcription of Song et al. 2014 equation 2 (and the two precedence rules asmplan adds:
the foundation first, a radial part before every axial part it interferes with) as an
exhaustive memoised search over (assembled set, last part, open sides of the current run).
It reads data/products/rocker_arm.json and shares no code with asmplan. Not run by CI (Python
is not a build dependency); run it by hand:  python3 tests/support/rocker_arm_check.py
It takes about half a minute in all.
"""
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
doc = json.load(open(os.path.join(HERE, "..", "..", "data", "products", "rocker_arm.json")))
N = len(doc["parts"])
CELL = re.compile(r"^([01])\s*(-?[12])\s*(-?[01])$")
a = [[int(CELL.match(c).group(1)) for c in row] for row in doc["shell"]["relation_matrix"]]
code = doc["shell"]["component_codes"]
F = doc["shell"]["foundation"] - 1
group = {}
radial = set()
for k, sub in enumerate(doc["subassemblies"]):
    for p in sub["parts"]:
        group[p - 1] = k
        if sub["kind"] == "radial":
            radial.add(p - 1)
members = {}
for p, k in group.items():
    members.setdefault(k, set()).add(p)


def same(p, e):
    return p == e or (p in group and group.get(p) == group.get(e))


PLUS, MINUS = 1, 2  # open sides
closes = {}  # (e, side) -> set of parts whose presence closes that side of e
need = {e: set() for e in range(N)}
for e in range(N):
    plus, minus = set(), set()
    if e != F:
        need[e].add(F)
        for p in range(N):
            if same(p, e):
                continue
            if e not in radial:
                if a[e][p]:
                    plus.add(p)  # -a_y > 0: the part must come from -Y
                if a[p][e]:
                    minus.add(p)  # +a_y > 0: the part must come from +Y
                if p in radial and (a[e][p] or a[p][e]):
                    need[e].add(p)
            elif p in radial:
                if a[e][p]:
                    plus.add(p)
                    minus.add(p)
                if a[p][e] and code[p] < code[e]:
                    minus.add(p)
    closes[e, PLUS], closes[e, MINUS] = plus, minus

sys.setrecursionlimit(100000)


def solve(w1, w2):
    memo = {}
    full = (1 << N) - 1

    def go(done, last, run):
        key = (done, last, run)
        if key in memo:
            return memo[key]
        if done == full:
            return (0, 1)
        best, count = None, 0
        for e in range(N):
            if done >> e & 1:
                continue
            if any(not (done >> p & 1) for p in need[e]):
                continue
            sides = 0
            for side in (PLUS, MINUS):
                if not any(done >> p & 1 for p in closes[e, side]):
                    sides |= side
            if not sides:
                continue
            both = run & sides
            d, nrun = (0, both) if both else (1, sides)
            g = 0
            k = group.get(last)
            if k is not None and any(not (done >> p & 1) for p in members[k]) and e not in members[k]:
                g = 1
            sub = go(done | 1 << e, e, nrun)
            if sub[0] is None:
                continue
            c = w1 * d + w2 * g + sub[0]
            if best is None or c < best:
                best, count = c, sub[1]
            elif c == best:
                count += sub[1]
        memo[key] = (best, count)
        return memo[key]

    return go(1 << F, F, PLUS | MINUS)


for w1, w2, label in ((1, 1, "D + G"), (1, 0, "D"), (0, 1, "G"), (0, 0, "feasible")):
    best, count = solve(w1, w2)
    print(f"min {label}: {best}, sequences reaching it: {count}")
