// The HTML report: one self-contained file (inline SVG and CSS, no script, no network) with the
// product, its precedence graph, a plan's sequence as a timeline coloured by tool and direction
// with every change marked, the metrics, the task plan and cycle time, and for comparisons the
// convergence curves of every algorithm and the table of seeds/000 Table 2.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "objective/objective.hpp"
#include "taskplan/workcell.hpp"

namespace asmplan {

struct ReportInput {
    const Product* product = nullptr;
    const Problem* problem = nullptr;
    std::optional<std::vector<int>> sequence;  // 0-based
    std::optional<Objective> objective;
    std::optional<Workcell> workcell;
    std::optional<nlohmann::json> comparison;  // the JSON of `asmplan compare --json --history`
};

std::string html_report(const ReportInput& input);

// The SVG pieces, for tests and other pages.
std::string timeline_svg(const Problem& problem, const Metrics& metrics);
std::string convergence_svg(const nlohmann::json& comparison);

}  // namespace asmplan
