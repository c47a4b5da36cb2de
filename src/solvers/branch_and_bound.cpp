// Exact solver for larger products: depth-first branch and bound over feasible prefixes.
//
// A node is a feasible prefix; its children append one part that can go in now. The search
// keeps the best complete sequence (the incumbent, first from a short run of `ils`) and cuts a
// node whose cost so far plus a lower bound on what is left cannot beat it. The bound is the sum
// of one admissible bound per objective term, each over the set R of parts still to place:
//   travel      the larger of two relaxations: every part of R is entered by one arc from a part
//               that may still precede it ({last} and R, minus the parts that must come after it
//               or that an intermediate part must separate from it), and every part of {last}
//               and R but the final one leaves by one such arc (the in/out-arc bounds of the
//               SOP literature);
//   directions  the fewest directions that cover the candidate directions of every part of R
//               (six directions: all 63 subsets are tried), less one when such a cover can
//               continue the current run;
//   tools       the same over the tools of R;
//   operations  the number of operation types in R, less one if the last part's type is among
//               them;
//   stability   the largest stability value each part of R can receive from any other part;
//   separations and the base term: 0 (the base term only at the root).
// Dominance: two prefixes with the same set, the same last part and the same run state have the
// same completions, so a prefix that reaches a state no cheaper than one reached before is cut
// (a memo of the best cost per state, held within a memory budget in MB). Under interference a
// prefix that no feasible sequence starts with is cut at once: the test is exact (greedy
// disassembly, constraints/disassembly.hpp), and the sets it refutes are remembered, so the
// search only grows prefixes that can still be completed.
//
// Reference: the branch and bound for the sequential ordering problem of Gonggiatgul, Shobaki and
// Muyan-Ozcelik 2023 (history-based dominance, in/out-arc and assignment bounds, threads), here
// for asmplan's whole objective. Departures: no assignment (Hungarian) bound and no threads; the
// change-count bounds are asmplan's own. A stopped search reports the least bound of the nodes
// it left open (the children not yet explored at every level of the depth-first path), so the
// gap it reports is a proven one.
//
// Time: with a time limit the search stops at 1 - `polish` of it; unproven then, ils spends the
// rest looking for a better sequence (the bound stays the search's).
//
// Budget: `max_memory_mb` for the memo, `max_nodes` (0: none) for a stop that does not depend on
// the machine; the stop condition (time, target) checked every 256 nodes (every node beyond 128
// parts).
#include "solvers/branch_and_bound.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "constraints/disassembly.hpp"
#include "constraints/feasibility.hpp"
#include "constraints/frontier.hpp"
#include "objective/step_cost.hpp"
#include "solvers/assignment.hpp"
#include "solvers/iterated_local_search.hpp"
#include "solvers/registry.hpp"
#include "solvers/operators.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec max_memory_mb{.name = "max_memory_mb",
                              .default_value = 2048,
                              .min = 1,
                              .max = 1e6,
                              .meaning = "memory budget of the dominance memo, in MB"};
const ParamSpec warm_start{.name = "warm_start",
                           .default_value = 0.05,
                           .min = 0,
                           .max = 0.9,
                           .meaning = "share of the time limit given to ils for the first incumbent"};
const ParamSpec polish{.name = "polish",
                       .default_value = 0.2,
                       .min = 0,
                       .max = 0.9,
                       .meaning = "share of the time limit left to ils when the search cannot prove the optimum"};
const ParamSpec max_nodes{.name = "max_nodes",
                          .default_value = 0,
                          .min = 0,
                          .max = 1e15,
                          .integer = true,
                          .meaning = "nodes searched at most (0: no limit)"};
}  // namespace parameters
}  // namespace

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

struct StateKey {
    PartSet assembled;
    int last = -1;
    std::uint8_t dir_run = 0;
    std::uint64_t tool_run = 0;
    bool operator==(const StateKey&) const = default;
};

struct StateKeyHash {
    std::size_t operator()(const StateKey& k) const noexcept {
        std::size_t h = k.assembled.hash();
        h ^= (static_cast<std::size_t>(k.last) * 0x9e3779b97f4a7c15ull) + (h << 6) + (h >> 2);
        h ^= (k.tool_run * 0xbf58476d1ce4e5b9ull) + k.dir_run + (h << 6) + (h >> 2);
        return h;
    }
};

// The fewest members of a cover of every mask in `masks` (bits over at most 64 choices), and
// whether a cover of that size or one more can include a choice of `run`: the bound on the
// changes still to come is min(cover, cover_with_run - 1).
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

class Search {
public:
    Search(const Problem& pb, const LinearWeights& w, const StopCondition& stop, double memory_budget_bytes, Observer* observer)
        : pb_(pb),
          w_(w),
          stop_(stop),
          memory_budget_(memory_budget_bytes),
          observer_(observer),
          assembled_(pb.empty_set()),
          ready_(pb.empty_set()),
          missing_(pb.predecessor_count),
          free_(pb.direction_mask) {
        const auto n = static_cast<std::size_t>(pb.n);
        for (int p = 0; p < pb.n; ++p)
            if (missing_[static_cast<std::size_t>(p)] == 0) ready_.insert(p);
        for (std::size_t p = 0; p < n; ++p)
            if (free_[p] == 0) ++stuck_;
        prepare_arcs();
        stability_in_.assign(n, 0);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j)
                if (i != j) stability_in_[j] = std::max(stability_in_[j], pb.stability[i][j]);
        words_ = pb.all.word_count();
    }

    void set_node_budget(std::uint64_t nodes) { max_nodes_ = nodes; }

    void set_incumbent(const std::vector<int>& sequence, double cost) {
        incumbent_ = sequence;
        upper_ = cost;
    }

    // Returns true when the whole tree was searched.
    bool run() {
        std::vector<int> prefix;
        const double base = pb_.base >= 0 ? std::min(0.0, -w_.base_first) : 0.0;
        dfs(prefix, RunState{}, 0.0, bound(pb_.all, RunState{}) + base);
        return !stopped_;
    }

    const std::vector<int>& incumbent() const { return incumbent_; }
    double upper() const { return upper_; }
    double open_bound() const { return open_bound_; }
    double root_bound() const { return root_bound_; }
    // A bound on the whole problem from the assignment relaxation of the travel plus the other
    // terms' bounds over all parts; -infinity when there is no travel term or too many parts.
    double assignment_bound() const {
        if (!travel_ || !std::isfinite(assignment_travel_)) return assignment_travel_ == infinity ? infinity : -infinity;
        const double base = pb_.base >= 0 ? std::min(0.0, -w_.base_first) : 0.0;
        return w_.transition * assignment_travel_ + bound(pb_.all, RunState{}, false) + base;
    }
    std::uint64_t nodes() const { return nodes_; }
    std::size_t memo_bytes() const { return memo_.size() * entry_bytes() + dead_.size() * dead_entry_bytes(); }
    const std::string& stop_reason() const { return stop_reason_; }
    bool improved() const { return improved_; }

private:
    struct Child {
        int part;
        double bound;  // lower bound on any completion through this child
        double cost;   // cost of the prefix with it
        RunState run;
    };

    // What one memo entry takes: the node (key, value, next pointer, cached hash), its bucket,
    // the allocator's header, and the key's words when they do not fit in the set itself.
    std::size_t entry_bytes() const {
        const std::size_t heap_words = words_ > 2 ? words_ * sizeof(std::uint64_t) + 16 : 0;
        return sizeof(std::pair<const StateKey, double>) + 2 * sizeof(void*) + 16 + sizeof(void*) + heap_words;
    }
    std::size_t dead_entry_bytes() const {
        const std::size_t heap_words = words_ > 2 ? words_ * sizeof(std::uint64_t) + 16 : 0;
        return sizeof(PartSet) + 2 * sizeof(void*) + 16 + sizeof(void*) + heap_words;
    }

    bool arc_possible(int i, int j, const std::vector<PartSet>& ancestors, const std::vector<PartSet>& descendants) const {
        if (ancestors[static_cast<std::size_t>(i)].contains(j)) return false;  // j must come before i
        // Some part must come between i and j.
        return !descendants[static_cast<std::size_t>(i)].intersects(ancestors[static_cast<std::size_t>(j)]);
    }

    void prepare_arcs() {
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
        assignment_travel_ = least_assignment(cost, forbidden / 2);
    }

    // The least cost of an arc of `arcs` whose other end is in `remaining` or is `extra`, not
    // `self`; infinity when there is none.
    static double cheapest(const std::vector<std::pair<double, int>>& arcs, const PartSet& remaining, int extra, int self) {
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

    // Lower bound on the cost still to come after a prefix with run state `run`; `remaining`
    // holds the parts not yet placed.
    double bound(const PartSet& remaining, const RunState& run, bool with_travel = true) const {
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
            const double travel = std::max(in.total(run.last < 0 ? 1 : 0), out.total(1));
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
                for (std::uint64_t v = dir_present; v; v &= v - 1) dir_masks.push_back(static_cast<std::uint64_t>(std::countr_zero(v)));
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

    void place(int p) {
        const auto up = static_cast<std::size_t>(p);
        assembled_.insert(p);
        ready_.erase(p);
        if (free_[up] == 0) --stuck_;
        for (int s : pb_.successors[up])
            if (--missing_[static_cast<std::size_t>(s)] == 0) ready_.insert(s);
        log_mark_.push_back(log_.size());
        for (const auto& [part, directions] : pb_.obstructs[up]) {
            std::uint8_t& free = free_[static_cast<std::size_t>(part)];
            if (assembled_.contains(part) || !(free & directions)) continue;
            log_.emplace_back(part, free);
            free = static_cast<std::uint8_t>(free & ~directions);
            if (free == 0) ++stuck_;
        }
    }

    void unplace(int p) {
        const auto up = static_cast<std::size_t>(p);
        const std::size_t mark = log_mark_.back();
        log_mark_.pop_back();
        while (log_.size() > mark) {
            const auto [part, old] = log_.back();
            log_.pop_back();
            if (free_[static_cast<std::size_t>(part)] == 0) --stuck_;
            free_[static_cast<std::size_t>(part)] = old;
        }
        for (int s : pb_.successors[up])
            if (missing_[static_cast<std::size_t>(s)]++ == 0) ready_.erase(s);
        assembled_.erase(p);
        ready_.insert(p);
        if (free_[up] == 0) ++stuck_;
    }

    bool check_stop() {
        if (stopped_) return true;
        // A node of a product of thousands of parts costs milliseconds: the clock is read at
        // every node there, every 256 nodes on small products.
        ++nodes_;
        if (pb_.n <= 128 && (nodes_ & 255) != 0 && !(max_nodes_ && nodes_ >= max_nodes_)) return false;
        // Progress is the share of the time or node budget spent: a tree search cannot say how
        // much of its tree is left.
        if (observer_) {
            double fraction = stop_.fraction_used(0, 0);
            if (max_nodes_) fraction = std::max(fraction, static_cast<double>(nodes_) / static_cast<double>(max_nodes_));
            observer_->on_progress(Progress{std::min(1.0, fraction), 0, stop_.elapsed(), upper_});
        }
        if (max_nodes_ && nodes_ >= max_nodes_) {
            stopped_ = true;
            stop_reason_ = "node budget";
        } else if (const std::string_view reason = stop_.reason(0, 0, upper_); !reason.empty()) {
            stopped_ = true;
            stop_reason_ = reason;
        } else if (static_cast<double>(memo_bytes()) > memory_budget_) {
            stopped_ = true;
            stop_reason_ = "memory budget";
        }
        return stopped_;
    }

    // Explores the prefix's subtree. Returns false when the subtree holds no feasible completion
    // (a dead end, proven), true otherwise (a completion exists, or it was cut by the bound or
    // the stop).
    bool dfs(std::vector<int>& prefix, const RunState& run, double cost, double node_bound) {
        if (static_cast<int>(prefix.size()) == pb_.n) {
            if (cost < upper_ - 1e-9 * (1 + std::fabs(upper_))) {
                upper_ = cost;
                incumbent_ = prefix;
                improved_ = true;
            }
            return true;
        }
        if (check_stop()) {
            open_bound_ = std::min(open_bound_, node_bound);
            return true;
        }
        std::vector<Child> children;
        ready_.for_each([&](int p) {
            const std::uint8_t dirs = free_[static_cast<std::size_t>(p)];
            if (!dirs) return;
            const StepOutcome step = step_after(pb_, w_, run, p, dirs, assembled_);
            children.push_back(Child{p, 0.0, cost + step.cost, step.after});
        });
        if (children.empty()) return false;
        const PartSet remaining_before = pb_.all - assembled_;
        for (std::size_t k = 0; k < children.size(); ++k) {
            // On thousands of parts the bounds of one node's children take a while: the clock
            // is read between them there.
            if (pb_.n > 128 && (k & 15) == 15 && stop_.reached(0, 0, upper_)) {
                stopped_ = true;
                stop_reason_ = stop_.reason(0, 0, upper_);
                open_bound_ = std::min(open_bound_, node_bound);
                return true;
            }
            Child& c = children[k];
            PartSet remaining = remaining_before;
            remaining.erase(c.part);
            c.bound = c.cost + bound(remaining, c.run);
        }
        std::stable_sort(children.begin(), children.end(), [](const Child& a, const Child& b) { return a.bound < b.bound; });
        if (prefix.empty()) root_bound_ = children.front().bound;
        bool any_alive = false;
        for (std::size_t k = 0; k < children.size(); ++k) {
            const Child& c = children[k];
            if (stopped_) {
                open_bound_ = std::min(open_bound_, c.bound);
                any_alive = true;
                continue;
            }
            if (c.bound >= upper_ - 1e-9 * (1 + std::fabs(upper_))) {
                any_alive = true;  // not proven dead: cut
                break;            // the rest are sorted, no better
            }
            place(c.part);
            bool alive = true;
            if (pb_.has_interference && (stuck_ > 0 || dead_.count(assembled_))) {
                alive = false;  // a part left with no free direction, or a set proven dead
            } else if (pb_.has_interference && !can_complete(pb_, assembled_)) {
                alive = false;
                dead_.insert(assembled_);
            } else {
                StateKey key{assembled_, c.part, c.run.dir_run, c.run.tool_run};
                auto [it, inserted] = memo_.try_emplace(std::move(key), c.cost);
                if (!inserted && it->second <= c.cost + 1e-12 * (1 + std::fabs(c.cost))) {
                    unplace(c.part);
                    any_alive = true;  // the state's completions are those of the one seen before
                    continue;
                }
                it->second = c.cost;
                prefix.push_back(c.part);
                alive = dfs(prefix, c.run, c.cost, c.bound);
                prefix.pop_back();
                if (!alive && pb_.has_interference && !stopped_) dead_.insert(assembled_);
            }
            unplace(c.part);
            any_alive = any_alive || alive;
            if (stopped_) open_bound_ = std::min(open_bound_, c.bound);
        }
        return any_alive;
    }

    const Problem& pb_;
    const LinearWeights& w_;
    const StopCondition& stop_;
    double memory_budget_;
    Observer* observer_;
    PartSet assembled_, ready_;
    std::vector<int> missing_;
    std::vector<std::uint8_t> free_;
    int stuck_ = 0;
    std::vector<std::pair<int, std::uint8_t>> log_;
    std::vector<std::size_t> log_mark_;
    bool travel_ = false;
    double largest_arc_ = 0;
    static constexpr std::size_t assignment_limit = 600;  // O(m^3) once, at the root
    double assignment_travel_ = -infinity;
    std::vector<std::vector<std::pair<double, int>>> in_arcs_, out_arcs_;
    std::vector<int> stability_in_;
    std::size_t words_ = 1;
    std::unordered_map<StateKey, double, StateKeyHash> memo_;
    std::unordered_set<PartSet> dead_;
    std::vector<int> incumbent_;
    double upper_ = infinity;
    double open_bound_ = infinity;
    double root_bound_ = -infinity;
    std::uint64_t nodes_ = 0;
    std::uint64_t max_nodes_ = 0;
    bool stopped_ = false;
    bool improved_ = false;
    std::string stop_reason_;
};

double weighted_cost(const Problem& pb, const LinearWeights& w, const std::vector<int>& sequence) {
    PrefixStateOf<PartSet> state{pb.empty_set(), RunState{}};
    double total = 0;
    for (int p : sequence) {
        auto next = append(pb, w, state, p);
        if (!next) return infinity;
        total += next->second.cost;
        state = std::move(next->first);
    }
    return total;
}

}  // namespace

SolveResult BranchAndBound::solve(const Problem& pb, const Objective& objective, const StopCondition& stop,
                                  const SolverSettings& settings, Observer* observer) const {
    const double memory_mb = settings.value(parameters::max_memory_mb);
    const double warm_start_share = settings.value(parameters::warm_start);
    const double polish_share = settings.value(parameters::polish);
    SolveResult result;
    result.seed = settings.seed;
    const LinearWeights& w = objective.weights;
    // With a time limit the search keeps the last `polish` share of it: when it cannot prove the
    // optimum in time, ils spends that share looking for a better sequence than the incumbent.
    StopCondition search_stop = stop;
    if (stop.max_seconds > 0) search_stop.max_seconds = stop.max_seconds * (1 - polish_share);
    Search search(pb, w, search_stop, memory_mb * 1024 * 1024, observer);
    // ils with its registered defaults; its own round budget would end it before the time does.
    const SolverSettings ils_settings = without_round_limit(settings.seed);
    if (settings.value(parameters::max_nodes) > 0)
        search.set_node_budget(static_cast<std::uint64_t>(settings.value(parameters::max_nodes)));
    // The first incumbent: a short iterated local search.
    {
        StopCondition warm;
        warm.stop_now = stop.stop_now;
        // Enough for ils to reach a good local optimum on a few hundred parts, and no more than
        // a share of the time limit. Its SOP-3-exchange counts every priced move, which costs
        // far less than evaluating a sequence, so it gets ten times the budget.
        const std::uint64_t per_square = IteratedLocalSearch::uses_exchange(pb, w) ? 200 : 20;
        warm.max_evaluations = per_square * static_cast<std::uint64_t>(pb.n) * static_cast<std::uint64_t>(pb.n) + 1000;
        if (stop.max_seconds > 0) warm.max_seconds = std::max(0.01, warm_start_share * stop.max_seconds);
        warm.start();
        const SolveResult start = IteratedLocalSearch{}.solve(pb, objective, warm, ils_settings, nullptr);
        if (!start.best.empty() && is_feasible(pb, start.best)) {
            const double c = weighted_cost(pb, w, start.best);
            if (std::isfinite(c)) search.set_incumbent(start.best, c);
        }
        result.evaluations += start.evaluations;
    }
    const bool complete = search.run();
    if (observer)
        observer->on_progress(
            Progress{complete ? 1.0 : stop.fraction_used(0, 0), result.evaluations, stop.elapsed(), search.upper()});
    ExactSummary summary;
    summary.complete = complete;
    summary.counted = false;
    summary.states = search.nodes();
    result.iterations = search.nodes();
    if (!search.incumbent().empty()) result.best = search.incumbent();
    if (complete) {
        if (result.best.empty()) {
            result.status = Status::Infeasible;
            result.message = find_feasible_sequence(pb).reason;
            summary.lower_bound = infinity;
        } else {
            result.status = Status::Optimal;
            summary.optimal_weighted_cost = search.upper();
            summary.lower_bound = search.upper();
            summary.optimal_list.push_back(result.best);
            if (settings.max_solutions <= 0) summary.optimal_list.clear();
        }
    } else {
        summary.lower_bound = std::max(std::min(search.open_bound(), search.upper()), search.assignment_bound());
        double upper = search.upper();
        if (stop.max_seconds > 0 && polish_share > 0 && search.stop_reason() == "time limit") {
            const SolveResult polished = IteratedLocalSearch{}.solve(pb, objective, stop, ils_settings, nullptr);
            result.evaluations += polished.evaluations;
            if (!polished.best.empty() && is_feasible(pb, polished.best)) {
                const double c = weighted_cost(pb, w, polished.best);
                if (c < upper) {
                    upper = c;
                    result.best = polished.best;
                }
            }
        }
        if (result.best.empty()) {
            const auto& witness = find_witness(pb);
            if (witness) result.best = *witness;
        }
        result.status = result.best.empty() ? Status::Stopped : Status::Timeout;
        const double gap = std::isfinite(upper) && std::fabs(upper) > 1e-12
                               ? (upper - summary.lower_bound) / std::fabs(upper)
                               : infinity;
        result.message = fmt::format("stopped by the {} after {} nodes ({:.0f} MB of memo); best weighted cost {:.6g}, "
                                     "lower bound {:.6g}, gap {:.2f}%",
                                     search.stop_reason(), search.nodes(), search.memo_bytes() / 1048576.0, upper,
                                     summary.lower_bound, 100 * gap);
    }
    if (observer && !result.best.empty()) {
        HistoryPoint point;
        point.evaluations = result.evaluations;
        point.seconds = stop.elapsed();
        point.best_cost = search.upper();
        observer->on_improvement(point);
    }
    result.exact = std::move(summary);
    result.seconds = stop.elapsed();
    finish_result(result, pb, objective);
    return result;
}

SolverInfo branch_and_bound_info() {
    return {.id = "bnb",
            .name = "Branch and bound",
            .description =
                "depth-first branch and bound: admissible bounds for every objective term, dominance between prefixes with the "
                "same set and state, dead ends pruned; proves the optimum or reports a bound and the gap",
            .reference = "Gonggiatgul et al. 2023 (branch and bound for the sequential ordering problem)",
            // Its incumbent comes from a seeded local search: which optimum it returns, and what
            // it returns when stopped, follow the seed.
            .traits = {.exact = true, .proves_optimality = true, .stochastic = true},
            .params = {parameters::max_memory_mb, parameters::warm_start, parameters::polish, parameters::max_nodes},
            .factory = [] { return std::make_unique<BranchAndBound>(); }};
}

}  // namespace asmplan
