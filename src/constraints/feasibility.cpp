#include "constraints/feasibility.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <unordered_set>

namespace asmplan {

namespace {

std::string explain_dead_end(const Problem& pb, PartMask assembled) {
    std::vector<int> placed;
    for (int i = 0; i < pb.n; ++i)
        if (assembled & bit_of(i)) placed.push_back(i + 1);
    std::vector<std::string> why;
    for (int i = 0; i < pb.n; ++i) {
        if (assembled & bit_of(i)) continue;
        const PartMask missing = pb.predecessors[static_cast<std::size_t>(i)] & ~assembled;
        if (missing) {
            std::vector<int> ids;
            for (int j = 0; j < pb.n; ++j)
                if (missing & bit_of(j)) ids.push_back(j + 1);
            why.push_back(fmt::format("part {} waits for {}", i + 1, fmt::join(ids, ",")));
            continue;
        }
        std::vector<std::string> blocked;
        const std::uint8_t candidates = pb.direction_mask[static_cast<std::size_t>(i)];
        for (int d = 0; d < direction_count; ++d) {
            if (!(candidates >> d & 1u)) continue;
            const PartMask hit = pb.blockers[static_cast<std::size_t>(d)][static_cast<std::size_t>(i)] & assembled;
            for (int j = 0; j < pb.n; ++j)
                if (hit & bit_of(j)) {
                    blocked.push_back(fmt::format("{} by {}", to_string(static_cast<Direction>(d)), j + 1));
                    break;
                }
        }
        why.push_back(fmt::format("part {} collides along every candidate direction ({})", i + 1,
                                  fmt::join(blocked, ", ")));
    }
    return fmt::format("no feasible sequence: after assembling {{{}}} no remaining part can be "
                       "added: {}",
                       fmt::join(placed, ","), fmt::join(why, "; "));
}

}  // namespace

FeasibilityReport find_feasible_sequence(const Problem& pb, std::size_t state_budget) {
    std::unordered_set<PartMask> dead;
    std::vector<int> sequence;
    PartMask deepest = 0;
    int deepest_size = -1;
    // Iterative DFS with explicit choice cursors, so deep products cannot overflow the stack.
    std::vector<int> cursor{0};
    PartMask assembled = 0;
    while (!cursor.empty()) {
        if (assembled == pb.all) return {sequence, {}};
        int& next = cursor.back();
        bool advanced = false;
        while (next < pb.n) {
            const int p = next++;
            if (assembled & bit_of(p)) continue;
            if (!pb.insertion_directions(p, assembled)) continue;
            const PartMask after = assembled | bit_of(p);
            if (dead.count(after)) continue;
            sequence.push_back(p);
            assembled = after;
            cursor.push_back(0);
            advanced = true;
            break;
        }
        if (advanced) continue;
        if (popcount(assembled) > deepest_size) {
            deepest_size = popcount(assembled);
            deepest = assembled;
        }
        dead.insert(assembled);
        if (dead.size() > state_budget)
            return {std::nullopt,
                    fmt::format("feasibility not decided: the search met {} dead ends (its budget) without finding a feasible "
                                "sequence or proving there is none",
                                state_budget),
                    false};
        cursor.pop_back();
        if (!sequence.empty()) {
            assembled &= ~bit_of(sequence.back());
            sequence.pop_back();
        }
    }
    return {std::nullopt, explain_dead_end(pb, deepest)};
}

}  // namespace asmplan
