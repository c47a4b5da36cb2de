#pragma once
#include "solvers/solver.hpp"
namespace asmplan {
class ShellAntColony final : public Solver {
public:
    SolveResult solve(const Problem&, const Objective&, const StopCondition&, const SolverSettings&,
                      Observer*) const override;
};
// The relation guidance factor rc of seeds/002 equation 4 for a cell's (l, n).
double relation_guidance(int l, int n);
}  // namespace asmplan
