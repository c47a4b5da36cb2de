// SPDX-License-Identifier: Apache-2.0
// Exact solver for larger products: depth-first branch and bound over feasible prefixes.
//
// A node is a feasible prefix; its children append one part that can go in now. The search
// keeps the best complete sequence (the incumbent, first from a short run of `ils`) and cuts a
// node whose cost so far plus a lower bound on what is left cannot beat it. The bound is the sum
// of one admissible bound per objective term (solvers/completion_bound.hpp).
// Dominance: two prefixes with the same set, the same last part and the same run state have the
// same completions, so a prefix that reaches a state no cheaper than one reached before is cut
// (a memo of the best cost per state, held within a memory budget in MB). Under interference a
// prefix that no feasible sequence starts with is cut at once: the test is exact (greedy
// disassembly, constraints/disassembly.hpp), and the sets it refutes are remembered, so the
// search only grows prefixes that can still be completed.
//
// Reference: the branch and bound for the sequential ordering problem of Gonggiatgul, Shobaki and
// Muyan-Ozcelik 2023 (history-based dominance, in/out-arc and assignment bounds, threads), here
// for asmplan's whole objective. Departures: the assignment (Hungarian) bound only at the root,
// and no threads; the change-count bounds are asmplan's own. A stopped search reports the least bound of the nodes
// it left open (the children not yet explored at every level of the depth-first path), so the
// gap it reports is a proven one.
//
// The K best values (best_count > 1): the search keeps the K best distinct values met, each
// with one sequence, and cuts against the K-th of them instead of the incumbent. Dominance then
// cuts a prefix only when its state was reached at the same cost, or at K distinct lower costs:
// K cheaper prefixes followed by the same suffix would give K better distinct values.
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
#include "solvers/completion_bound.hpp"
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

class Search {
public:
    Search(const Problem& pb, const LinearWeights& w, const StopCondition& stop, double memory_budget_bytes, int best_count,
           Observer* observer)
        : pb_(pb),
          w_(w),
          stop_(stop),
          memory_budget_(memory_budget_bytes),
          best_count_(static_cast<std::size_t>(std::max(1, best_count))),
          observer_(observer),
          bound_(pb, w),
          assembled_(pb.empty_set()),
          ready_(pb.empty_set()),
          missing_(pb.predecessor_count),
          free_(pb.direction_mask) {
        const auto n = static_cast<std::size_t>(pb.n);
        for (int p = 0; p < pb.n; ++p)
            if (missing_[static_cast<std::size_t>(p)] == 0) ready_.insert(p);
        for (std::size_t p = 0; p < n; ++p)
            if (free_[p] == 0) ++stuck_;
        words_ = pb.all.word_count();
    }

    void set_node_budget(std::uint64_t nodes) { max_nodes_ = nodes; }

    // A complete feasible sequence and its weighted cost: the incumbent when it is better, one
    // of the K best values when they are asked for.
    void offer(const std::vector<int>& sequence, double cost) {
        if (incumbent_.empty() || cost < upper_ - 1e-9 * (1 + std::fabs(upper_))) {
            upper_ = cost;
            incumbent_ = sequence;
        }
        if (best_count_ == 1) return;
        for (const auto& [value, kept] : ranked_)
            if (same_value(value, cost)) return;
        const auto at =
            std::upper_bound(ranked_.begin(), ranked_.end(), cost, [](double c, const auto& e) { return c < e.first; });
        ranked_.insert(at, {cost, sequence});
        if (ranked_.size() > best_count_) ranked_.pop_back();
    }

    // Returns true when the whole tree was searched.
    bool run() {
        std::vector<int> prefix;
        const double base = pb_.base >= 0 ? std::min(0.0, -w_.base_first) : 0.0;
        dfs(prefix, RunState{}, 0.0, bound_.after(pb_.all, RunState{}) + base);
        return !stopped_;
    }

    const std::vector<int>& incumbent() const { return incumbent_; }
    double upper() const { return upper_; }
    /// The K best distinct weighted costs met, each with one sequence, best first (K > 1).
    const std::vector<std::pair<double, std::vector<int>>>& ranked() const { return ranked_; }
    double open_bound() const { return open_bound_; }
    double root_bound() const { return root_bound_; }
    double assignment_bound() const { return bound_.assignment_bound(); }
    std::uint64_t nodes() const { return nodes_; }
    std::size_t memo_bytes() const {
        return (memo_.size() + ranked_memo_.size()) * entry_bytes() + ranked_memo_.size() * ranked_entry_bytes() +
               dead_.size() * dead_entry_bytes();
    }
    const std::string& stop_reason() const { return stop_reason_; }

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
    // A K-best memo entry also holds a vector of up to K costs (its header and heap block).
    std::size_t ranked_entry_bytes() const { return sizeof(std::vector<double>) + 16 + 8 * best_count_; }
    std::size_t dead_entry_bytes() const {
        const std::size_t heap_words = words_ > 2 ? words_ * sizeof(std::uint64_t) + 16 : 0;
        return sizeof(PartSet) + 2 * sizeof(void*) + 16 + sizeof(void*) + heap_words;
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

    static bool same_value(double a, double b) { return std::fabs(a - b) <= 1e-9 * (1 + std::fabs(a) + std::fabs(b)); }

    // What a node's bound must beat: the incumbent, or with K best values the K-th of them.
    double cutoff() const {
        if (best_count_ == 1) return upper_;
        return ranked_.size() < best_count_ ? infinity : ranked_.back().first;
    }

    // Whether a prefix reaching `key` at `cost` is dominated by the prefixes that reached it
    // before (see the header); if not, it is remembered.
    bool dominated(StateKey key, double cost) {
        if (best_count_ == 1) {
            auto [it, inserted] = memo_.try_emplace(std::move(key), cost);
            if (!inserted && it->second <= cost + 1e-12 * (1 + std::fabs(cost))) return true;
            it->second = cost;
            return false;
        }
        std::vector<double>& costs = ranked_memo_[std::move(key)];
        for (double c : costs)
            if (same_value(c, cost)) return true;
        if (costs.size() >= best_count_ && costs.back() < cost) return true;
        costs.insert(std::upper_bound(costs.begin(), costs.end(), cost), cost);
        if (costs.size() > best_count_) costs.pop_back();
        return false;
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
            offer(prefix, cost);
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
            c.bound = c.cost + bound_.after(remaining, c.run);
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
            if (const double cut = cutoff(); c.bound >= cut - 1e-9 * (1 + std::fabs(cut))) {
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
                if (dominated(StateKey{assembled_, c.part, c.run.dir_run, c.run.tool_run}, c.cost)) {
                    unplace(c.part);
                    any_alive = true;  // the state's completions are those of the one seen before
                    continue;
                }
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
    std::size_t best_count_;
    Observer* observer_;
    CompletionBound bound_;
    PartSet assembled_, ready_;
    std::vector<int> missing_;
    std::vector<std::uint8_t> free_;
    int stuck_ = 0;
    std::vector<std::pair<int, std::uint8_t>> log_;
    std::vector<std::size_t> log_mark_;
    std::size_t words_ = 1;
    std::unordered_map<StateKey, double, StateKeyHash> memo_;
    std::unordered_map<StateKey, std::vector<double>, StateKeyHash> ranked_memo_;  // K > 1
    std::vector<std::pair<double, std::vector<int>>> ranked_;                      // K > 1
    std::unordered_set<PartSet> dead_;
    std::vector<int> incumbent_;
    double upper_ = infinity;
    double open_bound_ = infinity;
    double root_bound_ = -infinity;
    std::uint64_t nodes_ = 0;
    std::uint64_t max_nodes_ = 0;
    bool stopped_ = false;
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
    Search search(pb, w, search_stop, memory_mb * 1024 * 1024, settings.best_count, observer);
    // ils with its registered defaults; its own round budget would end it before the time does.
    SolverSettings ils_settings = without_round_limit(settings.seed);
    ils_settings.best_count = settings.best_count;
    // The sequences of a local search's run: its best, and with K best values those it ranked.
    const auto offer_all = [&](const SolveResult& run) {
        if (!run.best.empty() && is_feasible(pb, run.best)) {
            const double c = weighted_cost(pb, w, run.best);
            if (std::isfinite(c)) search.offer(run.best, c);
        }
        for (const RankedSequence& r : run.ranked)
            if (const double c = weighted_cost(pb, w, r.sequence); std::isfinite(c)) search.offer(r.sequence, c);
    };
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
        offer_all(start);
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
        if (stop.max_seconds > 0 && polish_share > 0 && search.stop_reason() == "time limit") {
            const SolveResult polished = IteratedLocalSearch{}.solve(pb, objective, stop, ils_settings, nullptr);
            result.evaluations += polished.evaluations;
            offer_all(polished);
            if (!search.incumbent().empty()) result.best = search.incumbent();
        }
        const double upper = search.upper();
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
    if (settings.best_count > 1) {
        for (const auto& [cost, sequence] : search.ranked()) result.ranked.push_back(RankedSequence{sequence, {}, cost, 0});
        // The first value is the best; its sequence is the one returned as the best.
        if (!result.ranked.empty() && !result.best.empty()) result.ranked.front().sequence = result.best;
        result.ranking_proven = complete;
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
