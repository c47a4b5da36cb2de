// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "solvers/solver.hpp"
namespace asmplan {
class SimulatedAnnealing final : public Solver {
public:
    SolveResult solve(const Problem&, const Objective&, const StopCondition&, const SolverSettings&,
                      Observer*) const override;
};

/// Its registry row: traits, parameters, presets, paper.
SolverInfo simulated_annealing_info();

}  // namespace asmplan
