# SPDX-License-Identifier: Apache-2.0
"""The Python module against the papers' figures, the CLI and independent computations.

Run by ctest with PYTHONPATH at the built module, ASMPLAN_CLI at the built program and
ASMPLAN_SOURCE at the source tree.
"""
import itertools
import json
import os
import shutil
import subprocess
import tempfile
import time
import unittest
import urllib.parse
import urllib.request

import numpy as np

import asmplan

SOURCE = os.environ["ASMPLAN_SOURCE"]
CLI = os.environ["ASMPLAN_CLI"]


def product_path(name):
    return os.path.join(SOURCE, "data", "products", name + ".json")


class CadImport(unittest.TestCase):
    """A STEP assembly in (docs/cad-import.md): AS1, the CAx-IF test assembly."""

    def test_as1_imports_and_plans(self):
        # AS1 is the CAx-IF's public test assembly: read from the shared folder beside the clone.
        step = os.path.join(SOURCE, "..", "shared", "cad", "as1-oc-214.stp")
        if not os.path.isfile(step):
            self.skipTest(step + " is absent (the shared folder beside the clone)")
        if not asmplan.cad_available:
            with self.assertRaisesRegex(ValueError, "without CAD support"):
                asmplan.import_cad(step)
            self.skipTest("this build has no CAD import (cmake -DASMPLAN_WITH_CAD=OFF): STEP files are refused, as checked")
        product = asmplan.import_cad(step, tolerance=0.1, threads=1)
        self.assertEqual(len(product), 18)
        self.assertIn("plate", product.part_names)
        document = product.to_dict()
        self.assertEqual(len(document["provenance"]["threaded_joints"]), 8)
        self.assertEqual(document["provenance"]["tolerance_mm"], 0.1)
        self.assertEqual(asmplan.load_product(step).to_dict(), asmplan.import_cad(step).to_dict())
        with self.assertRaises(ValueError):
            asmplan.import_cad(step, subassemblies="middle")


class ProvenOptima(unittest.TestCase):
    """docs/design.md's checked facts, found by exhaustive dynamic programming outside asmplan."""

    def test_motor_drive(self):
        product = asmplan.load_product(product_path("motor_drive"))
        result = asmplan.solve(product, "exact", "lakshman")
        self.assertEqual(result["status"], "optimal")
        self.assertEqual(result["metrics"]["direction_changes"] + result["metrics"]["tool_changes"], 12)
        self.assertEqual(result["exact"]["feasible_sequences"], 180)
        self.assertEqual(result["exact"]["optimal_sequences"], 48)

    def test_punching_machine(self):
        product = asmplan.load_product(product_path("punching_machine"))
        result = asmplan.solve(product, "exact", "lakshman")
        self.assertEqual(result["metrics"]["direction_changes"], 3)
        self.assertEqual(result["metrics"]["tool_changes"], 6)
        self.assertEqual(result["exact"]["feasible_sequences"], 870912)
        self.assertEqual(result["exact"]["optimal_sequences"], 3072)

    def test_rocker_arm_song_optimum(self):
        # S = D + G + 1 = 3 under the printed Figure 4 (docs/shell-products.md; an independent
        # Python DP, tests/support/rocker_arm_check.py, gives the same).
        product = asmplan.load_product(product_path("rocker_arm"))
        self.assertTrue(product.is_shell)
        result = asmplan.solve(product)
        self.assertEqual(result["status"], "optimal")
        self.assertAlmostEqual(result["value"], 3.0)


class SameAsTheCommandLine(unittest.TestCase):
    def test_a_seeded_solve_equals_the_cli(self):
        path = product_path("punching_machine")
        for algorithm in ("ga", "cs", "aco"):
            cli = subprocess.run([CLI, "solve", path, "--algo", algorithm, "--seed", "7", "--max-evaluations", "1500", "--json"],
                                 check=True, capture_output=True, text=True)
            expected = json.loads(cli.stdout)
            got = asmplan.solve(asmplan.load_product(path), algorithm, seed=7, max_evaluations=1500)
            self.assertEqual(got["sequence"], expected["sequence"], algorithm)
            self.assertEqual(got["value"], expected["value"], algorithm)
            self.assertEqual(got["evaluations"], expected["evaluations"], algorithm)

    def test_a_bad_product_raises_the_cli_message(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "cyclic.json")
            with open(path, "w") as f:
                json.dump({"name": "cyclic", "parts": [{"id": 1}, {"id": 2}], "precedence": [[0, 1], [1, 0]]}, f)
            # A cycle is a product that cannot be assembled: NoPlan, as the CLI's exit 1.
            with self.assertRaises(asmplan.NoPlan) as caught:
                asmplan.load_product(path)
            message = str(caught.exception)
            self.assertIn(path, message)
            self.assertIn("precedence", message)
            self.assertIn("cycle", message)
            cli = subprocess.run([CLI, "check", path], capture_output=True, text=True)
            self.assertEqual(cli.returncode, 1)
            self.assertIn(message, cli.stderr)
            # Every input error is a ValueError for code that does not know asmplan's classes.
            self.assertTrue(issubclass(asmplan.ValidationError, ValueError))

    def test_bad_options_raise_usage_errors(self):
        product = asmplan.load_product(product_path("motor_drive"))
        with self.assertRaisesRegex(asmplan.UsageError, "unknown algorithm 'nope'"):
            asmplan.solve(product, "nope")
        with self.assertRaisesRegex(asmplan.UsageError, "`ga.population` must lie in"):
            asmplan.solve(product, "ga", params={"population": 1})
        with self.assertRaisesRegex(asmplan.UsageError, "unknown objective"):
            asmplan.solve(product, objective="fastest")
        # A message about a request field names it as the keyword argument, where the command
        # line names its option (util/errors.hpp's FieldMessage).
        with self.assertRaisesRegex(asmplan.UsageError, "^algorithms: no algorithm given$"):
            asmplan.compare(product, [])
        with self.assertRaisesRegex(asmplan.UsageError, "^date: 'tomorrow' is not a date of the form YYYY/MM/DD HH:MM$"):
            asmplan.plan(product, date="tomorrow")
        cli = subprocess.run([CLI, "compare", product_path("motor_drive"), "--algos", ""], capture_output=True, text=True)
        self.assertEqual(cli.returncode, 2)
        self.assertIn("asmplan: --algos: no algorithm given", cli.stderr)
        # The numbers the command line refuses, the module refuses too (planning/defaults.hpp).
        for seconds in (-1.0, float("inf"), float("nan"), 2e9):
            with self.assertRaisesRegex(asmplan.UsageError, "^time_limit: must be a finite number of seconds"):
                asmplan.solve(product, "ga", time_limit=seconds)
            with self.assertRaisesRegex(asmplan.UsageError, "^time_limit: "):
                asmplan.pareto(product, "direction,tool", time_limit=seconds)
        for runs in (0, -3, 2000000):
            with self.assertRaisesRegex(asmplan.UsageError, "^runs: must lie in"):
                asmplan.compare(product, ["ga"], runs=runs)
        for threads in (0, -1, 100000):
            with self.assertRaisesRegex(asmplan.UsageError, "^threads: must lie in"):
                asmplan.compare(product, ["ga"], threads=threads)
        for mu in (-1.0, 0.0, 1e308, float("nan")):
            with self.assertRaisesRegex(asmplan.UsageError, "^mu: the friction coefficient"):
                asmplan.select_tools(product, mu=mu)


def brute_force_changes(precedence, tools):
    """Fewest tool changes over every precedence-feasible order, by enumeration."""
    values, count = brute_force_change_values(precedence, tools)
    return values[0], count


def brute_force_change_values(precedence, tools):
    """The distinct tool-change counts of every precedence-feasible order, least first."""
    n = len(tools)
    values = set()
    count = 0
    for order in itertools.permutations(range(n)):
        placed = set()
        ok = True
        for part in order:
            if any(precedence[part][j] and j not in placed for j in range(n)):
                ok = False
                break
            placed.add(part)
        if not ok:
            continue
        count += 1
        values.add(sum(1 for a, b in zip(order, order[1:]) if tools[a] != tools[b]))
    return sorted(values), count


def random_precedence_and_tools(seed, n, density, tool_names):
    """A random acyclic precedence matrix (part i after part j < i with probability `density`)
    and a random tool per part."""
    rng = np.random.default_rng(seed)
    precedence = np.zeros((n, n), dtype=np.int64)
    for i in range(n):
        for j in range(i):
            if rng.random() < density:
                precedence[i, j] = 1
    return precedence, [str(t) for t in rng.choice(tool_names, size=n)]


class FromNumpyArrays(unittest.TestCase):
    def test_a_product_built_from_arrays_has_the_brute_force_optimum(self):
        n = 7
        precedence, tools = random_precedence_and_tools(seed=5, n=n, density=0.25, tool_names=["A", "B", "C"])
        product = asmplan.product_from_arrays("random7", precedence, tools=tools, directions=[["-z"]] * n,
                                              names=[f"part {k + 1}" for k in range(n)])
        self.assertEqual(len(product), n)
        self.assertEqual(product.part_names[0], "part 1")
        best, feasible = brute_force_changes(precedence, tools)
        result = asmplan.solve(product, "exact", "weighted:direction=0,tool=1")
        self.assertEqual(result["metrics"]["tool_changes"], best)
        self.assertEqual(result["exact"]["feasible_sequences"], feasible)
        check = asmplan.check(product)
        self.assertTrue(check["feasible"])

    def test_the_k_best_values_are_the_brute_forces(self):
        n = 8
        precedence, tools = random_precedence_and_tools(seed=11, n=n, density=0.2, tool_names=["A", "B", "C", "D"])
        product = asmplan.product_from_arrays("random8", precedence, tools=tools, directions=[["-z"]] * n)
        values, _ = brute_force_change_values(precedence, tools)
        for algorithm in ("exact", "bnb"):
            result = asmplan.solve(product, algorithm, "weighted:direction=0,tool=1", best=4)
            self.assertTrue(result["ranking_proven"], algorithm)
            self.assertEqual([r["value"] for r in result["ranked"]], values[:4], algorithm)
            self.assertEqual([r["metrics"]["tool_changes"] for r in result["ranked"]], values[:4], algorithm)
        heuristic = asmplan.solve(product, "ga", "weighted:direction=0,tool=1", best=6, max_evaluations=2000)
        self.assertFalse(heuristic["ranking_proven"])
        sequences = [tuple(r["sequence"]) for r in heuristic["ranked"]]
        self.assertEqual(len(set(sequences)), len(sequences))
        self.assertEqual(list(sequences[0]), heuristic["sequence"])
        with self.assertRaisesRegex(ValueError, "best: at most 1000"):
            asmplan.solve(product, "ga", best=0)

    def test_threads_give_the_branch_and_bounds_sequence_of_one_thread(self):
        precedence, tools = random_precedence_and_tools(seed=5, n=12, density=0.1, tool_names=["A", "B", "C"])
        product = asmplan.product_from_arrays("random12", precedence, tools=tools, directions=[["-z"]] * 12)
        exact = asmplan.solve(product, "exact", "weighted:direction=0,tool=1")
        one = asmplan.solve(product, "bnb", "weighted:direction=0,tool=1", params={"warm_start": 0})
        two = asmplan.solve(product, "bnb", "weighted:direction=0,tool=1", params={"warm_start": 0}, threads=2)
        self.assertEqual(one["status"], "optimal")
        self.assertEqual(two["status"], "optimal")
        self.assertEqual(one["value"], exact["value"])
        self.assertEqual(two["sequence"], one["sequence"])
        with self.assertRaisesRegex(ValueError, "threads: at least 1"):
            asmplan.solve(product, "bnb", threads=0)

    def test_a_wrong_shape_names_the_field(self):
        with self.assertRaisesRegex(asmplan.ValidationError, "tools"):
            asmplan.product_from_arrays("bad", np.zeros((3, 3), dtype=int), tools=["A", "B"])
        with self.assertRaisesRegex(asmplan.InputError, "precedence"):
            asmplan.product_from_arrays("bad", np.array([[0, 2], [0, 0]]))
        with self.assertRaisesRegex(asmplan.NoPlan, "cycle 1 -> 2 -> 1"):
            asmplan.product_from_arrays("bad", np.array([[0, 1], [1, 0]]))


class Pipeline(unittest.TestCase):
    def test_progress_and_history(self):
        product = asmplan.load_product(product_path("punching_machine"))
        seen = []
        result = asmplan.solve(product, "cs", seed=3, max_evaluations=3000,
                               progress=lambda evaluations, seconds, cost: seen.append(cost))
        self.assertTrue(seen)
        self.assertEqual(seen, sorted(seen, reverse=True))  # each call is an improvement
        self.assertAlmostEqual(seen[-1], result["cost"])
        self.assertTrue(result["history"])

    def test_a_failing_progress_callback_stops_the_run(self):
        product = asmplan.load_product(product_path("punching_machine"))

        def fail(*_):
            raise KeyError("stop here")

        with self.assertRaises(KeyError):
            asmplan.solve(product, "ga", seed=1, max_evaluations=100000, progress=fail)

    def test_compare_select_tools_plan_and_report(self):
        product = asmplan.load_product(product_path("punching_machine"))
        comparison = asmplan.compare(product, ["cs", "ga"], runs=3, max_evaluations=500, threads=2, history=True)
        self.assertEqual([s["algorithm"] for s in comparison["summaries"]], ["cs", "ga"])
        self.assertEqual(len(comparison["runs"]), 6)
        selected, selection = asmplan.select_tools(product)
        self.assertTrue(selection["all_assigned"])
        self.assertEqual(len(selection["parts"]), 16)
        plan = asmplan.plan(product, select_tools=True, date="2026/01/01 00:00")
        self.assertEqual(plan.product.to_dict()["parts"], selected.to_dict()["parts"])
        self.assertEqual(plan.status, "optimal")
        self.assertGreater(plan.cycle_time, 0)
        self.assertIn("PUNCHING.JBI", plan.programs)
        self.assertIn("///DATE 2026/01/01 00:00", plan.programs["PUNCHING.JBI"])
        with tempfile.TemporaryDirectory() as tmp:
            written = plan.write_programs(os.path.join(tmp, "jobs"))
            self.assertEqual(sorted(os.path.basename(w) for w in written), sorted(plan.programs))
            plan.write_report(os.path.join(tmp, "report.html"))
            with open(os.path.join(tmp, "report.html")) as f:
                html = f.read()
            self.assertIn("Cycle time", html)
        self.assertIn("<h2>Comparison", asmplan.report(product, comparison=comparison))
        as_dict = plan.to_dict()
        self.assertEqual(as_dict["sequence"], plan.sequence)
        self.assertTrue(as_dict["tools_selected"])

    def test_database(self):
        db = os.path.join(os.environ["ASMPLAN_BINARY_DIR"], "asmplan.db")
        product = asmplan.load_product_from_db(db, "motor_drive")
        self.assertEqual(product.size, 12)
        with self.assertRaises(asmplan.InputError):
            asmplan.load_product_from_db(db, "no_such_product")


def without_clock(value):
    """A result without its wall-clock fields, which no two runs share."""
    if isinstance(value, dict):
        return {k: without_clock(v) for k, v in value.items() if k not in ("seconds", "seconds_to_best")}
    if isinstance(value, list):
        return [without_clock(v) for v in value]
    return value


class AsPythonExpects(unittest.TestCase):
    """Paths, parameters and Ctrl-C as a Python user expects them (docs/python.md)."""

    def test_paths_may_be_pathlib_paths(self):
        import pathlib
        path = pathlib.Path(product_path("motor_drive"))
        self.assertEqual(asmplan.load_product(path).name, "motor_drive")
        with tempfile.TemporaryDirectory() as tmp:
            out = pathlib.Path(tmp) / "copy.json"
            asmplan.load_product(path).write(out)
            self.assertEqual(asmplan.load_product(out).size, 12)
        with self.assertRaisesRegex(asmplan.UsageError, "path: a path may not contain a NUL character"):
            asmplan.load_product(product_path("motor_drive") + "\0.txt")
        with self.assertRaises(TypeError):
            asmplan.load_product(b"/tmp/x.json")

    def test_the_type_stubs_name_every_function_with_its_keywords(self):
        import ast
        import inspect
        stub_path = os.path.join(os.path.dirname(asmplan.__file__), "__init__.pyi")
        with open(stub_path, encoding="utf-8") as f:
            tree = ast.parse(f.read())
        stubs = {node.name: node for node in tree.body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}
        for name in ["load_product", "solve", "compare", "plan", "pareto", "select_tools", "check", "evaluate", "report",
                     "import_cad", "product_from_arrays", "check_program", "Product", "Plan", "NoPlan", "UsageError"]:
            self.assertIn(name, stubs, name)
        keywords = [a.arg for a in stubs["solve"].args.args]
        self.assertEqual(keywords[:4], ["product", "algorithm", "objective", "seed"])
        self.assertIn("time_limit", keywords)
        self.assertEqual(asmplan.Product.__module__, "asmplan")

    def test_every_call_documents_its_parameters(self):
        import inspect
        for name in ["load_product", "import_cad", "product_from_arrays", "evaluate", "solve", "compare", "select_tools",
                     "plan", "report", "pareto", "check_program"]:
            doc = getattr(asmplan, name).__doc__
            self.assertIn("Parameters:", doc, name)
            # Every keyword of the signature is described.
            signature = doc.splitlines()[0]
            keywords = [part.split(":")[0].strip() for part in signature[signature.index("(") + 1:signature.rindex(")")].split(", ")
                        if ":" in part]
            described = doc[doc.index("Parameters:"):]
            for keyword in keywords:
                if keyword.isidentifier():
                    self.assertRegex(described, r"\b" + keyword + r"\b", f"{name}: {keyword} is not described")

    def test_compare_takes_params_as_solve_does(self):
        product = asmplan.load_product(product_path("motor_drive"))
        small = asmplan.compare(product, ["ga"], runs=2, params={"population": 10, "generations": 5})
        solo = asmplan.solve(product, "ga", seed=small["runs"][0]["seed"], params={"population": 10, "generations": 5})
        self.assertEqual(small["runs"][0]["evaluations"], solo["evaluations"])
        self.assertEqual(small["runs"][0]["sequence"], solo["sequence"])
        with self.assertRaisesRegex(asmplan.UsageError, "params: expected a dict"):
            asmplan.compare(product, ["ga"], params=["population=10"])

    def test_ctrl_c_stops_the_search_and_keeps_its_best(self):
        import signal
        import threading
        product = asmplan.load_product(product_path("rocker_arm"))
        timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
        started = time.monotonic()
        timer.start()
        with self.assertRaises(KeyboardInterrupt) as caught:
            asmplan.solve(product, "random", params={"samples": 10**12}, time_limit=120)
        timer.join()
        self.assertLess(time.monotonic() - started, 30)
        best = caught.exception.result
        self.assertEqual(sorted(best["sequence"]), list(range(1, 21)))
        self.assertTrue(asmplan.evaluate(product, best["sequence"])["metrics"]["feasible"])


    def test_ctrl_c_stops_a_cad_import(self):
        # Issue 31, item 6: the file is read in a child process, which Ctrl-C sent to this
        # process alone never reached; the import now kills it and stops between its steps.
        import signal
        import threading
        if not asmplan.cad_available:
            self.skipTest("this build reads no STEP files")
        step = os.path.join(SOURCE, "..", "shared", "cad", "real", "cf_extruder_unit.STEP")
        if not os.path.exists(step):
            self.skipTest(step + " is absent (the shared folder beside the clone)")
        timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
        timer.start()
        with self.assertRaises(KeyboardInterrupt) as caught:
            asmplan.import_cad(step)
        timer.join()
        # Stopped, not ended: an import that ended would carry its product.
        self.assertEqual(str(caught.exception), "interrupted")
        self.assertFalse(hasattr(caught.exception, "result"))


class AsStrictAsTheCommandLine(unittest.TestCase):
    """Issue 31, item 6: the command line's hostile-option table through the module, the error
    classes a Python user catches, and inputs that are never written over."""

    def test_the_hostile_option_table_is_refused_as_the_cli_refuses_it(self):
        path = product_path("punching_machine")
        product = asmplan.load_product(path)
        nan = float("nan")
        # (command-line options, the module's call, words both messages carry), from
        # tests/cli/hardening_test.cpp NumbersOnTheCommandLineAreFiniteAndInRange.
        cases = [
            (["--time-limit", "nan"], lambda: asmplan.solve(product, "ga", time_limit=nan), "time"),
            (["--time-limit", "inf"], lambda: asmplan.solve(product, "ga", time_limit=float("inf")), "time"),
            (["--algo", "ga", "-p", "crossover_rate=nan"],
             lambda: asmplan.solve(product, "ga", params={"crossover_rate": nan}, max_evaluations=10),
             "`ga.crossover_rate` must be a finite number"),
            (["--max-evaluations", "-1"], lambda: asmplan.solve(product, "ga", max_evaluations=-1), "evaluations"),
            (["--max-iterations", "-5"], lambda: asmplan.solve(product, "ga", max_iterations=-5), "iterations"),
            (["--seed", "18446744073709551616"], lambda: asmplan.solve(product, "ga", seed=2**64), "seed"),
            (["--objective", "weighted:direction=1e308,tool=1e308"],
             lambda: asmplan.solve(product, "ga", objective="weighted:direction=1e308,tool=1e308", max_evaluations=10),
             "must lie in [0, 1e+06]"),
            (["--select-tools", "--mu", "nan"], lambda: asmplan.select_tools(product, mu=nan), "mu"),
        ]
        for options, call, words in cases:
            cli = subprocess.run([CLI, "solve", path] + options, capture_output=True, text=True)
            self.assertEqual(cli.returncode, 2, options)
            self.assertIn(words, cli.stderr, options)
            with self.assertRaises(asmplan.UsageError, msg=str(options)) as caught:
                call()
            self.assertIn(words, str(caught.exception), options)
            self.assertIsInstance(caught.exception, ValueError)
            self.assertIsInstance(caught.exception, asmplan.Error)

    def test_every_error_is_an_asmplan_error_and_the_builtin_python_expects(self):
        self.assertTrue(issubclass(asmplan.InputError, asmplan.Error) and issubclass(asmplan.InputError, ValueError))
        self.assertTrue(issubclass(asmplan.IoError, OSError) and issubclass(asmplan.IoError, asmplan.InputError))
        self.assertTrue(issubclass(asmplan.NoPlan, RuntimeError) and issubclass(asmplan.NoPlan, asmplan.Error))
        self.assertTrue(issubclass(asmplan.ArgumentTypeError, TypeError) and issubclass(asmplan.ArgumentTypeError, asmplan.Error))
        with self.assertRaises(OSError):
            asmplan.load_product("/nonexistent/product.json")
        product = asmplan.load_product(product_path("motor_drive"))
        # A wrong type names the argument, not pybind11's C++ signature.
        for call, message in [
            (lambda: asmplan.solve(product, "ga", time_limit="abc"), "solve: time_limit: expected float, got str 'abc'"),
            (lambda: asmplan.solve(None), "solve: product: expected asmplan.Product, got NoneType None"),
            (lambda: asmplan.load_product(3), "load_product: path: expected str | os.PathLike[str], got int 3"),
            (lambda: product.write(b"x.json"), "Product.write: path: expected str | os.PathLike[str], got bytes b'x.json'"),
            (lambda: asmplan.compare(product, "ga"), "compare: algorithms: expected List[str], got str 'ga'"),
            (lambda: asmplan.solve(product, "ga", tme_limit=1), "solve: no argument 'tme_limit'"),
        ]:
            with self.assertRaises(asmplan.ArgumentTypeError) as caught:
                call()
            self.assertTrue(str(caught.exception).startswith(message), str(caught.exception))
            self.assertNotIn("incompatible function arguments", str(caught.exception))
        # A TypeError of the user's own callback is the user's, not turned into asmplan's.
        def progress(*_):
            raise TypeError("my callback")
        with self.assertRaisesRegex(TypeError, "^my callback$") as caught:
            asmplan.solve(product, "ga", max_evaluations=200, progress=progress)
        self.assertNotIsInstance(caught.exception, asmplan.Error)

    def test_arrays_are_read_as_strictly_as_a_file(self):
        tools = ["a", "b"]
        with self.assertRaisesRegex(asmplan.UsageError, r"^base: part id 7 is not in \[1, 2\]$"):
            asmplan.product_from_arrays("x", [[0, 0], [0, 0]], tools, base=7)
        with self.assertRaisesRegex(asmplan.UsageError, "^base: expected a part id, got str$"):
            asmplan.product_from_arrays("x", [[0, 0], [0, 0]], tools, base="1")
        for bad in (float("nan"), float("inf")):
            with self.assertRaisesRegex(asmplan.ValidationError, "^precedence: holds NaN or infinity"):
                asmplan.product_from_arrays("x", [[0, bad], [0, 0]], tools)
            with self.assertRaisesRegex(asmplan.ValidationError, "^transition_cost: holds NaN or infinity"):
                asmplan.product_from_arrays("x", [[0, 0], [0, 0]], tools, transition_cost=[[0, bad], [0, 0]])
        with self.assertRaisesRegex(asmplan.ValidationError, "^precedence: object is not JSON data$"):
            asmplan.product_from_arrays("x", [[0, object()], [0, 0]], tools)
        with self.assertRaisesRegex(asmplan.UsageError, "^name: contains a NUL character$"):
            asmplan.product_from_arrays("x\0y", [[0, 0], [0, 0]], tools)
        with self.assertRaisesRegex(asmplan.ValidationError, r"parts\[0\]\.name: contains a NUL character"):
            asmplan.product_from_arrays("x", [[0, 0], [0, 0]], tools, names=["a\0b", "c"])

    def test_a_product_and_its_plan_never_write_over_the_products_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "motor.json")
            shutil.copy(product_path("motor_drive"), path)
            with open(path, encoding="utf-8") as f:
                before = f.read()
            product = asmplan.load_product(path)
            plan = asmplan.plan(product)
            for call in (lambda: product.write(path), lambda: plan.write_report(path),
                         lambda: product.write(os.path.join(tmp, ".", "motor.json"))):
                with self.assertRaisesRegex(asmplan.IoError, "is the file product 'motor_drive' was read from"):
                    call()
            with open(path, encoding="utf-8") as f:
                self.assertEqual(f.read(), before)
            # Any other path is written as before.
            product.write(os.path.join(tmp, "copy.json"))
            plan.write_report(os.path.join(tmp, "report.html"))
            self.assertEqual(asmplan.load_product(os.path.join(tmp, "copy.json")).size, 12)


class ThreeFaces(unittest.TestCase):
    """The command line, Python and the server are faces of one planning layer: the same
    product gives the same JSON for check, solve and plan through each (docs/design.md)."""

    @classmethod
    def setUpClass(cls):
        components = subprocess.run([CLI, "--version"], capture_output=True, text=True, check=True).stdout
        if "server" not in components.split("components:")[1].splitlines()[0]:
            raise unittest.SkipTest("this build has no HTTP server (cmake -DASMPLAN_WITH_SERVER=OFF)")
        cls.tmp = tempfile.mkdtemp()
        cls.db = os.path.join(cls.tmp, "asmplan.db")
        shutil.copy(os.path.join(os.environ["ASMPLAN_BINARY_DIR"], "asmplan.db"), cls.db)
        cls.server = subprocess.Popen([CLI, "serve", "--db", cls.db, "--port", "0"], stdout=subprocess.PIPE, text=True)
        line = cls.server.stdout.readline()
        cls.url = line.split()[1].rstrip("/")

    @classmethod
    def tearDownClass(cls):
        cls.server.terminate()
        cls.server.wait(timeout=30)
        cls.server.stdout.close()
        shutil.rmtree(cls.tmp)

    def cli(self, *args):
        done = subprocess.run([CLI, *args, "--db", self.db, "--product", "punching_machine", "--json"], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        return json.loads(done.stdout)

    def get(self, path):
        with urllib.request.urlopen(self.url + path, timeout=60) as response:
            return json.load(response)

    def job(self, route, body):
        request = urllib.request.Request(self.url + route, data=json.dumps(body).encode(), method="POST",
                                         headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(request, timeout=60) as response:
            job = json.load(response)["job"]
        for _ in range(600):
            state = self.get("/api/jobs/%d" % job)
            if state["status"] != "running":
                self.assertEqual(state["status"], "done", state.get("error"))
                return state["result"]
            time.sleep(0.1)
        self.fail("the job did not end")

    def product(self):
        return asmplan.load_product_from_db(self.db, "punching_machine")

    def test_check(self):
        python = asmplan.check(self.product())
        self.assertTrue(python["feasible"])
        self.assertEqual(self.cli("check"), python)
        self.assertEqual(self.get("/api/check?product=punching_machine"), python)

    def test_solve_best(self):
        python = without_clock(asmplan.solve(self.product(), "exact", best=5, history=False))
        self.assertEqual(len(python["ranked"]), 5)
        self.assertEqual(without_clock(self.cli("solve", "--algo", "exact", "--best", "5")), python)

    def test_solve(self):
        python = without_clock(asmplan.solve(self.product(), history=False))
        # 16 parts: "auto" is the exact DP, which proves its sequence (planning/defaults.hpp).
        self.assertEqual(python["status"], "optimal")
        self.assertIn("auto: the exact DP", python["note"])
        self.assertEqual(without_clock(self.cli("solve")), python)
        self.assertEqual(without_clock(self.job("/api/solve", {"product": "punching_machine", "seconds": 30})), python)

    def test_evaluate(self):
        sequence = [1, 3, 4, 10, 9, 6, 7, 8, 5, 16, 15, 2, 13, 14, 12, 11]
        python = asmplan.evaluate(self.product(), sequence)
        # The GA sequence of Lakshman and Yatindra 2017: 3 direction and 6 tool changes.
        self.assertEqual((python["metrics"]["direction_changes"], python["metrics"]["tool_changes"]), (3, 6))
        self.assertEqual(self.cli("eval", "--sequence", ",".join(map(str, sequence))), python)

    def test_program_check(self):
        plan = asmplan.plan(self.product(), date="2026/01/01 00:00")
        with tempfile.TemporaryDirectory() as tmp:
            plan.write_programs(tmp)
            job = os.path.join(tmp, "PUNCHING.JBI")
            python = asmplan.check_program(job)
            self.assertEqual(python["dialect"], "inform")
            self.assertEqual(len(python["files"]), len(plan.programs))
            done = subprocess.run([CLI, "program", "--check", job, "--json"], capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertEqual(json.loads(done.stdout), python)
            with open(job, "rb") as f:
                text = f.read()
            with open(job, "wb") as f:
                f.write(text.replace(b"///DATE 2026/01/01 00:00", b"///DATE 2026/13/01 00:00"))
            with self.assertRaisesRegex(asmplan.InputError, "PUNCHING.JBI:[0-9]+: .*is not a date"):
                asmplan.check_program(job)

    def test_plan(self):
        python = without_clock(asmplan.plan(self.product()).to_dict())
        self.assertEqual(python["dialect"], "inform")
        self.assertFalse(python["tools_selected"])
        self.assertEqual(without_clock(self.cli("plan")), python)
        self.assertEqual(without_clock(self.job("/api/plan", {"product": "punching_machine", "seconds": 30})), python)


if __name__ == "__main__":
    unittest.main()
