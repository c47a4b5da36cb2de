// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <functional>

#include "solvers/run_tracker.hpp"
#include "solvers/solver.hpp"
namespace asmplan {

class CuckooSearch final : public Solver {
public:
    SolveResult solve(const Problem&, const Objective&, const StopCondition&, const SolverSettings&,
                      Observer*) const override;
};

/// The discrete cuckoo search loop of Mishra and Deb 2017, from the given initial nests; shared with the
/// improved cuckoo search of Murali et al. 2018, which differs only in its initial nests.
SolveResult cuckoo_search_from(const Problem& pb, const SolverSettings& settings, Rng& rng, RunTracker& tracker,
                               std::vector<std::vector<int>> nests, std::vector<double> costs);

// The parameters of that loop, which both solvers declare.
namespace cuckoo_parameters {
extern const ParamSpec nests, iterations, p_w, p, alpha, beta, levy, polish_every;
}  // namespace cuckoo_parameters

/// Its registry row: traits, parameters, presets, paper.
SolverInfo cuckoo_search_info();

/// A Levy-distributed step (Mantegna's algorithm with exponent beta), as in Yang and Deb 2010.
double levy_step(double beta, Rng& rng);

}  // namespace asmplan
