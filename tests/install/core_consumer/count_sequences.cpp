// SPDX-License-Identifier: Apache-2.0
// A product built in code, solved exactly through asmplan::core: a base and three parts that
// each need the base first and nothing else, so 3! = 6 sequences are feasible, and with one
// tool and one direction for all every one of them is optimal (no change at all).
#include <iostream>

#include "constraints/problem.hpp"
#include "model/product.hpp"
#include "model/validation.hpp"
#include "objective/objective.hpp"
#include "solvers/registry.hpp"

int main() {
    using namespace asmplan;
    Product product;
    product.name = "four_blocks";
    for (int id = 1; id <= 4; ++id) {
        Part part;
        part.id = id;
        part.name = "block" + std::to_string(id);
        part.base = id == 1;
        part.tools = {"gripper"};
        part.directions = {Direction::MinusZ};
        product.parts.push_back(part);
    }
    // PM[i][j] = 1: part j before part i (docs/product-format.md).
    product.precedence = IntMatrix(4, std::vector<int>(4, 0));
    for (std::size_t i = 1; i < 4; ++i) product.precedence[i][0] = 1;
    product.stability = IntMatrix(4, std::vector<int>(4, 0));  // no stability data: the objective counts changes only
    try {
        require_valid(product);
        const Problem problem = compile_problem(product);
        SolverOptions options;
        options.max_solutions = 10;
        const SolveResult result = run_solver("exact", problem, make_objective("lakshman", problem), StopCondition{}, options);
        std::cout << "status " << to_string(result.status) << "\n"
                  << "feasible " << result.exact->feasible_sequences.to_string() << "\n"
                  << "optimal " << result.exact->optimal_sequences.to_string() << "\n"
                  << "first " << result.best.front() + 1 << "\n";
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
    return 0;
}
