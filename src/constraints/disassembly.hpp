// SPDX-License-Identifier: Apache-2.0
// Exact feasibility and completability by greedy disassembly.
//
// asmplan's constraint model is precedence plus pairwise directional blocking (constraints/
// problem.hpp; the enclosed-shell model of Song et al. 2014 compiles into the same sets). Call a
// part p of a set S *removable* from S when it could have gone in last among S: no part of S
// needs p first, and some candidate direction of p is free of S \ {p}. That test only gets
// easier as S shrinks: removal is monotone. Hence (assembly by disassembly, as in Wang et al.
// 2005 and Murali et al. 2018, but with no search):
//   - a set A of assembled parts can be completed to the whole product exactly when taking
//     removable parts out of the whole product, any of them at any time and never one of A,
//     empties the rest. If some completion exists, its last part still in S is removable from S
//     whatever was taken out before, so the greedy never stops early; its removals, reversed,
//     are a completion.
//   - A *locked* set L is a nonempty set none of whose parts is removable from L. In any
//     sequence, the last part of L to go in would be removable from L, so a locked set proves
//     that no feasible sequence exists. The union of locked sets is locked, so the greedy stops
//     at the largest one, whatever order it removes parts in.
//   - A *blocking core* is a minimal locked set: no proper nonempty subset of it is locked.
//     Every part of it is needed: without any one of them the others can all be assembled
//     (by themselves; the rest of the product aside). Found from the largest locked set by
//     deletion (halves first, then single parts), each trial a greedy disassembly of the
//     smaller set.
//
// Cost of one disassembly: O(n^2 d / w) word operations to count each part's blockers per
// direction (d directions, w = 64), then O(1) per precedence and per blocking pair as parts
// leave, so linear in the model's relations. The one-word version for products of at most 64
// parts, used for every state of the exact solvers, repeats word passes over the parts still
// in place.
#pragma once

#include <array>
#include <vector>

#include "constraints/problem.hpp"

namespace asmplan {

struct Disassembly {
    std::vector<int> completion;  // the parts of `universe` outside `fixed`, in an order they can go in
    PartSet stuck;                // those that could not be taken out; empty when completable
    bool completable() const { return stuck.none(); }
};

// Greedy disassembly of `universe` (the whole product when omitted) down to `fixed`: whether the
// parts of `fixed` can be completed to `universe` by adding the others one at a time, and in
// which order. Parts outside `universe` are ignored, as if they were not in the product.
Disassembly disassemble(const Problem& pb, const PartSet& fixed, const PartSet& universe);
Disassembly disassemble(const Problem& pb, const PartSet& fixed);

// Whether some feasible sequence starts with the parts of `assembled` (in any feasible order of
// them): the exact dead-end test of every construction and exact search.
bool can_complete(const Problem& pb, const PartSet& assembled);
// Products of at most 64 parts; with `completion`, also the order in which the parts outside
// `assembled` can then go in.
bool can_complete(const Problem& pb, PartMask assembled, std::vector<int>* completion = nullptr);

// The exact dead-end test of a construction that adds parts one at a time: whether adding a part
// to those placed so far still leaves a feasible completion. It keeps one completion of the
// placed set and the free directions of each of its parts at its step. A part that can move to
// the front of that completion (no part before it there needs a direction the part closes) is
// allowed in time proportional to its position; otherwise one disassembly decides, and gives
// the completion to keep. On a feasible product the front of the completion is always allowed,
// so a construction that only adds allowed parts never meets a dead end.
//
// A refused part costs one disassembly, O(n^2 d / w): cheap on products of a few dozen parts,
// a millisecond per step on thousands. `exact` false makes a guard that allows every part, for
// a construction's first attempt on a large product (see ops::construct).
class CompletionGuard {
public:
    explicit CompletionGuard(const Problem& pb, bool exact = true);
    // Whether p, which can go in now, leaves a completion. Refused when the product itself is
    // infeasible.
    bool allows(int p);
    // Places p, which allows(p) accepted.
    void add(int p);

private:
    void keep(std::vector<int> completion, const PartSet& placed);

    const Problem* pb_;
    PartSet placed_;
    std::vector<int> completion_;
    std::vector<std::uint8_t> free_;  // free candidate directions of completion_[k] at its step
    bool feasible_ = true;
    bool trivial_ = false;            // no interference, or not exact: every part that can go in now is allowed
    int checked_ = -1;                // the part allows() last accepted
    std::size_t checked_at_ = 0;      // ... and its position in completion_
    bool moved_to_front_ = false;     // ... by moving it to the front, else by `replacement_`
    std::vector<int> replacement_;
};

// One part of a blocking core and what holds it there.
struct CorePart {
    int part = 0;                 // 0-based
    std::vector<int> needed_by;   // parts of the core that need this one before them (precedence)
    // For each candidate direction of the part, the parts of the core it collides with along it.
    std::vector<std::pair<Direction, std::vector<int>>> blocked;
};

struct BlockingCore {
    std::vector<CorePart> parts;  // in index order; empty when the product is feasible
    bool empty() const { return parts.empty(); }
};

// A minimal locked subset of `locked` (itself locked: Disassembly::stuck of the whole product),
// with each part's reasons.
BlockingCore blocking_core(const Problem& pb, const PartSet& locked);

}  // namespace asmplan
