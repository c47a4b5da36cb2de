// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "solvers/solver.hpp"
namespace asmplan {
class IteratedLocalSearch final : public Solver {
public:
    /// Whether a solve of this problem under these weights descends with the SOP-3-exchange
    /// (travel alone, precedence alone), whose evaluations are priced moves, not sequences.
    static bool uses_exchange(const Problem& pb, const LinearWeights& w);

    SolveResult solve(const Problem&, const Objective&, const StopCondition&, const SolverSettings&,
                      Observer*) const override;
};

/// ils with its defaults and as many rounds as it may run: a time or evaluation limit ends it
/// (branch and bound's incumbent and polish).
SolverSettings without_round_limit(std::uint64_t seed);

/// Its registry row: traits, parameters, presets, paper.
SolverInfo iterated_local_search_info();

}  // namespace asmplan
