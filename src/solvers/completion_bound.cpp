// SPDX-License-Identifier: Apache-2.0
#include "solvers/completion_bound.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "solvers/assignment.hpp"

namespace asmplan {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

bool arc_possible(int i, int j, const std::vector<PartSet>& ancestors, const std::vector<PartSet>& descendants) {
    if (ancestors[static_cast<std::size_t>(i)].contains(j)) return false;  // j must come before i
    // Some part must come between i and j.
    return !descendants[static_cast<std::size_t>(i)].intersects(ancestors[static_cast<std::size_t>(j)]);
}

// The least cost of an arc of `arcs` whose other end is in `remaining` or is `extra`, not
// `self`; infinity when there is none.
double cheapest(const std::vector<std::pair<double, int>>& arcs, const PartSet& remaining, int extra, int self) {
    for (const auto& [c, other] : arcs)
        if (other != self && (other == extra || remaining.contains(other))) return c;
    return infinity;
}

// Sums per-part least arcs, of which `free_ends` (0 or 1) may be missing: the part that is
// entered by no arc (the first) or leaves by none (the final). Infinity when more are.
struct ArcSum {
    double sum = 0, largest = 0;
    int missing = 0;
    void add(double c) {
        if (!std::isfinite(c)) {
            ++missing;
            return;
        }
        sum += c;
        largest = std::max(largest, c);
    }
    double total(int free_ends) const {
        if (missing > free_ends) return infinity;
        return missing == free_ends ? sum : sum - largest;
    }
};

}  // namespace

int changes_bound(const std::vector<std::uint64_t>& masks, std::uint64_t run, std::uint64_t universe) {
    if (masks.empty()) return 0;
    const int choices = std::popcount(universe);
    if (choices > 12) {
        // Too many subsets to try: a change is certain only when some mask misses the run.
        for (std::uint64_t m : masks)
            if (!(m & run)) return 1;
        return 0;
    }
    std::vector<int> bits;
    for (std::uint64_t u = universe; u; u &= u - 1) bits.push_back(std::countr_zero(u));
    int best = choices + 1;
    const std::uint32_t subsets = std::uint32_t{1} << choices;
    for (std::uint32_t s = 1; s < subsets; ++s) {
        const int size = std::popcount(s);
        if (size - 1 >= best) continue;
        std::uint64_t chosen = 0;
        for (int k = 0; k < choices; ++k)
            if (s >> k & 1u) chosen |= std::uint64_t{1} << bits[static_cast<std::size_t>(k)];
        bool covers = true;
        for (std::uint64_t m : masks)
            if (!(m & chosen)) {
                covers = false;
                break;
            }
        if (!covers) continue;
        best = std::min(best, (chosen & run) ? size - 1 : size);
    }
    return best;
}

CompletionBound::CompletionBound(const Problem& pb, const LinearWeights& w) : pb_(pb), w_(w), assignment_travel_(-infinity) {
    const auto n = static_cast<std::size_t>(pb.n);
    prepare_arcs();
    stability_in_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            if (i != j) stability_in_[j] = std::max(stability_in_[j], pb.stability[i][j]);
}

double CompletionBound::assignment_bound() const {
    if (!travel_ || !std::isfinite(assignment_travel_)) return assignment_travel_ == infinity ? infinity : -infinity;
    const double base = pb_.base >= 0 ? std::min(0.0, -w_.base_first) : 0.0;
    return w_.transition * assignment_travel_ + after(pb_.all, RunState{}, false) + base;
}

void CompletionBound::prepare_arcs() {
    for (const auto& row : pb_.transition)
        for (double c : row) largest_arc_ = std::max(largest_arc_, c);
    travel_ = w_.transition > 0 && pb_.has_transition;
    if (!travel_) return;
    const auto n = static_cast<std::size_t>(pb_.n);
    const std::vector<PartSet> ancestors = ancestor_sets(pb_);
    std::vector<PartSet> descendants(n, pb_.empty_set());
    for (std::size_t i = 0; i < n; ++i)
        ancestors[i].for_each([&](int j) { descendants[static_cast<std::size_t>(j)].insert(static_cast<int>(i)); });
    in_arcs_.assign(n, {});
    out_arcs_.assign(n, {});
    for (int i = 0; i < pb_.n; ++i)
        for (int j = 0; j < pb_.n; ++j) {
            if (i == j || !arc_possible(i, j, ancestors, descendants)) continue;
            const double c = pb_.transition[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
            in_arcs_[static_cast<std::size_t>(j)].emplace_back(c, i);
            out_arcs_[static_cast<std::size_t>(i)].emplace_back(c, j);
        }
    for (auto& arcs : in_arcs_) std::sort(arcs.begin(), arcs.end());
    for (auto& arcs : out_arcs_) std::sort(arcs.begin(), arcs.end());
    // The assignment relaxation of the whole path, closed into a cycle through a dummy node:
    // every part has one successor and one predecessor among the possible arcs; the dummy
    // leaves to a part that may come first and is entered from one that may come last.
    if (n + 1 > assignment_limit) return;
    const double forbidden = 1e15;
    std::vector<std::vector<double>> cost(n + 1, std::vector<double>(n + 1, forbidden));
    for (std::size_t i = 0; i < n; ++i)
        for (const auto& [c, j] : out_arcs_[i]) cost[i][static_cast<std::size_t>(j)] = c;
    for (std::size_t j = 0; j < n; ++j) {
        if (pb_.predecessor_count[j] == 0) cost[n][j] = 0;
        if (pb_.successors[j].empty()) cost[j][n] = 0;
    }
    const Assignment assignment = least_assignment_with_duals(cost, forbidden / 2);
    assignment_travel_ = assignment.value;
    if (!std::isfinite(assignment.value)) return;
    // Priced arcs: c[i][j] - u[i] - v[j] >= 0 on every arc the assignment could use.
    priced_ = true;
    row_potential_.assign(assignment.row.begin(), assignment.row.begin() + static_cast<std::ptrdiff_t>(n));
    column_potential_.assign(assignment.column.begin(), assignment.column.begin() + static_cast<std::ptrdiff_t>(n));
    dummy_potential_ = assignment.column[n];
    priced_in_.assign(n, {});
    priced_out_.assign(n, {});
    for (std::size_t i = 0; i < n; ++i) {
        for (const auto& [c, j] : out_arcs_[i]) {
            const double priced = c - row_potential_[i] - column_potential_[static_cast<std::size_t>(j)];
            priced_out_[i].emplace_back(priced, j);
            priced_in_[static_cast<std::size_t>(j)].emplace_back(priced, static_cast<int>(i));
        }
        if (pb_.successors[i].empty()) priced_out_[i].emplace_back(-row_potential_[i] - dummy_potential_, pb_.n);
    }
    for (auto& arcs : priced_in_) std::sort(arcs.begin(), arcs.end());
    for (auto& arcs : priced_out_) std::sort(arcs.begin(), arcs.end());
}

// priced_travel after each child, in one pass as travel_after_each does: a child c leaves
// {c} and R less c, the node's remaining parts; they are entered from the same set.
void CompletionBound::priced_travel_each(const PartSet& remaining, const std::vector<int>& children,
                                         std::vector<double>& priced) const {
    priced.assign(children.size(), -infinity);
    if (!priced_) return;
    struct Arcs {
        double entered, leaves, second, detour;
        int leave_to, detour_missing;
    };
    thread_local std::vector<Arcs> arcs;
    if (arcs.size() < static_cast<std::size_t>(pb_.n)) arcs.resize(static_cast<std::size_t>(pb_.n));
    double potentials = dummy_potential_, entered_sum = 0, leaves_sum = 0;
    int entered_missing = 0, leaves_missing = 0;
    remaining.for_each([&](int j) {
        const auto uj = static_cast<std::size_t>(j);
        potentials += row_potential_[uj] + column_potential_[uj];
        Arcs& a = arcs[uj];
        a = Arcs{cheapest(priced_in_[uj], remaining, -1, j), infinity, infinity, 0, -1, 0};
        for (const auto& [c, other] : priced_out_[uj]) {
            if (other != pb_.n && (other == j || !remaining.contains(other))) continue;
            if (a.leave_to < 0) {
                a.leaves = c;
                a.leave_to = other;
                if (other == pb_.n) break;  // the dummy is never placed: no second arc is needed
            } else {
                a.second = c;
                break;
            }
        }
        if (std::isfinite(a.entered)) entered_sum += a.entered;
        else ++entered_missing;
        if (std::isfinite(a.leaves)) leaves_sum += a.leaves;
        else ++leaves_missing;
    });
    if (leaves_missing > 0) {
        priced.assign(children.size(), infinity);
        return;
    }
    remaining.for_each([&](int j) {
        const Arcs& a = arcs[static_cast<std::size_t>(j)];
        if (a.leave_to == pb_.n) return;
        Arcs& to = arcs[static_cast<std::size_t>(a.leave_to)];
        if (std::isfinite(a.second)) to.detour += a.second - a.leaves;
        else ++to.detour_missing;
    });
    for (std::size_t k = 0; k < children.size(); ++k) {
        const Arcs& child = arcs[static_cast<std::size_t>(children[k])];
        const int in_missing = entered_missing - (std::isfinite(child.entered) ? 0 : 1);
        if (in_missing > 0 || child.detour_missing > 0) {
            priced[k] = infinity;
            continue;
        }
        const double entered = entered_sum - (std::isfinite(child.entered) ? child.entered : 0);
        const double left = leaves_sum + child.detour;
        priced[k] = potentials - column_potential_[static_cast<std::size_t>(children[k])] + std::max(entered, left);
    }
}

// The priced relaxations after a prefix ending with `last` (>= 0): infinity when a part of
// {last} and R has no arc left to leave by, or one of R none to be entered by.
double CompletionBound::priced_travel(const PartSet& remaining, int last) const {
    double potentials = dummy_potential_ + row_potential_[static_cast<std::size_t>(last)];
    double entered = 0, left = 0;
    const auto leave = [&](int i) {
        for (const auto& [c, other] : priced_out_[static_cast<std::size_t>(i)])
            if (other == pb_.n || (other != i && remaining.contains(other))) return c;
        return infinity;
    };
    left += leave(last);
    remaining.for_each([&](int j) {
        const auto uj = static_cast<std::size_t>(j);
        potentials += row_potential_[uj] + column_potential_[uj];
        entered += cheapest(priced_in_[uj], remaining, last, j);
        left += leave(j);
    });
    return potentials + std::max(entered, left);
}

void CompletionBound::travel_after_each(const PartSet& remaining, const std::vector<int>& children,
                                        std::vector<double>& travel) const {
    travel.assign(children.size(), 0.0);
    if (!travel_ || remaining.count() <= 1) return;
    thread_local std::vector<double> priced;
    priced_travel_each(remaining, children, priced);
    // Per part j of `remaining`: its cheapest in-arc from `remaining` (entered), its two cheapest
    // out-arcs into it (leaves, to leave_to, then second); per part c, what the parts whose
    // cheapest out-arc goes to c lose when c is placed (detour, detour_missing, detour_largest).
    struct Arcs {
        double entered, leaves, second, detour, detour_largest;
        int leave_to, detour_missing;
    };
    thread_local std::vector<Arcs> arcs;
    if (arcs.size() < static_cast<std::size_t>(pb_.n)) arcs.resize(static_cast<std::size_t>(pb_.n));
    double entered_sum = 0, leaves_sum = 0;
    int entered_missing = 0, leaves_missing = 0;
    // The three largest finite cheapest out-arcs, largest first: a child's largest one is
    // almost always among them.
    std::array<int, 3> top{-1, -1, -1};
    remaining.for_each([&](int j) {
        Arcs& a = arcs[static_cast<std::size_t>(j)];
        a = Arcs{cheapest(in_arcs_[static_cast<std::size_t>(j)], remaining, -1, j), infinity, infinity, 0, 0, -1, 0};
        for (const auto& [c, other] : out_arcs_[static_cast<std::size_t>(j)]) {
            if (other == j || !remaining.contains(other)) continue;
            if (a.leave_to < 0) {
                a.leaves = c;
                a.leave_to = other;
            } else {
                a.second = c;
                break;
            }
        }
        if (std::isfinite(a.entered)) entered_sum += a.entered;
        else ++entered_missing;
        if (!std::isfinite(a.leaves)) {
            ++leaves_missing;
            return;
        }
        leaves_sum += a.leaves;
        int moving = j;
        for (int& t : top) {
            if (t >= 0 && arcs[static_cast<std::size_t>(t)].leaves >= arcs[static_cast<std::size_t>(moving)].leaves) continue;
            std::swap(t, moving);
            if (moving < 0) break;
        }
    });
    // A child c takes away the arcs into c: the parts whose cheapest out-arc went to c fall back
    // to their second one.
    remaining.for_each([&](int j) {
        const Arcs& a = arcs[static_cast<std::size_t>(j)];
        if (a.leave_to < 0) return;
        Arcs& to = arcs[static_cast<std::size_t>(a.leave_to)];
        if (std::isfinite(a.second)) {
            to.detour += a.second - a.leaves;
            to.detour_largest = std::max(to.detour_largest, a.second);
        } else {
            to.detour -= a.leaves;
            ++to.detour_missing;
        }
    });
    // The largest cheapest out-arc of a part other than c whose arc does not go to c.
    const auto largest_kept = [&](int c) {
        for (int t : top)
            if (t >= 0 && t != c && arcs[static_cast<std::size_t>(t)].leave_to != c)
                return arcs[static_cast<std::size_t>(t)].leaves;
        double largest = 0;
        bool all_in_top = true;
        for (int t : top) all_in_top = all_in_top && t >= 0;
        if (!all_in_top) return largest;
        remaining.for_each([&](int j) {
            const Arcs& a = arcs[static_cast<std::size_t>(j)];
            if (j != c && a.leave_to >= 0 && a.leave_to != c) largest = std::max(largest, a.leaves);
        });
        return largest;
    };
    for (std::size_t k = 0; k < children.size(); ++k) {
        const int c = children[k];
        const Arcs& child = arcs[static_cast<std::size_t>(c)];
        // Every part left after c is entered by one arc: c is the last part, so none is free.
        const int in_missing = entered_missing - (std::isfinite(child.entered) ? 0 : 1);
        if (in_missing > 0 || !std::isfinite(child.leaves)) {
            travel[k] = infinity;
            continue;
        }
        const double in_total = entered_sum - (std::isfinite(child.entered) ? child.entered : 0);
        // Every part left after c but the final one leaves by one arc, and c leaves by its own.
        const int out_missing = leaves_missing + child.detour_missing;
        double out_total = infinity;
        if (out_missing <= 1) {
            const double sum = leaves_sum - child.leaves + child.detour;
            const double largest = std::max(child.detour_largest, largest_kept(c));
            out_total = (out_missing == 1 ? sum : sum - largest) + child.leaves;
        }
        travel[k] = w_.transition * std::max({in_total, out_total, priced[k]});
    }
}

// Lower bound on the cost still to come after a prefix with run state `run`; `remaining`
// holds the parts not yet placed.
double CompletionBound::after(const PartSet& remaining, const RunState& run, bool with_travel) const {
    double b = 0;
    if (remaining.none()) return 0;
    if (travel_ && with_travel) {
        ArcSum in, out;
        remaining.for_each([&](int j) {
            in.add(cheapest(in_arcs_[static_cast<std::size_t>(j)], remaining, run.last, j));
            out.add(cheapest(out_arcs_[static_cast<std::size_t>(j)], remaining, -1, j));
        });
        if (run.last >= 0) {
            const double leave = cheapest(out_arcs_[static_cast<std::size_t>(run.last)], remaining, -1, run.last);
            if (!std::isfinite(leave)) return infinity;
            out.sum += leave;
        }
        // Without a last part, one part of R is entered by no arc; one part of R is the final.
        double travel = std::max(in.total(run.last < 0 ? 1 : 0), out.total(1));
        if (priced_ && run.last >= 0) travel = std::max(travel, priced_travel(remaining, run.last));
        if (!std::isfinite(travel)) return infinity;
        b += w_.transition * travel;
    }
    if (w_.direction != 0 || w_.tool != 0 || w_.operation != 0 || w_.stability != 0) {
        std::uint64_t dir_present = 0, tool_union = 0, ops_present = 0;
        std::vector<std::uint64_t> tool_masks;
        int stability = 0;
        remaining.for_each([&](int j) {
            const auto uj = static_cast<std::size_t>(j);
            dir_present |= std::uint64_t{1} << pb_.direction_mask[uj];
            if (std::find(tool_masks.begin(), tool_masks.end(), pb_.tool_mask[uj]) == tool_masks.end())
                tool_masks.push_back(pb_.tool_mask[uj]);
            tool_union |= pb_.tool_mask[uj];
            if (pb_.operation[uj] < 64) ops_present |= std::uint64_t{1} << pb_.operation[uj];
            stability += stability_in_[uj];
        });
        if (w_.direction > 0) {
            std::vector<std::uint64_t> dir_masks;
            for (std::uint64_t v = dir_present; v; v &= v - 1)
                dir_masks.push_back(static_cast<std::uint64_t>(std::countr_zero(v)));
            const int changes = changes_bound(dir_masks, run.last < 0 ? all_directions_mask : run.dir_run, all_directions_mask);
            b += w_.direction * changes;
        }
        if (w_.tool > 0) {
            const int changes = changes_bound(tool_masks, run.last < 0 ? tool_union : run.tool_run, tool_union);
            b += w_.tool * changes;
        }
        if (w_.operation > 0) {
            int types = std::popcount(ops_present);
            if (run.last < 0 || (ops_present >> pb_.operation[static_cast<std::size_t>(run.last)] & 1u)) --types;
            b += w_.operation * std::max(0, types);
        }
        if (w_.stability > 0) b -= w_.stability * stability;
    }
    // A term that rewards changes (a negative weight) can at most take one per step left.
    const int left = remaining.count();
    for (double weight : {w_.direction, w_.tool, w_.operation, w_.separation})
        if (weight < 0) b += weight * left;
    if (w_.transition < 0 && pb_.has_transition) b += w_.transition * left * largest_arc_;
    return b;
}

}  // namespace asmplan
