// SPDX-License-Identifier: Apache-2.0
#include "solvers/solver.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace asmplan {

std::string_view to_string(Status s) {
    switch (s) {
        case Status::Optimal: return "optimal";
        case Status::Feasible: return "feasible";
        case Status::Timeout: return "timeout";
        case Status::Infeasible: return "infeasible";
        case Status::Stopped: return "stopped";
    }
    return "unknown";
}

double SolverSettings::value(const ParamSpec& spec) const {
    const auto it = params.find(spec.name);
    if (it == params.end()) throw std::logic_error("solver parameter '" + spec.name + "' was not declared in its row");
    return it->second;
}

void finish_result(SolveResult& result, const Problem& problem, const Objective& objective) {
    if (result.best.empty()) return;
    result.metrics = evaluate(problem, result.best, true);
    result.value = objective.value(result.metrics);
    result.cost = objective.cost(result.metrics);
    for (RankedSequence& ranked : result.ranked) {
        ranked.metrics = evaluate(problem, ranked.sequence);
        ranked.value = objective.value(ranked.metrics);
        ranked.cost = objective.cost(ranked.metrics);
    }
}

void BestSequences::offer(const std::vector<int>& sequence, double cost) {
    if (capacity_ == 0 || !std::isfinite(cost) || cost >= threshold()) return;
    for (const auto& [kept_cost, kept] : kept_)
        if (kept == sequence) return;
    const auto at = std::upper_bound(kept_.begin(), kept_.end(), cost, [](double c, const auto& e) { return c < e.first; });
    kept_.insert(at, {cost, sequence});
    if (kept_.size() > capacity_) kept_.pop_back();
}

double BestSequences::threshold() const {
    return kept_.size() < capacity_ ? std::numeric_limits<double>::infinity() : kept_.back().first;
}

std::vector<RankedSequence> BestSequences::ranking() const {
    std::vector<RankedSequence> out;
    for (const auto& [cost, sequence] : kept_) out.push_back(RankedSequence{sequence, {}, cost, 0});
    return out;
}

}  // namespace asmplan
