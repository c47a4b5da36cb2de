// SPDX-License-Identifier: Apache-2.0
// The SOP-3-exchange neighbourhood, for sequences whose cost is their travel alone (the SOP).
//
// Reference: Gambardella and Dorigo 2000, "An ant colony system hybridized with a new local
// search for the sequential ordering problem", INFORMS Journal on Computing 12(3), section 4:
// a move cuts the sequence after positions h < i < j and swaps the two segments between them,
//   ... s[h] | s[h+1..i] | s[i+1..j] | s[j+1] ...  ->  ... s[h] | s[i+1..j] | s[h+1..i] | s[j+1] ...
// which keeps every orientation (the only pure 3-opt move of an asymmetric path) and covers
// Or-opt (one segment of a single part) and every segment length. It changes three arcs, so its
// price is O(1); it is legal when no part of the left segment must precede a part of the right
// one. As in their labelling, the scan fixes h, grows the left segment and marks the successors of
// its parts, then grows the right segment until it meets a marked part: each legality test is O(1)
// after the marks, and the scan of a right segment stops at the first part that blocks it.
// Their search order (lexicographic from h, first improvement) is kept; the h to scan are drawn
// at random from those still to scan.
// Departures: instead of their don't-push stack, a change of positions h..j puts back only the
// positions from h - `rescan` to j on the list to scan (a move that starts further back and cuts
// inside the change is left to a later round); the segments may be bounded (`longest`) so a scan
// on thousands of parts stays O(longest^2); the ends are two fixed sentinels with zero arcs, so
// a product without a fixed first or last part is handled the same way.
// Only precedence is tested: a product with interference uses the segment moves of
// ops::block_move_targets instead.
//
// Reversals (ours; off gives their neighbourhood alone): the same cuts may also turn one of the
// two segments around, ... s[h] | s[i+1..j] | s[i..h+1] | s[j+1] ... and
// ... s[h] | s[j..i+1] | s[h+1..i] | s[j+1] ..., and a 2-opt move turns s[h+1..j] around. These
// are the moves of the symmetric TSP's 3-opt and 2-opt, and they matter where the costs are
// (nearly) symmetric: prob.100's matrix is symmetric, and with them its runs end 3-4 % lower
// (docs/sop.md). Costs need not be symmetric: a turn is priced by what it changes either way. A turned segment is legal when no two of its parts are ordered by precedence;
// it is priced in O(1) from running sums of the path's arcs forward and backward, and
// `free_until` (the last position a precedence-free run from each position reaches) makes its
// legality test O(1). Both are recomputed, in O(n + precedences), after every applied move.
#pragma once

#include <cstdint>
#include <vector>

#include "constraints/problem.hpp"
#include "solvers/run_tracker.hpp"

namespace asmplan {

class TravelExchange {
public:
    /// `longest`: the longest left or right segment a move may have; `rescan`: how many positions
    /// before a change are scanned again; `reversals`: whether moves may turn a segment around.
    TravelExchange(const Problem& pb, int longest, int rescan, bool reversals);

    /// Whether the neighbourhood applies: precedence is all of the feasibility (no interference)
    /// and the product has transition costs.
    static bool applies(const Problem& pb);

    /// How far the travel costs are from symmetric: the sum of |c(a, b) - c(b, a)| over the pairs
    /// of parts that precedence leaves in either order, divided by the sum of |c(a, b)| + |c(b, a)|
    /// over them; 0 for a symmetric matrix, 1/3 on average for independent random costs, 0 when
    /// there is no such pair or every such cost is 0. The iterated local search turns segments
    /// around only below a threshold of it: turns pay on (nearly) symmetric costs and cost
    /// pricing time on strongly asymmetric ones (docs/sop.md).
    static double asymmetry(const Problem& pb);

    /// Descends to a local optimum by first improvement from `seq` (feasible): from every
    /// position, or only around the changes the kicks since the last descent made. Returns the
    /// travel of the result. Every priced move counts as one evaluation of `tracker`, and the
    /// descent ends early when the tracker says stop.
    double descend(std::vector<int>& seq, RunTracker& tracker, Rng& rng, bool everywhere);

    /// A kick: one random legal exchange of two adjacent segments of 1 to `max_length` parts
    /// each, remembered for the next descent; false when 100 draws found none.
    bool random_exchange(std::vector<int>& seq, int max_length, Rng& rng);

    double travel(const std::vector<int>& seq) const;

private:
    double arc(int a, int b) const { return cost_[static_cast<std::size_t>(a) * stride_ + static_cast<std::size_t>(b)]; }
    void next_epoch();
    void to_scan(int first, int last);
    /// Scans the moves cutting after path position h; applies the first improving one. Cost is
    /// the matrix's type: whole costs are scanned as 32-bit integers, half the memory of doubles
    /// and exact, which matters on a matrix larger than the first-level cache.
    template <class Cost>
    bool scan(const std::vector<Cost>& cost, int h, std::uint64_t& priced);
    /// The running sums and free runs of the path as it is now.
    void measure_path();
    /// The change of travel inside path[first..last] when it is turned around.
    double turned(int first, int last) const {
        return (backward_[static_cast<std::size_t>(last)] - backward_[static_cast<std::size_t>(first)]) -
               (forward_[static_cast<std::size_t>(last)] - forward_[static_cast<std::size_t>(first)]);
    }
    void changed(int first, int last);

    int n_ = 0;
    std::size_t stride_ = 0;  ///< n + 2: the parts, then the start and end sentinels
    int longest_ = 0;
    int rescan_ = 0;
    std::vector<double> cost_;
    std::vector<std::int32_t> whole_cost_;  ///< the same costs when all are whole numbers of at most 2^28
    bool reversals_ = false;
    std::vector<std::vector<int>> successors_;
    std::vector<std::vector<int>> predecessors_;
    /// forward_[p]: travel of path[0..p]; backward_[p]: the same arcs each taken the other way.
    /// For whole costs both are whole numbers far below 2^53, so their differences are exact.
    std::vector<double> forward_, backward_;
    double magnitude_ = 0;  ///< the sum of |arc| along the path, for the rounding slack of a turn
    std::vector<int> position_;
    std::vector<int> free_until_;
    std::vector<int> latest_predecessor_;
    std::vector<int> path_;  ///< sentinel, the sequence, sentinel
    std::vector<std::uint32_t> mark_;
    std::uint32_t epoch_ = 0;
    std::vector<int> pending_;  ///< path positions h still to scan
    std::vector<std::uint8_t> queued_;
};

}  // namespace asmplan
