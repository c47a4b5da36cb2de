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
    bool decided = true;                      // false: the budget ran out before an answer
};

// The dead ends the search may remember (about 40 bytes each) before it gives up undecided.
inline constexpr std::size_t feasibility_state_budget = 2'000'000;

// Depth-first search over assembled sets with memoised dead ends; exact for n <= 64 within
// `state_budget` remembered dead ends, else undecided (witness empty, decided false).
FeasibilityReport find_feasible_sequence(const Problem& problem, std::size_t state_budget = feasibility_state_budget);

}  // namespace asmplan
