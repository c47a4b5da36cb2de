// SPDX-License-Identifier: Apache-2.0
// The Metropolis rule and the adaptive initial temperature shared by sa and gsa.
#pragma once

#include <cmath>

#include "solvers/operators.hpp"

namespace asmplan::annealing {

inline bool accept(double delta, double temperature, Rng& rng) {
    if (delta <= 0) return true;
    if (temperature <= 0) return false;
    return std::uniform_real_distribution<double>(0, 1)(rng) < std::exp(-delta / temperature);
}

/// A temperature at which an average uphill move of random feasible neighbours of `seq` is
/// accepted with probability 1/2; uses `samples` evaluations. Objectives differ in scale by
/// orders of magnitude (lakshman's 0.0005 per change against shan's tens), so a fixed T0 cannot
/// serve them all.
inline double adaptive_temperature(const Problem& pb, RunTracker& tracker, const std::vector<int>& seq, double cost,
                                   Rng& rng, int samples) {
    double uphill = 0;
    int count = 0;
    for (int k = 0; k < samples && !tracker.should_stop(); ++k) {
        std::vector<int> trial = seq;
        ops::random_feasible_move(pb, trial, rng);
        const double d = tracker.evaluate(trial) - cost;
        if (d > 0) {
            uphill += d;
            ++count;
        }
    }
    return count ? uphill / count / std::log(2.0) : 1.0;
}

}  // namespace asmplan::annealing
