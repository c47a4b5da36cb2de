// SPDX-License-Identifier: Apache-2.0
// The HTML report of a product, a plan and a comparison: the planning layer computes what the
// report shows (metrics, task plan, cycle time) once, and report/html_report formats it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cad/cad_model.hpp"
#include "constraints/problem.hpp"
#include "model/workcell.hpp"
#include "io/product_store.hpp"
#include "planning/pareto.hpp"
#include "report/charts.hpp"
#include "planning/planner.hpp"

namespace asmplan {

struct ReportRequest {
    /// The sequence to show (0-based); none: what `solve` finds with the automatic algorithm
    /// (planning/defaults.hpp), unless a comparison is given.
    std::optional<std::vector<int>> sequence;
    std::string objective;                        ///< empty: the automatic objective
    std::optional<Workcell> workcell;             ///< for the task plan and cycle time
    std::optional<nlohmann::json> comparison;     ///< the JSON of `compare --json --history`
    std::shared_ptr<const CadAssembly> geometry;  ///< a CAD product's meshes: the report shows it in 3D
    /// The K best sequences to show (0-based, best first), as `solve --best K` ranked them; when
    /// the report solves itself (no sequence given), best_count > 1 ranks them.
    std::vector<std::vector<int>> ranked;
    bool ranking_proven = false;
    int best_count = 1;
    /// Criteria of a Pareto front to show beside the plan ("direction,tool"; empty: none), found
    /// with the automatic front algorithm (planning/defaults.hpp).
    std::string pareto;
};

std::string report_html(const Problem& problem, const ReportRequest& request);

/// A front as the report shows it, with the point of the plan's sequence when one is given.
FrontView front_view(const Problem& problem, const ParetoOutcome& outcome, const std::optional<std::vector<int>>& plan,
                     const std::optional<ProgramRequest>& cell);

/// What a result's ranking is, in words: proven values, values met before a stop, or the
/// distinct sequences a heuristic met (the report and the command line say the same).
std::string describe_ranking(bool exact, bool proven);

/// The report of a finished plan: its sequence, task plan and cycle time as planned.
std::string report_html(const PlanResult& plan, const std::optional<nlohmann::json>& comparison = std::nullopt);

/// Saved plans of one product side by side (the server's /compare): algorithm, objective,
/// value, status, seed, the changes, the stability index, the sequence, and each one's timeline.
std::string saved_plans_html(const std::string& product_name, const Problem& problem, const std::vector<SavedPlan>& plans);

}  // namespace asmplan
