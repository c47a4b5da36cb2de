#pragma once
#include "solvers/solver.hpp"
namespace asmplan {
class IteratedLocalSearch final : public Solver {
public:
    // Whether a solve of this problem under these weights descends with the SOP-3-exchange
    // (travel alone, precedence alone), whose evaluations are priced moves, not sequences.
    static bool uses_exchange(const Problem& pb, const LinearWeights& w);

    SolveResult solve(const Problem&, const Objective&, const StopCondition&, const SolverSettings&,
                      Observer*) const override;
};
}  // namespace asmplan
