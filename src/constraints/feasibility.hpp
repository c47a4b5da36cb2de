// SPDX-License-Identifier: Apache-2.0
// Whether any feasible sequence exists, and why not when none does: decided exactly, in
// polynomial time, by greedy disassembly (constraints/disassembly.hpp). Every constraint of the
// model is monotone under removal, so no search and no budget is needed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "constraints/disassembly.hpp"
#include "constraints/problem.hpp"

namespace asmplan {

struct FeasibilityReport {
    std::optional<std::vector<int>> witness;  // a feasible sequence (0-based), when one exists
    BlockingCore core;                        // when none exists: a minimal set of parts that block each other
    std::string reason;                       // when none exists: the core, explained
};

FeasibilityReport find_feasible_sequence(const Problem& problem);

// The reason of a blocking core in words, with 1-based part ids: what holds each part.
std::string explain_core(const BlockingCore& core);

// find_feasible_sequence's witness, found once per problem (thread-safe) and cached in it;
// std::nullopt when there is none.
const std::optional<std::vector<int>>& find_witness(const Problem& problem);
// Records a witness found elsewhere (the planner's check), so none is computed again.
void remember_witness(const Problem& problem, const std::vector<int>& witness);

}  // namespace asmplan
