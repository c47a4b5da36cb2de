// SPDX-License-Identifier: Apache-2.0
// Random products for property tests: the library's generator (experiments/product_generator).
#pragma once

#include <algorithm>
#include <cstdlib>

#include "experiments/product_generator.hpp"

namespace asmplan::testing {

// The sanitizer run (CMakePresets.json's asan test preset sets ASMPLAN_SANITIZER_SUBSET) checks
// the same properties on a quarter of the random cases: the instrumented code runs ten times
// slower, and the Release run checks them all.
inline bool sanitizer_subset() { return std::getenv("ASMPLAN_SANITIZER_SUBSET") != nullptr; }
inline int random_cases(int full) { return sanitizer_subset() ? std::max(1, full / 4) : full; }

using RandomProductOptions = GeneratorOptions;

inline Product random_product(std::uint64_t seed, const RandomProductOptions& options) {
    return generate_product(seed, options);
}

}  // namespace asmplan::testing
