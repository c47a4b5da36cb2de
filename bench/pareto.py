#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Pareto fronts: the exact front's size and time on the bundled products and on generated
products of 25-40 parts, and NSGA-II's hypervolume over seeded runs, against the exact front
where it is known (`asmplan compare --pareto`), and on 200-part products where it is not.

    bench/pareto.py [--asmplan build/asmplan] [--runs 10] [--seconds 2] [--criteria direction,tool,stability]

Generated products: `asmplan generate -n N --tools 6 --seed S` (with --interference
--keep-feasible for the 25-40 part ones).
"""
import argparse
import json
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run(asmplan, *args):
    done = subprocess.run([asmplan, *args], capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"asmplan {' '.join(args)}: exit {done.returncode}\n{done.stderr}")
    return done.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--asmplan", default=str(ROOT / "build" / "asmplan"))
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--seconds", type=float, default=2.0, help="per NSGA-II run")
    parser.add_argument("--criteria", default="direction,tool,stability")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        products = [(name, str(ROOT / "data" / "products" / f"{name}.json"))
                    for name in ("motor_drive", "fourteen_component", "punching_machine", "eccentric_milling", "rocker_arm")]
        for n, seed in ((25, 1), (30, 2), (40, 3)):
            path = str(Path(tmp) / f"gen{n}.json")
            run(args.asmplan, "generate", "-n", str(n), "--tools", "6", "--seed", str(seed), "--interference", "--keep-feasible",
                "--out", path)
            products.append((f"generated {n} parts (interference)", path))
        for seed in (1, 2):
            path = str(Path(tmp) / f"gen200_{seed}.json")
            run(args.asmplan, "generate", "-n", "200", "--tools", "6", "--seed", str(seed), "--out", path)
            products.append((f"generated 200 parts, seed {seed}", path))

        print(f"criteria {args.criteria}; NSGA-II: {args.runs} runs of {args.seconds:g} s each\n")
        print(f"| product | exact points | exact s | NSGA-II points (mean) | hypervolume of the exact (mean, min) |")
        print("|---|---|---|---|---|")
        for name, path in products:
            out = json.loads(run(args.asmplan, "compare", path, "--pareto", args.criteria, "--algos", "nsga2", "--runs", str(args.runs),
                                 "--time-limit", str(args.seconds), "--json"))
            runs = out["runs"]
            points = sum(r["points"] for r in runs) / len(runs)
            if "exact_points" in out:
                exact = json.loads(run(args.asmplan, "solve", path, "--pareto", args.criteria, "--algo", "exact", "--json"))
                ratios = [r["ratio"] for r in runs]
                print(f"| {name} | {out['exact_points']} | {exact['seconds']:.3f} | {points:.1f} | "
                      f"{100 * sum(ratios) / len(ratios):.1f} %, {100 * min(ratios):.1f} % |")
            else:
                hv = [r["hypervolume"] for r in runs]
                print(f"| {name} | unknown ({out['exact_note']}) | | {points:.1f} | hypervolume {sum(hv) / len(hv):.4g} "
                      f"(min {min(hv):.4g}), no exact front |")


if __name__ == "__main__":
    main()
