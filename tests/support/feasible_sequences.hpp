// SPDX-License-Identifier: Apache-2.0
// Every feasible sequence of a product, for the brute forces the exact methods are checked
// against: a depth-first enumeration over the model's own rule (a part may go in when its
// predecessors are in and one of its candidate directions is free of the parts placed).
#pragma once

#include <functional>
#include <vector>

#include "constraints/problem.hpp"

namespace asmplan::testing {

inline void for_each_feasible_sequence(const Problem& pb, const std::function<void(const std::vector<int>&)>& visit) {
    std::vector<int> sequence;
    PartSet assembled = pb.empty_set();
    const std::function<void()> extend = [&] {
        if (static_cast<int>(sequence.size()) == pb.n) {
            visit(sequence);
            return;
        }
        for (int p = 0; p < pb.n; ++p) {
            if (assembled.contains(p) || !pb.insertion_directions(p, assembled)) continue;
            sequence.push_back(p);
            assembled.insert(p);
            extend();
            assembled.erase(p);
            sequence.pop_back();
        }
    };
    extend();
}

}  // namespace asmplan::testing
