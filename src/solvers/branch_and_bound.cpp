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
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "constraints/disassembly.hpp"
#include "constraints/feasibility.hpp"
#include "constraints/frontier.hpp"
#include "objective/step_cost.hpp"
#include "solvers/completion_bound.hpp"
#include "solvers/iterated_local_search.hpp"
#include "solvers/operators.hpp"
#include "solvers/registry.hpp"
#include "solvers/sharded_map.hpp"
#include "solvers/state_memo.hpp"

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
                           .meaning =
                               "share of the time limit given to ils for the first incumbent (0: no ils, the "
                               "search finds its own)"};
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
// Tasks per thread when the tree is cut for threads: enough that a thread that drew small
// subtrees takes more while another works through a large one.
constexpr int tasks_per_thread = 64;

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

// A subtree of the search given to one worker: a feasible prefix and its run state.
struct Task {
    std::vector<int> prefix;
    RunState run;
    double cost = 0;
    double bound = 0;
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

// One worker: the depth-first search of one task at a time, with its own prefix state. With
// `proven`, the memo of a finished search, a prefix that reached a state more cheaply before is
// cut at once (first_optimal).
class Search {
public:
    Search(Shared& shared, Observer* observer, const StateMemo<double>* proven = nullptr)
        : shared_(shared),
          pb_(shared.pb),
          observer_(observer),
          proven_(proven),
          assembled_(pb_.empty_set()),
          ready_(pb_.empty_set()),
          missing_(pb_.predecessor_count),
          free_(pb_.direction_mask) {
        const auto n = static_cast<std::size_t>(pb_.n);
        for (int p = 0; p < pb_.n; ++p)
            if (missing_[static_cast<std::size_t>(p)] == 0) ready_.insert(p);
        for (std::size_t p = 0; p < n; ++p)
            if (free_[p] == 0) ++stuck_;
    }

    double root_bound() const { return bound_.after(pb_.all, RunState{}) + base_bound(); }
    double base_bound() const { return pb_.base >= 0 ? std::min(0.0, -shared_.w.base_first) : 0.0; }

    // The whole tree as one task.
    void run_all() {
        std::vector<int> prefix;
        dfs(prefix, RunState{}, 0.0, root_bound());
    }

    // The feasible prefixes of `depth` parts, in the order the search would meet them, each
    // with its bound; those the incumbent already beats are left out. Sets proven dead on the
    // way are remembered.
    std::vector<Task> tasks_at(int depth) {
        std::vector<Task> tasks;
        std::vector<int> prefix;
        collect(prefix, RunState{}, 0.0, root_bound(), depth, tasks);
        return tasks;
    }

    // Takes tasks in their order until none is left or the search stops; the bounds of tasks
    // taken after the stop are part of the open bound.
    void run_tasks(const std::vector<Task>& tasks, std::atomic<std::size_t>& next) {
        for (;;) {
            const std::size_t k = next.fetch_add(1, std::memory_order_relaxed);
            if (k >= tasks.size()) return;
            const Task& task = tasks[k];
            if (shared_.stopped.load(std::memory_order_relaxed)) {
                open_bound_ = std::min(open_bound_, task.bound);
                continue;
            }
            if (cut(task.bound)) continue;
            for (int p : task.prefix) place(p);
            const int last = task.prefix.back();
            if (!dominated(last, task.run, task.cost)) {
                std::vector<int> prefix = task.prefix;
                const bool alive = dfs(prefix, task.run, task.cost, task.bound);
                if (!alive && pb_.has_interference && !stopped()) shared_.dead.insert(assembled_, true);
            }
            for (auto p = task.prefix.rbegin(); p != task.prefix.rend(); ++p) unplace(*p);
        }
    }

    double open_bound() const { return open_bound_; }
    std::uint64_t nodes() const { return nodes_; }

private:
    struct Child {
        int part;
        double bound;  // lower bound on any completion through this child
        double cost;   // cost of the prefix with it
        RunState run;
    };

    bool stopped() const { return shared_.stopped.load(std::memory_order_relaxed); }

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

    // Whether the incumbent (or the K-th best value) makes a node with this bound useless.
    bool cut(double bound) {
        shared_.refresh(cutoff_);
        const double c = cutoff_.value;
        return bound >= c - 1e-9 * (1 + std::fabs(c));
    }

    // Whether the prefix just placed, ending with `last` at `cost`, is dominated by the prefixes
    // that reached its state before (see the header); if not, it is remembered.
    bool dominated(int last, const RunState& run, double cost) {
        if (shared_.best_count == 1) {
            const double tolerance = 1e-12 * (1 + std::fabs(cost));
            if (proven_) {
                const std::optional<double> least = proven_->find(assembled_, last, run.dir_run, run.tool_run);
                if (least && *least < cost - tolerance) return true;
            }
            return shared_.memo.visit(assembled_, last, run.dir_run, run.tool_run, cost, [&](double& reached, bool inserted) {
                if (inserted) return false;
                if (reached <= cost + tolerance) return true;
                reached = cost;
                return false;
            });
        }
        std::vector<double>& costs = shared_.ranked_memo[StateKey{assembled_, last, run.dir_run, run.tool_run}];
        for (double c : costs)
            if (Shared::same_value(c, cost)) return true;
        if (costs.size() >= shared_.best_count && costs.back() < cost) return true;
        costs.insert(std::upper_bound(costs.begin(), costs.end(), cost), cost);
        if (costs.size() > shared_.best_count) costs.pop_back();
        return false;
    }

    bool check_stop() {
        if (stopped()) return true;
        // A node of a product of thousands of parts costs milliseconds: the clock is read at
        // every node there, every 256 nodes on small products.
        ++nodes_;
        const std::uint64_t step = pb_.n <= 128 && shared_.max_nodes == 0 ? 256 : 1;
        if (nodes_ % step != 0) return false;
        const std::uint64_t total = shared_.nodes.fetch_add(step, std::memory_order_relaxed) + step;
        // Progress is the share of the time or node budget spent: a tree search cannot say how
        // much of its tree is left.
        const double upper = shared_.upper_now();
        if (observer_) {
            double fraction = shared_.stop.fraction_used(0, 0);
            if (shared_.max_nodes)
                fraction = std::max(fraction, static_cast<double>(total) / static_cast<double>(shared_.max_nodes));
            observer_->on_progress(Progress{std::min(1.0, fraction), 0, shared_.stop.elapsed(), upper});
        }
        if (shared_.max_nodes && total >= shared_.max_nodes) shared_.stop_with("node budget");
        else if (const std::string_view reason = shared_.stop.reason(0, 0, upper); !reason.empty()) shared_.stop_with(reason);
        else if (static_cast<double>(shared_.memo_bytes()) > shared_.memory_budget) shared_.stop_with("memory budget");
        return stopped();
    }

    // The children of the current prefix that can go in now, sorted by their bounds (stable:
    // the order of the ready set among equal bounds). False when the stop came while bounding.
    bool children_of(const RunState& run, double cost, std::vector<Child>& children) {
        ready_.for_each([&](int p) {
            const std::uint8_t dirs = free_[static_cast<std::size_t>(p)];
            if (!dirs) return;
            const StepOutcome step = step_after(pb_, shared_.w, run, p, dirs, assembled_);
            children.push_back(Child{p, 0.0, cost + step.cost, step.after});
        });
        const PartSet remaining_before = pb_.all - assembled_;
        child_parts_.clear();
        for (const Child& c : children) child_parts_.push_back(c.part);
        bound_.travel_after_each(remaining_before, child_parts_, child_travel_);
        for (std::size_t k = 0; k < children.size(); ++k) {
            // On thousands of parts the bounds of one node's children take a while: the clock
            // is read between them there.
            if (pb_.n > 128 && (k & 15) == 15) {
                if (const std::string_view reason = shared_.stop.reason(0, 0, shared_.upper_now()); !reason.empty())
                    shared_.stop_with(reason);
                if (stopped()) return false;
            }
            Child& c = children[k];
            PartSet remaining = remaining_before;
            remaining.erase(c.part);
            c.bound = c.cost + child_travel_[k] + bound_.after(remaining, c.run, false);
        }
        std::stable_sort(children.begin(), children.end(), [](const Child& a, const Child& b) { return a.bound < b.bound; });
        return true;
    }

    // After placing a child: whether the set is dead (a part left with no free direction, a set
    // proven dead, or one greedy disassembly refutes), remembering a refuted one.
    bool dead_now() {
        if (!pb_.has_interference) return false;
        if (stuck_ > 0 || shared_.dead.contains(assembled_)) return true;
        if (can_complete(pb_, assembled_)) return false;
        shared_.dead.insert(assembled_, true);
        return true;
    }

    // Explores the prefix's subtree. Returns false when the subtree holds no feasible completion
    // (a dead end, proven), true otherwise (a completion exists, or it was cut by the bound or
    // the stop).
    bool dfs(std::vector<int>& prefix, const RunState& run, double cost, double node_bound) {
        if (static_cast<int>(prefix.size()) == pb_.n) {
            shared_.offer(prefix, cost, true);
            return true;
        }
        if (check_stop()) {
            open_bound_ = std::min(open_bound_, node_bound);
            return true;
        }
        std::vector<Child> children;
        if (!children_of(run, cost, children)) {
            open_bound_ = std::min(open_bound_, node_bound);
            return true;
        }
        if (children.empty()) return false;
        bool any_alive = false;
        for (const Child& c : children) {
            if (stopped()) {
                open_bound_ = std::min(open_bound_, c.bound);
                any_alive = true;
                continue;
            }
            if (cut(c.bound)) {
                any_alive = true;  // not proven dead: cut
                break;             // the rest are sorted, no better
            }
            place(c.part);
            bool alive = false;
            if (!dead_now()) {
                if (dominated(c.part, c.run, c.cost)) {
                    unplace(c.part);
                    any_alive = true;  // the state's completions are those of the one seen before
                    continue;
                }
                prefix.push_back(c.part);
                alive = dfs(prefix, c.run, c.cost, c.bound);
                prefix.pop_back();
                if (!alive && pb_.has_interference && !stopped()) shared_.dead.insert(assembled_, true);
            }
            unplace(c.part);
            any_alive = any_alive || alive;
            if (stopped()) open_bound_ = std::min(open_bound_, c.bound);
        }
        return any_alive;
    }

    // tasks_at's walk: the tree down to `depth` parts, cut by the bound and by dead sets only.
    bool collect(std::vector<int>& prefix, const RunState& run, double cost, double node_bound, int depth,
                 std::vector<Task>& tasks) {
        if (static_cast<int>(prefix.size()) == depth) {
            tasks.push_back(Task{prefix, run, cost, node_bound});
            return true;
        }
        std::vector<Child> children;
        children_of(run, cost, children);
        if (children.empty()) return false;
        bool any_alive = false;
        for (const Child& c : children) {
            if (cut(c.bound)) {
                any_alive = true;
                break;
            }
            place(c.part);
            bool alive = false;
            if (!dead_now()) {
                prefix.push_back(c.part);
                alive = collect(prefix, c.run, c.cost, c.bound, depth, tasks);
                prefix.pop_back();
                if (!alive && pb_.has_interference) shared_.dead.insert(assembled_, true);
            }
            unplace(c.part);
            any_alive = any_alive || alive;
        }
        return any_alive;
    }

    Shared& shared_;
    const Problem& pb_;
    const CompletionBound& bound_ = shared_.bound;
    Observer* observer_;
    const StateMemo<double>* proven_;
    Shared::Cutoff cutoff_;
    PartSet assembled_, ready_;
    std::vector<int> missing_;
    std::vector<std::uint8_t> free_;
    int stuck_ = 0;
    std::vector<std::pair<int, std::uint8_t>> log_;
    std::vector<std::size_t> log_mark_;
    double open_bound_ = infinity;
    std::uint64_t nodes_ = 0;
    std::vector<int> child_parts_;
    std::vector<double> child_travel_;
};

// The whole search: one worker on the whole tree, or with threads the tree cut into tasks at the
// shallowest depth that gives each thread many of them, taken in order by the workers.
struct SearchOutcome {
    bool complete = false;
    double open_bound = infinity;
    std::uint64_t nodes = 0;
};

SearchOutcome run_search(Shared& shared, int threads, Observer* observer) {
    SearchOutcome out;
    Search main_worker(shared, observer);
    if (threads <= 1 || shared.pb.n < 3) {
        main_worker.run_all();
        out.open_bound = main_worker.open_bound();
        out.nodes = main_worker.nodes();
        out.complete = !shared.stopped.load();
        return out;
    }
    const auto wanted = static_cast<std::size_t>(tasks_per_thread * threads);
    std::vector<Task> tasks;
    for (int depth = 1; depth < shared.pb.n; ++depth) {
        tasks = main_worker.tasks_at(depth);
        if (tasks.size() >= wanted || tasks.empty()) break;
    }
    std::atomic<std::size_t> next{0};
    std::vector<std::unique_ptr<Search>> helpers;
    for (int t = 1; t < threads; ++t) helpers.push_back(std::make_unique<Search>(shared, nullptr));
    std::vector<std::exception_ptr> errors(helpers.size() + 1);
    std::vector<std::thread> running;
    for (std::size_t t = 0; t < helpers.size(); ++t)
        running.emplace_back([&, t] {
            try {
                helpers[t]->run_tasks(tasks, next);
            } catch (...) {
                errors[t + 1] = std::current_exception();
                shared.stop_with("error");
            }
        });
    try {
        main_worker.run_tasks(tasks, next);
    } catch (...) {
        errors[0] = std::current_exception();
        shared.stop_with("error");
    }
    for (auto& thread : running) thread.join();
    for (const auto& error : errors)
        if (error) std::rethrow_exception(error);
    out.open_bound = main_worker.open_bound();
    out.nodes = main_worker.nodes();
    for (const auto& h : helpers) {
        out.open_bound = std::min(out.open_bound, h->open_bound());
        out.nodes += h->nodes();
    }
    for (std::size_t k = std::min(next.load(), tasks.size()); k < tasks.size(); ++k)
        out.open_bound = std::min(out.open_bound, tasks[k].bound);
    out.complete = !shared.stopped.load();
    return out;
}

// With threads the workers meet the optimal sequences in no fixed order. The one returned is the
// one a single thread returns: the first optimal sequence in the search's order (children by
// their bounds, the first incumbent kept on ties), found by a second, single search cut just
// above the optimum, where a prefix that the finished search saw reach its state more cheaply
// cannot lead to an optimum. The finished search's incumbent if that one is stopped.
std::vector<int> first_optimal(const Shared& proof, double memory_budget_bytes) {
    Shared finder(proof.pb, proof.w, proof.stop, memory_budget_bytes, 1, false);
    const double optimum = proof.upper();
    finder.set_cutoff(optimum + 1e-8 * (1 + std::fabs(optimum)));
    Search search(finder, nullptr, &proof.memo);
    search.run_all();
    return finder.incumbent().empty() || finder.stopped.load() ? proof.incumbent() : finder.incumbent();
}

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
    // The K best are searched by one worker: its dominance keeps K costs per state.
    const int threads = settings.best_count > 1 ? 1 : std::max(1, settings.threads);
    Shared search(pb, w, search_stop, memory_mb * 1024 * 1024, settings.best_count, threads > 1);
    // ils with its registered defaults; its own round budget would end it before the time does.
    SolverSettings ils_settings = without_round_limit(settings.seed);
    ils_settings.best_count = settings.best_count;
    // The sequences of a local search's run: its best, and with K best values those it ranked.
    const auto offer_all = [&](const SolveResult& run) {
        if (!run.best.empty() && is_feasible(pb, run.best)) {
            const double c = weighted_cost(pb, w, run.best);
            if (std::isfinite(c)) search.offer(run.best, c, false);
        }
        for (const RankedSequence& r : run.ranked)
            if (const double c = weighted_cost(pb, w, r.sequence); std::isfinite(c)) search.offer(r.sequence, c, false);
    };
    if (settings.value(parameters::max_nodes) > 0)
        search.max_nodes = static_cast<std::uint64_t>(settings.value(parameters::max_nodes));
    // The first incumbent: a short iterated local search (none with a share of 0).
    if (warm_start_share > 0) {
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
    const SearchOutcome outcome = run_search(search, threads, observer);
    const bool complete = outcome.complete;
    if (observer)
        observer->on_progress(
            Progress{complete ? 1.0 : stop.fraction_used(0, 0), result.evaluations, stop.elapsed(), search.upper()});
    ExactSummary summary;
    summary.complete = complete;
    summary.counted = false;
    summary.states = outcome.nodes;
    result.iterations = outcome.nodes;
    if (!search.incumbent().empty()) result.best = search.incumbent();
    if (complete && threads > 1 && search.improved_by_search()) result.best = first_optimal(search, memory_mb * 1024 * 1024);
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
        summary.lower_bound = std::max(std::min(outcome.open_bound, search.upper()), search.bound.assignment_bound());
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
        result.message = fmt::format(
            "stopped by the {} after {} nodes ({:.0f} MB of memo); best weighted cost {:.6g}, "
            "lower bound {:.6g}, gap {:.2f}%",
            search.stop_reason(), outcome.nodes, search.memo_bytes() / 1048576.0, upper, summary.lower_bound, 100 * gap);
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
            .traits = {.exact = true, .proves_optimality = true, .stochastic = true, .parallel = true},
            .params = {parameters::max_memory_mb, parameters::warm_start, parameters::polish, parameters::max_nodes},
            .factory = [] { return std::make_unique<BranchAndBound>(); }};
}

}  // namespace asmplan
