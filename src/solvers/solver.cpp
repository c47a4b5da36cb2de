#include "solvers/solver.hpp"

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
}

}  // namespace asmplan
