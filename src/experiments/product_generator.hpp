// SPDX-License-Identifier: Apache-2.0
// Random products for experiments, benchmarks and property tests: a random precedence DAG,
// candidate directions, tools and operations, stability, and optionally interference, travel
// costs and subassemblies. The same seed and options give the same product.
#pragma once

#include <cstdint>

#include "model/product.hpp"

namespace asmplan {

struct GeneratorOptions {
    int parts = 6;
    // Each pair (earlier, later) of a hidden random order is a precedence with this probability.
    double precedence_density = 0.25;
    bool interference = false;
    double interference_density = 0.2;  // probability of I_d[i][j] = 1 per direction and pair
    // Keep the hidden order feasible under interference: every part keeps one of its candidate
    // directions free of all parts before it in that order.
    bool keep_feasible = false;
    bool transition = false;  // travel costs 0..9 between every ordered pair
    bool subassemblies = false;
    int tools = 3;  // tool names T1..Tk (the first three are A, B, C)
    // Probability that a pair has a stability entry (0..2, as Mishra and Deb 2017).
    double stability_density = 1.0;
};

Product generate_product(std::uint64_t seed, const GeneratorOptions& options);

}  // namespace asmplan
