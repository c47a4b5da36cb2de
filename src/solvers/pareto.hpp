// SPDX-License-Identifier: Apache-2.0
// Pareto fronts over two to four criteria (objective/criteria.hpp): the value types, dominance,
// the hypervolume indicator, and the two searches, exact (solvers/pareto_exact.cpp) and NSGA-II
// (solvers/nsga2.cpp), behind one registry of front algorithms.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "constraints/problem.hpp"
#include "objective/criteria.hpp"
#include "solvers/solver.hpp"

namespace asmplan {

/// A point of a front: its criteria values (each minimised) and one sequence that has them.
struct ParetoPoint {
    std::vector<double> values;
    std::vector<int> sequence;  ///< 0-based
};

struct ParetoResult {
    std::vector<ParetoPoint> front;  ///< non-dominated, sorted by the values (lexicographically)
    bool exact = false;              ///< the search is exact
    bool complete = false;           ///< ... and searched everything: the front is proven
    std::uint64_t work = 0;          ///< labels kept (exact) or sequences evaluated (heuristic)
    double seconds = 0;
    std::uint64_t seed = 0;
    std::string message;  ///< why a search stopped early
};

/// The values of a feasible sequence, one per criterion (the planning layer adds those that are
/// not metrics, such as the cycle time, through its own evaluator).
using CriteriaEvaluator = std::function<std::vector<double>(const std::vector<int>& sequence)>;

/// Whether `a` dominates `b`: no worse in every value, better in one.
bool dominates(const std::vector<double>& a, const std::vector<double>& b);
/// The non-dominated points of `points`, one per distinct value vector (the first met), sorted.
std::vector<ParetoPoint> non_dominated(std::vector<ParetoPoint> points);

/// The hypervolume dominated by `front` and bounded by `reference` (every value minimised; a
/// point not below the reference in every value adds nothing): exact, by slicing objectives
/// (While et al. 2006, HSO), fine for fronts of hundreds of points in up to four dimensions.
double hypervolume(const std::vector<std::vector<double>>& front, const std::vector<double>& reference);
/// The reference point a comparison uses: each criterion's worst value over the fronts, plus 1.
std::vector<double> reference_point(const std::vector<std::vector<ParetoPoint>>& fronts);

/// What a front search receives: the criteria, the evaluator of all of them, the budget.
struct ParetoSettings {
    std::vector<Criterion> criteria;
    CriteriaEvaluator evaluate;  ///< for the heuristics; the exact search uses the step terms
    std::uint64_t seed = 1;
    ParamValues params;  ///< resolved as for the single-objective solvers
};

/// One row of the front algorithms: exact only when every criterion is a step sum.
struct ParetoAlgorithmInfo {
    std::string id;
    std::string name;
    std::string reference;
    bool exact = false;
    std::vector<ParamSpec> params{};
    std::function<ParetoResult(const Problem&, const StopCondition&, const ParetoSettings&)> run;
};

const std::vector<ParetoAlgorithmInfo>& pareto_algorithms();
/// Throws UsageError naming the known ids.
const ParetoAlgorithmInfo& find_pareto_algorithm(const std::string& id);

ParetoAlgorithmInfo pareto_exact_info();
ParetoAlgorithmInfo nsga2_info();

}  // namespace asmplan
