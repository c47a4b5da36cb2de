// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "solvers/solver.hpp"
namespace asmplan {
class ShellAntColony final : public Solver {
public:
    SolveResult solve(const Problem&, const Objective&, const StopCondition&, const SolverSettings&,
                      Observer*) const override;
};
/// The relation guidance factor rc of Song et al. 2014 equation 4 for a cell's (l, n).
double relation_guidance(int l, int n);

/// Its registry row: traits, parameters, presets, paper.
SolverInfo shell_ant_colony_info();

}  // namespace asmplan
