#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Dead-end-heavy products: how often each metaheuristic reaches the exact optimum when the
interference leaves few completable part sets (issue 27 item 6: aco and pso on such products).

    bench/narrow_space.py [--asmplan build/asmplan] [--parts 24] [--density 0.3] [--seeds 1 ... 11]
                          [--runs 10] [--evaluations 20000] [--algos aco,pso,ga,cs,sa,ils] [--param aco.beta=0.5]

Products: `asmplan generate -n PARTS --tools 4 --seed S --interference --interference-density D
--keep-feasible`; each row is `asmplan compare --runs R --max-evaluations E` against the exact
DP's optimum, with the DP's state count as the size of the feasible space.
"""
import argparse
import json
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run(asmplan, *args):
    return subprocess.run([asmplan, *args], capture_output=True, text=True, check=True).stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--asmplan", default=str(ROOT / "build" / "asmplan"))
    parser.add_argument("--parts", type=int, default=24)
    parser.add_argument("--density", type=float, default=0.3)
    parser.add_argument("--seeds", type=int, nargs="+", default=list(range(1, 12)))
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--evaluations", type=int, default=20000)
    parser.add_argument("--algos", default="aco,pso,ga,cs,sa,ils")
    parser.add_argument("--param", action="append", default=[])
    args = parser.parse_args()
    algos = args.algos.split(",")
    print(f"{args.parts} parts, interference density {args.density}, {args.runs} runs of at most {args.evaluations} evaluations"
          + (f", {' '.join(args.param)}" if args.param else "") + "\n")
    print("| seed | DP states | optimum | " + " | ".join(algos) + " |")
    print("|---|---|---|" + "---|" * len(algos))
    totals = {a: 0 for a in algos}
    with tempfile.TemporaryDirectory() as tmp:
        for seed in args.seeds:
            path = str(Path(tmp) / f"narrow{seed}.json")
            run(args.asmplan, "generate", "-n", str(args.parts), "--tools", "4", "--seed", str(seed), "--interference",
                "--interference-density", str(args.density), "--keep-feasible", "--out", path)
            exact = json.loads(run(args.asmplan, "solve", path, "--algo", "exact", "--json"))
            extra = [x for p in args.param for x in ("--param", p)]
            cmp = json.loads(run(args.asmplan, "compare", path, "--algos", args.algos, "--runs", str(args.runs), "--max-evaluations",
                                 str(args.evaluations), "--threads", "2", *extra, "--json"))
            rates = {s["algorithm"]: s["runs_optimal"] for s in cmp["summaries"]}
            for a in algos:
                totals[a] += rates[a]
            print(f"| {seed} | {exact['exact']['states']} | {exact['value']:.6g} | " +
                  " | ".join(f"{rates[a]}/{args.runs}" for a in algos) + " |")
    total_runs = args.runs * len(args.seeds)
    print("| all | | | " + " | ".join(f"{100 * totals[a] / total_runs:.0f} %" for a in algos) + " |")


if __name__ == "__main__":
    main()
