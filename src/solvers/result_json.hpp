// SPDX-License-Identifier: Apache-2.0
// JSON forms of metrics and solver results, beside the types they write (schema in
// docs/json-output.md). Every face prints these through the planning layer.
#pragma once

#include <nlohmann/json.hpp>

#include "objective/objective.hpp"
#include "solvers/solver.hpp"

namespace asmplan {

/// The metrics of one sequence, with its steps (part, direction, tool, the changes it makes).
nlohmann::json metrics_to_json(const Problem& problem, const Metrics& metrics);
/// One run: status, sequence (1-based ids), value and cost, metrics, counts, the exact summary,
/// and the convergence history when asked.
nlohmann::json result_to_json(const Problem& problem, const Objective& objective, const std::string& algorithm,
                              const SolveResult& result, bool with_history);
/// An exact count: a number while it fits 64 bits, a decimal string beyond.
nlohmann::json count_to_json(const Count& count);

}  // namespace asmplan
