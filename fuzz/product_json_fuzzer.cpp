// The product reader, and what every command does next with an accepted product: compile it
// and look for a feasible sequence (with a small budget).
#include "constraints/feasibility.hpp"
#include "constraints/problem.hpp"
#include "fuzz_input.hpp"
#include "io/product_json.hpp"
#include "objective/metrics.hpp"

ASMPLAN_FUZZ_TARGET({
    const asmplan::Product product = asmplan::parse_product(text, "fuzz.json", "/nonexistent-asmplan-fuzz");
    const asmplan::Problem problem = asmplan::compile_problem(product);
    const auto feasible = asmplan::find_feasible_sequence(problem, 20000);
    if (feasible.witness) asmplan::evaluate(problem, *feasible.witness, true);
})
