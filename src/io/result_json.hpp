// JSON forms of metrics and solver results (schema in docs/json-output.md).
#pragma once

#include <nlohmann/json.hpp>

#include "constraints/disassembly.hpp"
#include "model/validation.hpp"
#include "objective/objective.hpp"
#include "solvers/solver.hpp"

namespace asmplan {

nlohmann::json metrics_to_json(const Problem& problem, const Metrics& metrics);
nlohmann::json result_to_json(const Problem& problem, const Objective& objective, const std::string& algorithm,
                              const SolveResult& result, bool with_history);
nlohmann::json count_to_json(const Count& count);

// The issues of `check`: [{severity, field, message}].
nlohmann::json validation_issues_to_json(const ValidationReport& report);

// A blocking core: [{part, needed_before, blocked: {direction: [part ids]}}], 1-based ids.
nlohmann::json blocking_core_to_json(const BlockingCore& core);

// What `--plan FILE` reads: the part ids of the "sequence" of a solve or plan JSON output, and
// its objective spec ("" when absent). Throws ParseError / ValidationError naming the field.
struct PlanFile {
    std::vector<int> sequence;
    std::string objective;
};
PlanFile parse_plan_file(const std::string& text, const std::string& source);

// What `--compare FILE` reads (the JSON of `compare --json`), checked field by field for
// everything the report uses, so a wrong type is a message and never an exception later.
nlohmann::json parse_comparison(const std::string& text, const std::string& source);

}  // namespace asmplan
