// SPDX-License-Identifier: Apache-2.0
// The search the branch and bound runs (solvers/branch_and_bound.cpp): depth-first over
// feasible prefixes, on one thread or several, with what its workers share.
//
// Dominance: two prefixes with the same set, the same last part and the same run state have the
// same completions, so a prefix that reaches a state no cheaper than one reached before is cut
// (a memo of the best cost per state, held within a memory budget in MB). Under interference a
// prefix that no feasible sequence starts with is cut at once: the test is exact (greedy
// disassembly, constraints/disassembly.hpp), and the sets it refutes are remembered, so the
// search only grows prefixes that can still be completed.
//
// Reference: the branch and bound for the sequential ordering problem of Gonggiatgul, Shobaki and
// Muyan-Ozcelik 2023 (history-based dominance, in/out-arc and assignment bounds, threads), here
// for asmplan's whole objective. Departures: the assignment (Hungarian) problem is solved only at
// the root, and its potentials price the arcs of every node's in/out-arc bounds
// (solvers/completion_bound.hpp), where the paper re-solves the assignment at each node;
// threads share the work by subtrees taken in order, not by their work stealing; the children
// of a node are bounded in one pass (CompletionBound::travel_after_each); the change-count
// bounds are asmplan's own. A stopped search reports the least bound of the nodes it left open
// (the children not yet explored at every level of the depth-first path), so the gap it reports
// is a proven one.
//
// Threads: the tree is cut into subtrees (tasks) at the shallowest depth that gives each thread
// tasks_per_thread of them, listed in the order the single search meets them; the threads take
// them in that order and share the incumbent, the memo and the dead sets. Which optimal sequence
// is returned must not depend on the threads. A single search returns the first incumbent when
// it is optimal, and otherwise F, the first optimal sequence in its order (children by bound,
// ties in the ready set's order): no node of F is cut, since a cut by the bound needs an
// incumbent as cheap as F found before it (earlier in the order), and a cut by dominance needs
// an earlier prefix reaching the same state at no higher cost, which followed by F's suffix is
// an optimal sequence earlier than F; and no later optimum replaces it (only cheaper ones do).
// With threads, when the search improved on the first incumbent, first_optimal finds F again
// with one thread, cut just above the optimum; a prefix the finished search saw reach its state
// more cheaply is cut too, since F's prefixes are the cheapest ways to their states.
//
// The K best values (best_count > 1): the search keeps the K best distinct values met, each
// with one sequence, and cuts against the K-th of them instead of the incumbent. Dominance then
// cuts a prefix only when its state was reached at the same cost, or at K distinct lower costs:
// K cheaper prefixes followed by the same suffix would give K better distinct values.
//
// Budget: `max_memory_mb` for the memo, `max_nodes` (0: none) for a stop that does not depend on
// the machine; the stop condition (time, target) checked every 256 nodes (every node beyond 128
// parts).
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "constraints/problem.hpp"
#include "objective/objective.hpp"
#include "solvers/completion_bound.hpp"
#include "solvers/sharded_map.hpp"
#include "solvers/solver.hpp"
#include "solvers/state_memo.hpp"

namespace asmplan::prefix_search {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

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

// What the workers of one search share: the incumbent, the K best values, the dominance memo
// (the least cost each state was reached at), the dead sets, the node count and the stop.
class Shared {
public:
    Shared(const Problem& pb, const LinearWeights& w, const StopCondition& stop, double memory_budget_bytes, int best_count,
           bool concurrent)
        : pb(pb),
          w(w),
          stop(stop),
          bound(pb, w),
          memory_budget(memory_budget_bytes),
          best_count(static_cast<std::size_t>(std::max(1, best_count))),
          memo(pb.all.word_count(), concurrent),
          dead(concurrent),
          words(pb.all.word_count()) {}

    const Problem& pb;
    const LinearWeights& w;
    const StopCondition& stop;
    const CompletionBound bound;
    const double memory_budget;
    const std::size_t best_count;
    StateMemo<double> memo;
    std::unordered_map<StateKey, std::vector<double>, StateKeyHash> ranked_memo;  // K > 1, one worker
    ShardedMap<PartSet, bool, std::hash<PartSet>> dead;
    const std::size_t words;
    std::atomic<std::uint64_t> nodes{0};
    std::uint64_t max_nodes = 0;
    std::atomic<bool> stopped{false};

    static bool same_value(double a, double b) { return std::fabs(a - b) <= 1e-9 * (1 + std::fabs(a) + std::fabs(b)); }

    // A complete feasible sequence, from the search or from ils: the incumbent when it is
    // cheaper; one of the K best values when they are asked for.
    void offer(const std::vector<int>& sequence, double cost, bool from_search) {
        const std::lock_guard lock(mutex_);
        if (incumbent_.empty() || cost < upper_ - 1e-9 * (1 + std::fabs(upper_))) {
            upper_ = cost;
            incumbent_ = sequence;
            improved_by_search_ = from_search;
            version_.fetch_add(1, std::memory_order_release);
        }
        if (best_count == 1) return;
        for (const auto& [value, kept] : ranked_)
            if (same_value(value, cost)) return;
        const auto at =
            std::upper_bound(ranked_.begin(), ranked_.end(), cost, [](double c, const auto& e) { return c < e.first; });
        ranked_.insert(at, {cost, sequence});
        if (ranked_.size() > best_count) ranked_.pop_back();
        version_.fetch_add(1, std::memory_order_release);
    }

    // What a node's bound must beat: a worker's copy, refreshed when the version moves.
    struct Cutoff {
        double value = infinity;
        std::uint64_t version = ~std::uint64_t{0};
    };
    void refresh(Cutoff& c) const {
        const std::uint64_t v = version_.load(std::memory_order_acquire);
        if (v == c.version) return;
        const std::lock_guard lock(mutex_);
        c.version = version_.load(std::memory_order_relaxed);
        if (best_count == 1) c.value = upper_;
        else c.value = ranked_.size() < best_count ? infinity : ranked_.back().first;
    }

    void stop_with(std::string_view reason) {
        const std::lock_guard lock(mutex_);
        if (stop_reason_.empty()) stop_reason_ = reason;
        stopped.store(true, std::memory_order_relaxed);
    }
    std::string stop_reason() const {
        const std::lock_guard lock(mutex_);
        return stop_reason_;
    }

    // Called when no worker runs any more.
    const std::vector<int>& incumbent() const { return incumbent_; }
    double upper() const { return upper_; }
    bool improved_by_search() const { return improved_by_search_; }
    /// Only sequences cheaper than `value` are wanted (before any is offered).
    void set_cutoff(double value) { upper_ = value; }
    const std::vector<std::pair<double, std::vector<int>>>& ranked() const { return ranked_; }
    double upper_now() const {
        const std::lock_guard lock(mutex_);
        return upper_;
    }

    // What a K-best memo entry takes: the node (key, a vector of up to K costs, next pointer,
    // cached hash), its bucket, the allocators' headers, and the key's words when they do not
    // fit in the set itself.
    std::size_t ranked_entry_bytes() const {
        const std::size_t heap_words = words > 2 ? words * sizeof(std::uint64_t) + 16 : 0;
        return sizeof(std::pair<const StateKey, std::vector<double>>) + 2 * sizeof(void*) + 16 + sizeof(void*) + heap_words + 16 +
               8 * best_count;
    }
    // What a dead set takes, likewise.
    std::size_t dead_entry_bytes() const {
        const std::size_t heap_words = words > 2 ? words * sizeof(std::uint64_t) + 16 : 0;
        return sizeof(std::pair<const PartSet, bool>) + 2 * sizeof(void*) + 16 + sizeof(void*) + heap_words;
    }
    std::size_t memo_bytes() const {
        return memo.bytes() + ranked_memo.size() * ranked_entry_bytes() + dead.size() * dead_entry_bytes();
    }

private:
    mutable std::mutex mutex_;
    std::atomic<std::uint64_t> version_{0};
    std::vector<int> incumbent_;
    double upper_ = infinity;
    bool improved_by_search_ = false;
    std::vector<std::pair<double, std::vector<int>>> ranked_;  // K > 1
    std::string stop_reason_;
};

// The whole search: one worker on the whole tree, or with threads the tree cut into tasks at the
// shallowest depth that gives each thread many of them, taken in order by the workers.
struct SearchOutcome {
    bool complete = false;
    double open_bound = infinity;
    std::uint64_t nodes = 0;
};

/// Runs the search on `threads` threads (one worker on the whole tree when 1).
SearchOutcome run_search(Shared& shared, int threads, Observer* observer);

/// The first optimal sequence in the single search's order, after a finished search (see the
/// header); the finished search's incumbent if this one is stopped.
std::vector<int> first_optimal(const Shared& proof, double memory_budget_bytes);

}  // namespace asmplan::prefix_search
