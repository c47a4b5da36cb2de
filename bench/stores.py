#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The product store on its two engines (docs/database.md, docs/benchmarks.md): SQLite files
and a PostgreSQL server, through the command line as a user runs it. Per engine: importing and
exporting products of 16, 500 and 2,000 parts, saving plans one after another, eight processes
saving plans at once, and `db copy` of the bundled database into it.

    python3 bench/stores.py build/asmplan [--postgresql URI]

URI names a server database where the bench may create schemas (default: the variable
ASMPLAN_TEST_POSTGRESQL, as scripts/postgres-server.sh start DIR prints it); without one the
PostgreSQL column is left out, saying so.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PUNCHING = os.path.join(HERE, "..", "data", "products", "punching_machine.json")


def run(*args):
    subprocess.run(args, check=True, capture_output=True, text=True)


def timed(*args):
    start = time.perf_counter()
    run(*args)
    return time.perf_counter() - start


def fresh_store(engine, folder, server, label):
    if engine == "SQLite":
        return os.path.join(folder, label + ".db")
    schema = "bench_" + label
    run("psql", server, "-qc", f"DROP SCHEMA IF EXISTS {schema} CASCADE; CREATE SCHEMA {schema}")
    return server + ("&" if "?" in server else "?") + "options=-csearch_path%3D" + schema


def read_name(path):
    with open(path) as f:
        return json.load(f)["name"]


def measure(asmplan, engine, folder, server, products, bundled_db):
    rows = {}
    db = fresh_store(engine, folder, server, "main")
    rows["db init"] = timed(asmplan, "db", "init", db)
    for name, path in products:
        rows[f"db import ({name})"] = timed(asmplan, "db", "import", db, path, "--add-tools")
        rows[f"db export ({name})"] = timed(asmplan, "db", "export", db, name, "--out", os.path.join(folder, engine + name))
    start = time.perf_counter()
    for seed in range(20):
        run(asmplan, "solve", "--db", db, "--product", "punching_machine", "--seed", str(seed), "--save")
    rows["20 x solve --save, one after another (per plan)"] = (time.perf_counter() - start) / 20
    start = time.perf_counter()
    for seed in range(20):
        run(asmplan, "solve", PUNCHING, "--seed", str(seed))
    rows["20 x solve from the file, no save (per run)"] = (time.perf_counter() - start) / 20

    def writer(k):
        for r in range(5):
            run(asmplan, "plan", "--db", db, "--product", "punching_machine", "--seed", str(1000 + 10 * k + r), "--save",
                "--out", os.path.join(folder, f"{engine}_out_{k}_{r}"))

    start = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(8) as pool:
        list(pool.map(writer, range(8)))
    rows["8 processes x 5 plan --save at once (wall)"] = time.perf_counter() - start
    copy = fresh_store(engine, folder, server, "copy")
    run(asmplan, "db", "init", copy)
    rows["db copy of the bundled database into it"] = timed(asmplan, "db", "copy", bundled_db, copy)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("asmplan")
    parser.add_argument("--postgresql", default=os.environ.get("ASMPLAN_TEST_POSTGRESQL", ""))
    args = parser.parse_args()
    asmplan = os.path.abspath(args.asmplan)
    bundled_db = os.path.join(os.path.dirname(asmplan), "asmplan.db")
    with tempfile.TemporaryDirectory() as folder:
        products = [("punching_machine", PUNCHING)]
        for n in (500, 2000):
            path = os.path.join(folder, f"p{n}.json")
            run(asmplan, "generate", "--parts", str(n), "--precedence-density", "0.004", "--stability-density", "0.01",
                "--seed", "1", "--out", path)
            products.append((f"random_{n}", path))
        # The generated products are named by generate; read their names back.
        products = [(read_name(p), p) for _, p in products]
        engines = ["SQLite"] + (["PostgreSQL"] if args.postgresql else [])
        if not args.postgresql:
            print("no PostgreSQL server given (--postgresql URI or ASMPLAN_TEST_POSTGRESQL): its column is left out")
        results = {e: measure(asmplan, e, folder, args.postgresql, products, bundled_db) for e in engines}
    print(f"| seconds | {' | '.join(engines)} |")
    print("|---|" + "---|" * len(engines))
    for row in results["SQLite"]:
        print(f"| {row} | " + " | ".join(f"{results[e][row]:.3f}" for e in engines) + " |")


if __name__ == "__main__":
    main()
