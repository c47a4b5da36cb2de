// SPDX-License-Identifier: Apache-2.0
// The cost of appending one part to a feasible prefix, under an objective's LinearWeights.
// Shared by the exact solver (its DP transition) and the constructive heuristics (greedy
// choice of the next part, the ant colony's heuristic information).
#pragma once

#include <optional>
#include <utility>

#include "constraints/problem.hpp"
#include "objective/metrics.hpp"
#include "objective/objective.hpp"

namespace asmplan {

// What the future cost of a prefix depends on besides its set (see objective/metrics.hpp for
// the run rule).
struct RunState {
    int last = -1;
    std::uint8_t dir_run = 0;
    std::uint64_t tool_run = 0;
};

struct StepOutcome {
    RunState after;
    double cost = 0;  // the step's cost (for the first part: the base term)
    bool direction_change = false;
    bool tool_change = false;
};

// The cost of appending `next`, which can go in along `dirs` (not 0), after `from`; `assembled`
// holds the parts placed before `next` (it matters for subassembly separations only).
template <class Set>
StepOutcome step_after(const Problem& pb, const LinearWeights& w, const RunState& from, int next, std::uint8_t dirs,
                       const Set& assembled) {
    const auto ni = static_cast<std::size_t>(next);
    StepOutcome a;
    a.after.last = next;
    if (from.last < 0) {
        a.after.dir_run = dirs;
        a.after.tool_run = pb.tool_mask[ni];
        a.cost = next == pb.base ? -w.base_first : 0.0;
        return a;
    }
    const auto li = static_cast<std::size_t>(from.last);
    a.after.dir_run = from.dir_run;
    a.after.tool_run = from.tool_run;
    a.direction_change = advance_run(a.after.dir_run, dirs);
    a.tool_change = advance_run(a.after.tool_run, pb.tool_mask[ni]);
    a.cost = w.direction * a.direction_change + w.tool * a.tool_change +
             w.operation * (pb.operation[li] != pb.operation[ni]) - w.stability * pb.stability[li][ni] +
             w.transition * pb.transition[li][ni];
    if (w.separation != 0 && !pb.subassembly_mask.empty()) a.cost += w.separation * pb.separation(from.last, next, assembled);
    return a;
}

// A prefix: its set and its run state.
template <class Set>
struct PrefixStateOf {
    Set assembled;
    RunState run;
};

// The prefix after appending `next` and the step's cost, or nullopt when `next` cannot be added
// to `from` (precedence or collision).
template <class Set>
std::optional<std::pair<PrefixStateOf<Set>, StepOutcome>> append(const Problem& pb, const LinearWeights& w,
                                                                 const PrefixStateOf<Set>& from, int next) {
    const std::uint8_t dirs = pb.insertion_directions(next, from.assembled);
    if (!dirs) return std::nullopt;
    const StepOutcome step = step_after(pb, w, from.run, next, dirs, from.assembled);
    PrefixStateOf<Set> to{from.assembled, step.after};
    set_insert(to.assembled, next);
    return std::make_pair(std::move(to), step);
}

}  // namespace asmplan
