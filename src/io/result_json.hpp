// JSON forms of metrics and solver results (schema in docs/json-output.md).
#pragma once

#include <nlohmann/json.hpp>

#include "objective/objective.hpp"
#include "solvers/solver.hpp"

namespace asmplan {

nlohmann::json metrics_to_json(const Problem& problem, const Metrics& metrics);
nlohmann::json result_to_json(const Problem& problem, const Objective& objective, const std::string& algorithm,
                              const SolveResult& result, bool with_history);
nlohmann::json count_to_json(const Count& count);

}  // namespace asmplan
