// SPDX-License-Identifier: Apache-2.0
#include "objective/criteria.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>

#include "util/errors.hpp"
#include "util/suggest.hpp"

namespace asmplan {

const std::vector<CriterionInfo>& criteria() {
    static const std::vector<CriterionInfo> rows{
        {Criterion::Direction, "direction", "direction changes n_d (fewest)", true},
        {Criterion::Tool, "tool", "tool changes n_t (fewest)", true},
        {Criterion::Operation, "operation", "operation-type changes n_l (fewest)", true},
        {Criterion::Stability, "stability", "stability index SI (largest; minimised as -SI)", true},
        {Criterion::Travel, "travel", "sum of the transition costs between consecutive parts (least)", true},
        {Criterion::Cycle, "cycle", "the cycle time in the workcell, in seconds (least; needs a workcell, heuristic front only)",
         false},
    };
    return rows;
}

std::string describe_criteria() {
    std::vector<std::string> names;
    for (const auto& row : criteria()) names.push_back(row.name);
    return fmt::format("{}", fmt::join(names, ", "));
}

const CriterionInfo& criterion_info(Criterion c) {
    for (const auto& row : criteria())
        if (row.criterion == c) return row;
    throw std::logic_error("criterion without a row");
}

std::vector<Criterion> parse_criteria(const std::string& text) {
    std::vector<std::string> names;
    for (const auto& row : criteria()) names.push_back(row.name);
    std::vector<Criterion> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string name = text.substr(start, comma - start);
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end())
            throw UsageError(fmt::format("pareto: unknown criterion '{}'{} (criteria: {})", name, did_you_mean(name, names),
                                         fmt::join(names, ", ")));
        const Criterion c = criteria()[static_cast<std::size_t>(it - names.begin())].criterion;
        if (std::find(out.begin(), out.end(), c) != out.end())
            throw UsageError(fmt::format("pareto: criterion '{}' given twice", name));
        out.push_back(c);
        start = comma + 1;
    }
    if (out.size() < 2 || out.size() > 4)
        throw UsageError(fmt::format("pareto: give two to four criteria separated by commas; got {}", out.size()));
    return out;
}

double criterion_value(Criterion c, const Metrics& m) {
    switch (c) {
        case Criterion::Direction: return m.direction_changes;
        case Criterion::Tool: return m.tool_changes;
        case Criterion::Operation: return m.operation_changes;
        case Criterion::Stability: return -m.stability_index;
        case Criterion::Travel: return m.travel;
        case Criterion::Cycle: break;
    }
    throw std::logic_error("the cycle time is measured in the cell, not from the metrics");
}

double shown_value(Criterion c, double minimised) { return c == Criterion::Stability ? 0.0 - minimised : minimised; }

}  // namespace asmplan
