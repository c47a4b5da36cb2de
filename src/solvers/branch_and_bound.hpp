// SPDX-License-Identifier: Apache-2.0
// Exact solver for larger products: branch and bound with admissible bounds, dominance and a
// memory budget (solvers/branch_and_bound.cpp).
#pragma once

#include "solvers/solver.hpp"

namespace asmplan {

class BranchAndBound final : public Solver {
public:
    SolveResult solve(const Problem& problem, const Objective& objective, const StopCondition& stop,
                      const SolverSettings& settings, Observer* observer) const override;
};

/// Its registry row: traits, parameters, presets, paper.
SolverInfo branch_and_bound_info();

}  // namespace asmplan
