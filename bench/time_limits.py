#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Whether every solver keeps its time limit: each algorithm of `asmplan algorithms` on small,
large, infeasible and TSPLIB products, with `--time-limit T`, idle and with both cores loaded by
busy processes; the solve's own `seconds` and the whole process's wall time against T. A limit
is kept when the solve ends within max(1 %, 100 ms) of T.

    bench/time_limits.py [--asmplan build/asmplan] [--limit 2] [--load 2] [--algos exact,bnb,ga,...]

Products: the punching machine; `asmplan generate -n 2000` (feasible) and `-n 2000
--interference --interference-density 0.01` (infeasible: blocking cycles); a 40-part product
with interference and `--keep-feasible`; ../shared/sop/rbg253a.sop when it is there.
"""
import argparse
import json
import multiprocessing
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def busy(stop_at):
    while time.monotonic() < stop_at:
        pass


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--asmplan", default=str(ROOT / "build" / "asmplan"))
    parser.add_argument("--limit", type=float, default=2.0)
    parser.add_argument("--load", type=int, default=2, help="busy processes during the loaded round")
    parser.add_argument("--algos", default="")
    args = parser.parse_args()
    algos = args.algos.split(",") if args.algos else [
        a["id"] for a in json.loads(subprocess.run([args.asmplan, "algorithms", "--json"], capture_output=True, text=True,
                                                   check=True).stdout)]
    with tempfile.TemporaryDirectory() as tmp:
        products = [("punching_machine", str(ROOT / "data" / "products" / "punching_machine.json"))]
        for name, extra in (("2000 parts", []),
                            ("2000 parts, infeasible", ["--interference", "--interference-density", "0.01"]),
                            ("40 parts, narrow", ["--interference", "--interference-density", "0.3", "--keep-feasible"])):
            n = "40" if name.startswith("40") else "2000"
            path = str(Path(tmp) / (name.replace(" ", "_").replace(",", "") + ".json"))
            subprocess.run([args.asmplan, "generate", "-n", n, "--seed", "5", *extra, "--out", path], check=True, capture_output=True)
            products.append((name, path))
        sop = ROOT.parent / "shared" / "sop" / "rbg253a.sop"
        if sop.is_file():
            products.append(("rbg253a", str(sop)))
        else:
            print(f"({sop} is absent: the TSPLIB row is left out)")
        worst = 0.0
        for load in (0, args.load):
            print(f"\n{'idle' if load == 0 else f'{load} busy processes'}, --time-limit {args.limit:g}\n")
            print("| algorithm | product | status | solve s | process s | over the limit |")
            print("|---|---|---|---|---|---|")
            for product, path in products:
                for algo in algos:
                    hogs = []
                    if load:
                        stop_at = time.monotonic() + 10 * args.limit + 60
                        hogs = [multiprocessing.Process(target=busy, args=(stop_at,)) for _ in range(load)]
                        for h in hogs:
                            h.start()
                    started = time.monotonic()
                    done = subprocess.run([args.asmplan, "solve", path, "--algo", algo, "--time-limit", str(args.limit), "--json"],
                                          capture_output=True, text=True)
                    wall = time.monotonic() - started
                    for h in hogs:
                        h.terminate()
                        h.join()
                    if done.returncode == 2:
                        print(f"| {algo} | {product} | refused: {done.stderr.strip().splitlines()[-1][:80]} | | | |")
                        continue
                    if done.returncode == 1 and not done.stdout.strip().startswith("{"):
                        print(f"| {algo} | {product} | no feasible sequence, decided before the search | | {wall:.3f} | |")
                        continue
                    result = json.loads(done.stdout)
                    seconds = result.get("seconds", float("nan"))
                    over = seconds - args.limit
                    allowed = max(0.01 * args.limit, 0.1)
                    worst = max(worst, over)
                    mark = "" if over <= allowed else " **over**"
                    print(f"| {algo} | {product} | {result.get('status', done.returncode)} | {seconds:.3f} | {wall:.3f} | "
                          f"{over:+.3f}{mark} |")
        print(f"\nlargest overshoot of the solve: {worst:+.3f} s")


if __name__ == "__main__":
    main()
