// SPDX-License-Identifier: Apache-2.0
// The state of a sequence being built part by part, kept up to date in time proportional to the
// relations of the part added: which parts are placed, which have all their predecessors placed
// (ready), and along which candidate directions each part is still free of the placed ones.
//
// The constraint tests of Problem cost a pass over the sets' words per test; a construction that
// asks "what can go next" at every one of n steps would pay O(n^2 / 64) per step, which on a
// product of thousands of parts dominates everything else. Directions only close as parts are
// placed (a collision never goes away), so each placement only clears bits.
#pragma once

#include <cstdint>
#include <vector>

#include "constraints/problem.hpp"

namespace asmplan {

class Frontier {
public:
    explicit Frontier(const Problem& pb);

    const PartSet& assembled() const { return assembled_; }
    int placed() const { return placed_; }
    // Parts not placed whose predecessors are all placed, in index order by for_each.
    const PartSet& ready() const { return ready_; }
    // The candidate directions of p not blocked by a placed part.
    std::uint8_t free_directions(int p) const { return free_[static_cast<std::size_t>(p)]; }
    // The directions p may be added along now, or 0.
    std::uint8_t insertion_directions(int p) const { return ready_.contains(p) ? free_directions(p) : std::uint8_t{0}; }
    int missing_predecessors(int p) const { return missing_[static_cast<std::size_t>(p)]; }
    // The parts not placed that collide along every candidate direction already: while there is
    // one, no completion of this prefix is feasible.
    int stuck() const { return stuck_; }
    // Whether placing p next leaves every other part not placed at least one free direction.
    bool leaves_all_free(int p) const;

    // Places p; p need not be insertable (an evaluation counts what it violates).
    void add(int p);

private:
    const Problem* pb_;
    PartSet assembled_;
    PartSet ready_;
    std::vector<int> missing_;
    std::vector<std::uint8_t> free_;
    int placed_ = 0;
    int stuck_ = 0;
};

// Whether `sequence` (0-based) is a permutation that can be built step by step: a cheap
// constraint check that solvers do not count as an objective evaluation.
bool is_feasible(const Problem& pb, const std::vector<int>& sequence);

}  // namespace asmplan
