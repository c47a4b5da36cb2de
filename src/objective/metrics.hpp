// SPDX-License-Identifier: Apache-2.0
// The counts of the papers over one assembly sequence, with the best tool and direction choice
// for every step.
//
// When a part has several candidate directions or tools, the fewest changes along a fixed
// sequence are found greedily: keep the running intersection of the candidate sets and count a
// change only when it becomes empty. Each maximal run then shares one choice, and no choice
// gives fewer changes (a run can only be cut shorter by any other choice). Directions and tools
// are independent, so the minimum of any non-negative weighted sum of their counts is reached
// by both minima at once.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "constraints/problem.hpp"

namespace asmplan {

struct StepChoice {
    int part = 0;             // 1-based id
    Direction direction = Direction::PlusX;
    std::uint8_t free_directions = 0;  // the collision-free directions at this step
    int tool = -1;            // index into Problem::tool_names, -1 when the part has no tool data
    bool feasible = true;     // precedence satisfied and a collision-free direction exists
    int missing_predecessors = 0;
    bool direction_change = false;
    bool tool_change = false;
    bool operation_change = false;
};

struct Metrics {
    int n = 0;
    int direction_changes = 0;   // n_d
    int tool_changes = 0;        // n_t
    int operation_changes = 0;   // n_l
    int stability_index = 0;     // SI = sum of SM[s_k][s_k+1]
    int base_first = 0;          // B
    int violations = 0;          // FV: missing predecessors summed over positions, plus steps
                                 // with no collision-free direction
    int feasible_prefix = 0;     // N_p: the longest feasible prefix
    int separations = 0;         // G: steps that leave a subassembly unfinished (Song et al. 2014)
    double travel = 0.0;         // sum of transition costs between consecutive parts
    bool feasible = false;
    std::vector<StepChoice> steps;  // filled when asked for
};

// `sequence` holds 0-based part indices and must be a permutation of 0..n-1.
Metrics evaluate(const Problem& problem, const std::vector<int>& sequence, bool with_steps = false);

// The greedy run rule shared by the evaluator and the exact solver: given the running
// intersection `current` (0 at the start) and the next step's candidates, returns the new
// intersection and whether a change happened.
template <typename Mask>
inline bool advance_run(Mask& current, Mask candidates) {
    const Mask both = current & candidates;
    if (current != 0 && both != 0) {
        current = both;
        return false;
    }
    const bool change = current != 0;
    current = candidates;
    return change;
}

}  // namespace asmplan
