// SPDX-License-Identifier: Apache-2.0
// The docstrings of the Python module: what each call does, its parameters and what it
// returns or raises, with the defaults a user sees described once below the faces
// (planning/defaults.hpp). pybind11 puts the signature first; these follow it.
#pragma once

#include <string>

#include "planning/pareto.hpp"
#include "planning/defaults.hpp"
#include "planning/listings.hpp"

namespace asmplan::python_docs {

inline std::string load_product() {
    return R"(Read and validate a product.

Parameters:
    path: a product JSON file, a TSPLIB .sop file, a STEP assembly (imported with the
        defaults of import_cad), or the name of a bundled case study ("punching_machine").

Returns a Product. Raises IoError, ParseError or ValidationError naming the file and field,
or NoPlan when the product cannot be assembled (a precedence cycle).)";
}

inline std::string import_cad() {
    return R"(A product derived from a STEP assembly (docs/cad-import.md).

Parameters:
    path: the STEP file (AP203, AP214 or AP242).
    tolerance: mm; surfaces closer than this touch and do not collide.
    base: the base part's name or instance path (default: the part of largest volume).
    density: kg/mm^3 for parts whose file gives no material.
    threads: worker threads of the interference search (0: all cores).
    subassemblies: "top", "lowest" or "none" (from the product tree).
    unit: "mm", "cm", "m", "in", "ft" or "um" to read the file's values in, in place of the
        unit the file declares (default: the file's).
    up: the file's axis that points up, turned onto +z ("+x" ... "-z").
    overlap_tolerance: mm; parts that overlap in the assembled state by no more are taken as
        touching; thicker overlaps that are no thread or press fit are reported as defects.
    codepage: the code page of names the file writes as raw 8-bit bytes ("cp1251" for
        Cyrillic, "cp1252", ...; default "utf8").

Returns a Product with interference, contact, fastening precedences and attributes. A size
implausible in the unit read (wider than 2 m, a part over 1,000 kg) is a UserWarning.)";
}

inline std::string product_from_arrays() {
    return R"(A product from lists or numpy arrays, with the same checks as a product file.

Parameters:
    name: the product's name.
    precedence: n x n, precedence[i][j] = 1 when part j+1 comes before part i+1.
    tools: one tool name (or list of names) per part.
    directions: one list of directions ("+x" ... "-z") per part.
    names: one name per part.
    base: the base part's id (1-based).
    stability, contact, transition_cost: n x n matrices.
    interference: {direction: n x n}, interference[d][i][j] = 1 when part i+1 moved along d
        collides with part j+1.)";
}

inline std::string check() {
    return R"(Validation issues and whether a feasible sequence exists (docs/feasibility.md).

Returns the dict of `asmplan check --json`: "feasible", a "witness" sequence or the
"blocking_core" of parts that block each other, and "issues".)";
}

inline std::string evaluate() {
    return R"(The metrics of one sequence and the value of each objective.

Parameters:
    product: a Product.
    sequence: part ids (1-based) in assembly order.
    objectives: objective specs (default: every preset).

Returns the dict of `asmplan eval --json`.)";
}

inline std::string solve() {
    return R"(The best sequence an algorithm finds (docs/solvers.md).

Parameters:
    product: a Product.
    algorithm: an id of algorithms(), or )" +
           describe_auto_algorithm() + R"(.
    objective: an objective spec NAME[:key=value,...]; )" +
           describe_auto_objective() + R"(.
    seed: the random seed of stochastic algorithms.
    params: the algorithm's parameters, {"population": 50}.
    preset: a named parameter preset, e.g. "paper".
    time_limit, max_evaluations, max_iterations: when to stop (0: no limit).
    list: exact only, list up to this many optimal sequences.
    best: return the K best sequences in "ranked".
    threads: )" +
           describe_solver_threads() + R"(.
    history: include the convergence history.
    progress: progress(evaluations, seconds, best_cost), called on every improvement; an
        exception raised in it stops the run and comes out of solve.

Returns the dict of `asmplan solve --json`. Ctrl-C stops the search: the KeyboardInterrupt
carries the best found so far as .result.)";
}

inline std::string compare() {
    return R"(Independent seeded runs of several algorithms (Mishra and Deb 2017 Table 2).

Parameters:
    product: a Product.
    algorithms: algorithm ids.
    objective: an objective spec.
    runs: runs per algorithm; run r uses seed + r.
    seed: the seed of run 0.
    threads: worker threads (the results do not depend on them).
    params: {"key": value} for every algorithm that has it, or {"algo.key": value}.
    preset, time_limit, max_evaluations, history: as for solve, per run.
    progress: progress(runs_done, runs_total, best_cost).

Returns the dict of `asmplan compare --json`. Ctrl-C stops the runs with their best so far.)";
}

inline std::string select_tools() {
    return R"(A gripper or tool for every part by the CLIPS rules (docs/resources.md).

Parameters:
    product: a Product.
    catalogue: a resource catalogue file (default: the bundled one).
    mu: )" +
           describe_mu() + R"(.
    allow_unassigned: do not raise when a described part has no fitting resource.
    rules: a rule file (default: rules/resource-selection.clp).

Returns (the Product with the chosen tools, the selection report dict). A part without
attributes keeps the tools its product gives (kept_given_tools).)";
}

inline std::string plan() {
    return R"(The whole pipeline: tools, sequence, task plan, robot program, cycle time.

Parameters:
    product: a Product.
    algorithm, objective, seed, best, threads: as for solve.
    select_tools: choose the tools with the rules first; catalogue, mu, allow_unassigned as
        for select_tools.
    workcell: a workcell file (default: the bundled layout of the product).
    dialect: "inform", "krl" or "urscript"; )" +
           describe_default_dialect() + R"(.
    date: the programs' date, YYYY/MM/DD HH:MM (default: now).
    check_collisions: check every motion against the cell in 3D and re-plan a colliding joint
        move around what it hits; a program that still collides raises NoPlan naming what
        hits what (default: False).
    motion_seed: the seed of that motion planner.

Returns a Plan. Ctrl-C stops the search: the KeyboardInterrupt carries the Plan of the best
sequence so far as .result.)";
}

inline std::string report() {
    return R"(The self-contained HTML report (docs/report.md).

Parameters:
    product: a Product.
    sequence: part ids to show (default: solve it).
    objective: an objective spec.
    workcell: a workcell file, for the task plan and cycle time.
    comparison: the dict of compare(..., history=True).
    pareto: criteria such as "direction,tool" to add their Pareto front.

Returns the HTML as a string.)";
}

inline std::string pareto() {
    return R"(The Pareto front over two to four criteria (docs/solvers.md, "Pareto fronts").

Parameters:
    product: a Product.
    criteria: comma-separated, of )" +
           describe_criteria() + R"(.
    algorithm: "exact", "nsga2" or )" +
           describe_auto_pareto() + R"(.
    seed, params, time_limit, max_evaluations: as for solve.
    workcell: a workcell file, for the cycle criterion.

Returns the dict of `asmplan solve --pareto --json`: each point with its values and one
sequence. Ctrl-C stops the search with the front so far as .result.)";
}

inline std::string check_program() {
    return R"(A robot program checked by its controller's rules (docs/robot-programs.md).

Parameters:
    path: an INFORM job (.JBI), a KRL module (.src with its .dat) or a URScript program.
    workcell: a workcell file; an INFORM job set is then checked against the cell's arm.

Returns the dict of `asmplan program --check --json`.)";
}

}  // namespace asmplan::python_docs
