// SPDX-License-Identifier: Apache-2.0
// JSON of a product's check (issues, blocking cores) and the plan and comparison files a user
// gives back (schema in docs/json-output.md). Solver results are solvers/result_json.hpp.
#pragma once

#include <nlohmann/json.hpp>

#include "constraints/disassembly.hpp"
#include "model/validation.hpp"

namespace asmplan {

// The issues of `check`: [{severity, field, message}].
nlohmann::json validation_issues_to_json(const ValidationReport& report);

// A blocking core: [{part, needed_before, blocked: {direction: [part ids]}}], 1-based ids.
nlohmann::json blocking_core_to_json(const BlockingCore& core);

// What `--plan FILE` reads: the part ids of the "sequence" of a solve or plan JSON output, and
// its objective spec ("" when absent). Throws ParseError / ValidationError naming the field.
struct PlanFile {
    std::vector<int> sequence;
    std::string objective;
    std::vector<std::vector<int>> ranked;  ///< the K best of `solve --best K`, part ids, best first
    bool ranking_proven = false;
};
PlanFile parse_plan_file(const std::string& text, const std::string& source);

// What `--compare FILE` reads (the JSON of `compare --json`), checked field by field for
// everything the report uses, so a wrong type is a message and never an exception later.
nlohmann::json parse_comparison(const std::string& text, const std::string& source);

}  // namespace asmplan
