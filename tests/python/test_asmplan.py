"""The Python module against the papers' figures, the CLI and independent computations.

Run by ctest with PYTHONPATH at the built module, ASMPLAN_CLI at the built program and
ASMPLAN_SOURCE at the source tree.
"""
import itertools
import json
import os
import subprocess
import tempfile
import unittest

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
        product = asmplan.import_cad(step, tolerance=0.1, threads=1)
        self.assertEqual(len(product), 18)
        self.assertIn("plate_1", product.part_names)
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
            with self.assertRaises(asmplan.ValidationError) as caught:
                asmplan.load_product(path)
            message = str(caught.exception)
            self.assertIn(path, message)
            self.assertIn("precedence", message)
            self.assertIn("cycle", message)
            cli = subprocess.run([CLI, "check", path], capture_output=True, text=True)
            self.assertEqual(cli.returncode, 2)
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


def brute_force_changes(precedence, tools):
    """Fewest tool changes over every precedence-feasible order, by enumeration."""
    n = len(tools)
    best = None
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
        changes = sum(1 for a, b in zip(order, order[1:]) if tools[a] != tools[b])
        best = changes if best is None else min(best, changes)
    return best, count


class FromNumpyArrays(unittest.TestCase):
    def test_a_product_built_from_arrays_has_the_brute_force_optimum(self):
        rng = np.random.default_rng(5)
        n = 7
        precedence = np.zeros((n, n), dtype=np.int64)
        for i in range(n):
            for j in range(i):
                if rng.random() < 0.25:
                    precedence[i, j] = 1
        tools = [str(t) for t in rng.choice(["A", "B", "C"], size=n)]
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

    def test_a_wrong_shape_names_the_field(self):
        with self.assertRaisesRegex(asmplan.ValidationError, "tools"):
            asmplan.product_from_arrays("bad", np.zeros((3, 3), dtype=int), tools=["A", "B"])
        with self.assertRaisesRegex(asmplan.InputError, "precedence"):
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


if __name__ == "__main__":
    unittest.main()
