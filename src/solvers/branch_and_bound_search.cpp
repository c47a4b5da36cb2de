// SPDX-License-Identifier: Apache-2.0
#include "solvers/branch_and_bound_search.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <thread>

#include "constraints/disassembly.hpp"
#include "objective/step_cost.hpp"

namespace asmplan::prefix_search {

namespace {

// Tasks per thread when the tree is cut for threads: enough that a thread that drew small
// subtrees takes more while another works through a large one.
constexpr int tasks_per_thread = 64;

// A subtree of the search given to one worker: a feasible prefix and its run state.
struct Task {
    std::vector<int> prefix;
    RunState run;
    double cost = 0;
    double bound = 0;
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

}  // namespace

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

}  // namespace asmplan::prefix_search
