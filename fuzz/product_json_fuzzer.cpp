// SPDX-License-Identifier: Apache-2.0
// The product reader, and what every command does next with an accepted product: compile it
// and decide feasibility (greedy disassembly): a witness that is feasible, or a nonempty core.
#include "constraints/feasibility.hpp"
#include "constraints/frontier.hpp"
#include "constraints/problem.hpp"
#include "fuzz_input.hpp"
#include "io/product_json.hpp"
#include "objective/metrics.hpp"

ASMPLAN_FUZZ_TARGET({
    const asmplan::Product product = asmplan::parse_product(text, "fuzz.json", "/nonexistent-asmplan-fuzz");
    const asmplan::Problem problem = asmplan::compile_problem(product);
    const auto feasible = asmplan::find_feasible_sequence(problem);
    if (feasible.witness) {
        if (!asmplan::is_feasible(problem, *feasible.witness)) __builtin_trap();
        asmplan::evaluate(problem, *feasible.witness, true);
    } else if (feasible.core.empty()) {
        __builtin_trap();
    }
})
