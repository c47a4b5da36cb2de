// SPDX-License-Identifier: Apache-2.0
// The Pareto job: the front of a product over two to four criteria (objective/criteria.hpp),
// exact where the DP handles it, NSGA-II beyond, with its hypervolume.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "constraints/problem.hpp"
#include "objective/criteria.hpp"
#include "planning/planner.hpp"
#include "solvers/pareto.hpp"

namespace asmplan {

struct ParetoRequest {
    std::string criteria;            ///< "direction,tool": two to four of objective/criteria.hpp
    std::string algorithm = "auto";  ///< exact, nsga2 or auto (planning/defaults.hpp)
    std::uint64_t seed = 1;
    std::map<std::string, std::string> params;  ///< the front algorithm's key=value parameters
    StopCondition stop;
    /// The cell, for the cycle criterion (each sequence's task plan and cycle time).
    std::optional<ProgramRequest> program;
};

struct ParetoOutcome {
    std::string algorithm;  ///< the one that ran ("auto" resolved)
    std::string note;       ///< what "auto" chose, for the user
    std::vector<Criterion> criteria;
    ParetoResult result;
    std::vector<Metrics> metrics;   ///< of each front point's sequence, without the steps
    std::vector<double> reference;  ///< the hypervolume's reference point (the front's worst values + 1)
    double hypervolume = 0;
};

/// The values a front minimises for a feasible `sequence`, one per criterion: from its metrics,
/// and the cycle time from its program in `cell` (which a cycle criterion needs).
std::vector<double> criteria_values(const Problem& problem, const std::vector<Criterion>& criteria,
                                    const std::vector<int>& sequence, const std::optional<ProgramRequest>& cell);

/// Throws UsageError for unknown criteria or algorithms, a cycle criterion without a cell, or an
/// exact front the product or the criteria do not allow.
ParetoOutcome pareto_front(const Problem& problem, const ParetoRequest& request);

/// The JSON of `solve --pareto --json` and Python's pareto() (docs/json-output.md).
nlohmann::json to_json(const Problem& problem, const ParetoOutcome& outcome);

/// One seeded run of a heuristic front, measured against the others and the exact front.
struct ParetoRun {
    std::uint64_t seed = 0;
    std::size_t points = 0;
    double hypervolume = 0;
    double ratio = -1;                   ///< hypervolume / the exact front's; -1 when that is unknown
    std::size_t exact_points_found = 0;  ///< points of the exact front among the run's
    double seconds = 0;
};

struct ParetoComparison {
    std::vector<Criterion> criteria;
    std::string algorithm;
    std::optional<ParetoOutcome> exact;  ///< the proven front, when the product and criteria allow it
    std::string exact_note;              ///< why there is none
    std::vector<double> reference;       ///< common to every front: each criterion's worst value over all + 1
    double exact_hypervolume = -1;
    std::vector<ParetoRun> runs;
};

/// `runs` seeded runs (seed, seed + 1, ...) of the request's heuristic front algorithm, each
/// front's hypervolume against a common reference point, and the exact front's where it is
/// known (the exact front up to 64 parts, within `pareto_reference_seconds`).
ParetoComparison compare_pareto(const Problem& problem, const ParetoRequest& request, int runs);
nlohmann::json to_json(const ParetoComparison& comparison);

}  // namespace asmplan
