// SPDX-License-Identifier: Apache-2.0
#include "constraints/disassembly.hpp"

#include <algorithm>
#include <queue>

namespace asmplan {

Disassembly disassemble(const Problem& pb, const PartSet& fixed, const PartSet& universe) {
    const auto n = static_cast<std::size_t>(pb.n);
    PartSet in_place = universe;
    // For each part that may be taken out: how many parts still in place need it first, and per
    // candidate direction how many parts still in place it collides with along it.
    std::vector<int> needed_by(n, 0);
    std::vector<std::array<int, direction_count>> blocked(n);
    std::vector<char> movable(n, 0), queued(n, 0);
    // The highest index first, so that the completion (the removals reversed) tends to follow
    // the parts' numbering where the constraints leave the order free.
    std::priority_queue<int> removable;
    auto free_now = [&](std::size_t p) {
        if (needed_by[p] != 0) return false;
        const std::uint8_t mask = pb.direction_mask[p];
        for (int d = 0; d < direction_count; ++d)
            if ((mask >> d & 1u) && blocked[p][static_cast<std::size_t>(d)] == 0) return true;
        return false;
    };
    universe.for_each([&](int part) {
        const auto p = static_cast<std::size_t>(part);
        if (fixed.contains(part)) return;
        movable[p] = 1;
        for (int s : pb.successors[p])
            if (universe.contains(s)) ++needed_by[p];
        if (pb.has_interference)
            for (int d = 0; d < direction_count; ++d) {
                if (!(pb.direction_mask[p] >> d & 1u)) continue;
                const PartSet& hits = pb.blockers[static_cast<std::size_t>(d)][p];
                blocked[p][static_cast<std::size_t>(d)] = hits.count() - hits.count_outside(universe) - (hits.contains(part) ? 1 : 0);
            }
    });
    for (std::size_t p = 0; p < n; ++p)
        if (movable[p] && free_now(p)) {
            queued[p] = 1;
            removable.push(static_cast<int>(p));
        }
    std::vector<int> removed;
    auto offer = [&](std::size_t p) {
        if (movable[p] && !queued[p] && free_now(p)) {
            queued[p] = 1;
            removable.push(static_cast<int>(p));
        }
    };
    while (!removable.empty()) {
        const int q = removable.top();
        removable.pop();
        removed.push_back(q);
        in_place.erase(q);
        pb.predecessors[static_cast<std::size_t>(q)].for_each([&](int p) {
            const auto pi = static_cast<std::size_t>(p);
            if (!movable[pi] || queued[pi]) return;
            --needed_by[pi];
            offer(pi);
        });
        for (const auto& [part, directions] : pb.obstructs[static_cast<std::size_t>(q)]) {
            const auto pi = static_cast<std::size_t>(part);
            if (part == q || !movable[pi] || queued[pi]) continue;
            const std::uint8_t counted = directions & pb.direction_mask[pi];
            for (int d = 0; d < direction_count; ++d)
                if (counted >> d & 1u) --blocked[pi][static_cast<std::size_t>(d)];
            offer(pi);
        }
    }
    Disassembly out;
    out.completion.assign(removed.rbegin(), removed.rend());
    out.stuck = in_place - fixed;
    return out;
}

Disassembly disassemble(const Problem& pb, const PartSet& fixed) { return disassemble(pb, fixed, pb.all); }

bool can_complete(const Problem& pb, PartMask assembled, std::vector<int>* completion) {
    const NarrowSets& w = pb.narrow;
    if (completion) completion->clear();
    PartMask in_place = w.all;
    PartMask left = w.all & ~assembled;
    while (left) {
        bool removed_any = false;
        // High indices first: in most products later parts sit outside earlier ones.
        for (PartMask todo = left; todo;) {
            const int p = 63 - std::countl_zero(todo);
            todo &= ~bit_of(p);
            const auto pi = static_cast<std::size_t>(p);
            if (w.successors[pi] & in_place) continue;
            const PartMask others = in_place & ~bit_of(p);
            const std::uint8_t mask = pb.direction_mask[pi];
            bool free = false;
            for (int d = 0; d < direction_count && !free; ++d)
                free = (mask >> d & 1u) && !(pb.has_interference && (w.blockers[static_cast<std::size_t>(d)][pi] & others));
            if (!free) continue;
            in_place = others;
            left &= ~bit_of(p);
            removed_any = true;
            if (completion) completion->push_back(p);
        }
        if (!removed_any) return false;
    }
    if (completion) std::reverse(completion->begin(), completion->end());
    return true;
}

bool can_complete(const Problem& pb, const PartSet& assembled) {
    if (pb.n <= 64) return can_complete(pb, assembled.word(0));
    return disassemble(pb, assembled).completable();
}

CompletionGuard::CompletionGuard(const Problem& pb, bool exact) : pb_(&pb), placed_(pb.empty_set()) {
    // Precedence alone (acyclic, validated) never leads into a dead end.
    trivial_ = !pb.has_interference || !exact;
    if (trivial_) return;
    Disassembly whole = disassemble(pb, placed_);
    feasible_ = whole.completable();
    if (feasible_) keep(std::move(whole.completion), placed_);
}

void CompletionGuard::keep(std::vector<int> completion, const PartSet& placed) {
    completion_ = std::move(completion);
    free_.assign(completion_.size(), 0);
    PartSet in_place = placed;
    for (std::size_t k = 0; k < completion_.size(); ++k) {
        free_[k] = pb_->free_directions(completion_[k], in_place);
        in_place.insert(completion_[k]);
    }
}

bool CompletionGuard::allows(int p) {
    if (trivial_) return true;
    if (!feasible_) return false;
    checked_ = -1;
    const auto at = static_cast<std::size_t>(std::find(completion_.begin(), completion_.end(), p) - completion_.begin());
    if (at == completion_.size()) return false;  // placed already
    checked_at_ = at;
    bool front = true;
    for (std::size_t k = 0; k < at && front; ++k)
        front = (free_[k] & ~pb_->collision_directions(completion_[k], p)) != 0;
    if (front) {
        checked_ = p;
        moved_to_front_ = true;
        return true;
    }
    // On one-word sets the word version decides and gives the completion, without allocating.
    if (pb_->n <= 64) {
        if (!can_complete(*pb_, placed_.word(0) | bit_of(p), &replacement_)) return false;
    } else {
        Disassembly rest = disassemble(*pb_, placed_.with(p));
        if (!rest.completable()) return false;
        replacement_ = std::move(rest.completion);
    }
    checked_ = p;
    moved_to_front_ = false;
    return true;
}

void CompletionGuard::add(int p) {
    if (trivial_) return;
    if (checked_ != p && !allows(p)) {
        // A caller that adds a refused part leaves the guard without a completion to keep.
        feasible_ = false;
        placed_.insert(p);
        return;
    }
    checked_ = -1;
    if (moved_to_front_) {
        const std::size_t at = checked_at_;
        for (std::size_t k = 0; k < at; ++k)
            free_[k] = static_cast<std::uint8_t>(free_[k] & ~pb_->collision_directions(completion_[k], p));
        completion_.erase(completion_.begin() + static_cast<std::ptrdiff_t>(at));
        free_.erase(free_.begin() + static_cast<std::ptrdiff_t>(at));
        placed_.insert(p);
        return;
    }
    placed_.insert(p);
    keep(std::move(replacement_), placed_);
}

namespace {

std::vector<int> members(const PartSet& s) {
    std::vector<int> out;
    s.for_each([&](int p) { out.push_back(p); });
    return out;
}

// The largest locked subset of `universe`, the rest of the product aside.
PartSet locked_within(const Problem& pb, const PartSet& universe) {
    return disassemble(pb, pb.empty_set(), universe).stuck;
}

}  // namespace

BlockingCore blocking_core(const Problem& pb, const PartSet& locked) {
    PartSet core = locked;
    // A part (or block of parts) whose deletion leaves no locked set is needed, and stays needed
    // in every smaller locked set, so each is tried once per block size; blocks of half the core,
    // then of a quarter, ..., then single parts.
    std::size_t chunk = static_cast<std::size_t>(core.count()) / 2;
    while (true) {
        const std::vector<int> list = members(core);
        chunk = std::max<std::size_t>(1, std::min(chunk, list.size() / 2));
        for (std::size_t start = 0; start < list.size(); start += chunk) {
            PartSet trial = core;
            bool any = false;
            for (std::size_t k = start; k < std::min(list.size(), start + chunk); ++k)
                if (trial.contains(list[k])) {
                    trial.erase(list[k]);
                    any = true;
                }
            if (!any || trial.none()) continue;
            PartSet rest = locked_within(pb, trial);
            if (!rest.none()) core = std::move(rest);
        }
        if (chunk == 1) break;
        chunk /= 2;
    }
    BlockingCore out;
    core.for_each([&](int p) {
        const auto pi = static_cast<std::size_t>(p);
        CorePart part;
        part.part = p;
        for (int s : pb.successors[pi])
            if (core.contains(s)) part.needed_by.push_back(s);
        std::sort(part.needed_by.begin(), part.needed_by.end());
        for (int d = 0; d < direction_count; ++d) {
            if (!(pb.direction_mask[pi] >> d & 1u)) continue;
            std::vector<int> hits;
            if (pb.has_interference)
                (pb.blockers[static_cast<std::size_t>(d)][pi] & core).for_each([&](int q) {
                    if (q != p) hits.push_back(q);
                });
            part.blocked.emplace_back(static_cast<Direction>(d), std::move(hits));
        }
        out.parts.push_back(std::move(part));
    });
    return out;
}

}  // namespace asmplan
