// SPDX-License-Identifier: Apache-2.0
// An admissible lower bound on what completing a prefix still costs, for the branch and bound
// (solvers/branch_and_bound.cpp): the sum of one bound per objective term, each over the set R
// of parts still to place:
//   travel      the larger of two relaxations: every part of R is entered by one arc from a part
//               that may still precede it ({last} and R, minus the parts that must come after it
//               or that an intermediate part must separate from it), and every part of {last}
//               and R but the final one leaves by one such arc (the in/out-arc bounds of the
//               SOP literature, as in Gonggiatgul, Shobaki and Muyan-Ozcelik 2023); and, when
//               there is a last part, the same two relaxations over the arcs priced by the root
//               assignment's potentials (u, v) plus the potentials of what is left: a completion
//               from `last` through R, closed to the dummy the assignment closes the path with,
//               costs the sum of its priced arcs (each >= 0) plus u over {last} and R, v over R
//               and the dummy's v. Our departure from the paper's Hungarian bound at every
//               node: the root's potentials, priced once, kept for every node;
//   directions  the fewest directions that cover the candidate directions of every part of R
//               (six directions: all 63 subsets are tried), less one when such a cover can
//               continue the current run;
//   tools       the same over the tools of R;
//   operations  the number of operation types in R, less one if the last part's type is among
//               them;
//   stability   the largest stability value each part of R can receive from any other part;
//   separations and the base term: 0 (the base term only at the root).
// The change-count bounds are asmplan's own. For the whole product it also gives the assignment
// relaxation of the travel (the Hungarian method, solvers/assignment.hpp), once.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "constraints/problem.hpp"
#include "objective/objective.hpp"
#include "objective/step_cost.hpp"

namespace asmplan {

/// The fewest members of a cover of every mask in `masks` (bits over at most 64 choices), less
/// one when a cover of that size or one more can include a choice of `run`: a lower bound on the
/// changes still to come.
int changes_bound(const std::vector<std::uint64_t>& masks, std::uint64_t run, std::uint64_t universe);

class CompletionBound {
public:
    CompletionBound(const Problem& pb, const LinearWeights& w);

    /// A lower bound on the cost still to come after a prefix with run state `run`, where
    /// `remaining` holds the parts not yet placed; infinity when no completion can exist.
    double after(const PartSet& remaining, const RunState& run, bool with_travel = true) const;
    /// The travel term of after() for every child of one prefix at once (0 without a travel
    /// term): `remaining` holds the prefix's unplaced parts, `children` those that may come
    /// next; child k's travel bound goes to travel[k]. A child's remaining parts and the parts
    /// that may precede them are both `remaining` less one part, so one pass over `remaining`
    /// serves every child: O(|remaining|) scans of the arc lists instead of one per child.
    void travel_after_each(const PartSet& remaining, const std::vector<int>& children, std::vector<double>& travel) const;
    /// A bound on the whole problem from the assignment relaxation of the travel plus the other
    /// terms' bounds over all parts; -infinity when there is no travel term or too many parts.
    double assignment_bound() const;

private:
    void prepare_arcs();

    const Problem& pb_;
    const LinearWeights& w_;
    bool travel_ = false;
    double largest_arc_ = 0;
    static constexpr std::size_t assignment_limit = 600;  // O(m^3) once, at the root
    double assignment_travel_;
    std::vector<std::vector<std::pair<double, int>>> in_arcs_, out_arcs_;
    // The arcs priced by the root assignment's potentials (see priced_travel), each list sorted;
    // an out-arc to pb_.n goes to the dummy that closes the path (the part is the final one).
    bool priced_ = false;
    std::vector<double> row_potential_, column_potential_;
    double dummy_potential_ = 0;
    std::vector<std::vector<std::pair<double, int>>> priced_in_, priced_out_;
    double priced_travel(const PartSet& remaining, int last) const;
    void priced_travel_each(const PartSet& remaining, const std::vector<int>& children, std::vector<double>& priced) const;
    std::vector<int> stability_in_;
};

}  // namespace asmplan
