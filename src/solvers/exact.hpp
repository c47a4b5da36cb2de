// SPDX-License-Identifier: Apache-2.0
// Exact solver: dynamic programming over feasible partial sequences.
#pragma once

#include "solvers/solver.hpp"

namespace asmplan {

/// The DP's states keep their set in one 64-bit word.
inline constexpr int exact_max_parts = 64;

class ExactSolver final : public Solver {
public:
    SolveResult solve(const Problem& problem, const Objective& objective, const StopCondition& stop,
                      const SolverSettings& settings, Observer* observer) const override;
};

/// Its registry row: traits, parameters, presets, paper.
SolverInfo exact_info();

}  // namespace asmplan
