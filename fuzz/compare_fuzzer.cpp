// SPDX-License-Identifier: Apache-2.0
// The --compare file reader, and the report's convergence chart drawn from what it accepts.
#include "fuzz_input.hpp"
#include "io/result_json.hpp"
#include "report/charts.hpp"

ASMPLAN_FUZZ_TARGET({
    const nlohmann::json comparison = asmplan::parse_comparison(text, "fuzz.json");
    asmplan::convergence_svg(comparison);
})
