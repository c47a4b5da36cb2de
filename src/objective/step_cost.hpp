// The cost of appending one part to a feasible prefix, under an objective's LinearWeights.
// Shared by the exact solver (its DP transition) and the constructive heuristics (greedy
// choice of the next part, the ant colony's heuristic information).
#pragma once

#include <optional>

#include "constraints/problem.hpp"
#include "objective/metrics.hpp"
#include "objective/objective.hpp"

namespace asmplan {

// What the future cost of a prefix depends on (see objective/metrics.hpp for the run rule).
struct PrefixState {
    PartMask assembled = 0;
    int last = -1;
    std::uint8_t dir_run = 0;
    std::uint64_t tool_run = 0;
};

struct Appended {
    PrefixState state;
    double cost = 0;  // the step's cost (for the first part: the base term)
    bool direction_change = false;
    bool tool_change = false;
};

// nullopt when `next` cannot be added to `from` (precedence or collision).
inline std::optional<Appended> append(const Problem& pb, const LinearWeights& w, const PrefixState& from, int next) {
    const std::uint8_t dirs = pb.insertion_directions(next, from.assembled);
    if (!dirs) return std::nullopt;
    const auto ni = static_cast<std::size_t>(next);
    Appended a;
    a.state.assembled = from.assembled | bit_of(next);
    a.state.last = next;
    if (from.last < 0) {
        a.state.dir_run = dirs;
        a.state.tool_run = pb.tool_mask[ni];
        a.cost = next == pb.base ? -w.base_first : 0.0;
        return a;
    }
    const auto li = static_cast<std::size_t>(from.last);
    a.state.dir_run = from.dir_run;
    a.state.tool_run = from.tool_run;
    a.direction_change = advance_run(a.state.dir_run, dirs);
    a.tool_change = advance_run(a.state.tool_run, pb.tool_mask[ni]);
    a.cost = w.direction * a.direction_change + w.tool * a.tool_change +
             w.operation * (pb.operation[li] != pb.operation[ni]) - w.stability * pb.stability[li][ni] +
             w.transition * pb.transition[li][ni];
    if (w.separation != 0 && !pb.subassembly_mask.empty()) a.cost += w.separation * pb.separation(from.last, next, from.assembled);
    return a;
}

}  // namespace asmplan
