// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "solvers/solver.hpp"
namespace asmplan {
class ImprovedCuckooSearch final : public Solver {
public:
    SolveResult solve(const Problem&, const Objective&, const StopCondition&, const SolverSettings&,
                      Observer*) const override;
};

/// Its registry row: traits, parameters, presets, paper.
SolverInfo improved_cuckoo_search_info();

}  // namespace asmplan
