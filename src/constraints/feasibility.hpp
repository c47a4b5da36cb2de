// Whether any feasible sequence exists, and why not when none does.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "constraints/problem.hpp"

namespace asmplan {

struct FeasibilityReport {
    std::optional<std::vector<int>> witness;  // a feasible sequence (0-based), when one exists
    std::string reason;                       // when none exists: the deepest dead end, explained
};

// Depth-first search over assembled sets with memoised dead ends; exact for n <= 64.
FeasibilityReport find_feasible_sequence(const Problem& problem);

}  // namespace asmplan
