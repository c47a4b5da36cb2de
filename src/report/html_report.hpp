// SPDX-License-Identifier: Apache-2.0
// The HTML report: one self-contained file (inline SVG and CSS, one small script for the SVG
// downloads, no network) with the product, its precedence graph, a plan's sequence as a
// timeline coloured by tool and direction with every change marked, the metrics, the cycle as
// a Gantt chart and per step, the task plan, and for comparisons the convergence curves of
// every algorithm and the table of Mishra and Deb 2017 Table 2. Every table has a CSV download,
// every chart an SVG download; the page prints on A4 landscape.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cad/cad_model.hpp"
#include "objective/objective.hpp"
#include "report/charts.hpp"
#include "solvers/solver.hpp"
#include "taskplan/cycle_time.hpp"
#include "taskplan/motion.hpp"
#include "taskplan/task_plan.hpp"

namespace asmplan {

// What the report shows, computed by the planning layer (planning/report.hpp): the report
// formats and never evaluates or plans again.
struct ReportInput {
    const Problem* problem = nullptr;  // and its product
    std::optional<std::vector<int>> sequence;  // 0-based
    std::optional<Metrics> metrics;            // of the sequence
    std::optional<Objective> objective;
    std::optional<TaskPlan> tasks;             // of a feasible sequence in a workcell
    std::optional<MotionProgram> motions;      // of the task plan, for the Gantt chart
    std::optional<CycleTime> cycle;
    std::vector<RankedSequence> ranked;        // the K best (metrics and values filled), best first
    std::string ranking;                       // what the ranking is: proven values, or sequences met
    std::optional<FrontView> front;            // a Pareto front, with the plan's point
    std::optional<nlohmann::json> comparison;  // the JSON of `asmplan compare --json --history`
    const CadAssembly* geometry = nullptr;     // the parts' meshes, for the 3D view of a CAD product
};

std::string html_report(const ReportInput& input);

}  // namespace asmplan
