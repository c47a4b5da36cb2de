// SPDX-License-Identifier: Apache-2.0
// Exact solver: forward dynamic programming over feasible partial sequences.
//
// The idea: a sequence's cost under any objective here is, on feasible sequences, a sum of step
// terms (changes, stability of the consecutive pair, travel, separations) plus a position term
// (base first). The greedy run rule of objective/metrics.hpp makes the fewest changes of a
// prefix a function of the prefix alone, so the state after k steps is
//   (assembled set S, last part, direction run mask, tool run mask)
// and every sequence follows exactly one path of states. Layer k holds the states with |S| = k,
// each with the least cost to reach it, the number of prefixes that reach it at that cost, and
// the number of feasible prefixes that reach it at all. Summing over the last layer gives the
// proven optimum, the number of optimal sequences and the number of feasible sequences; the
// kept layers are walked backwards to list optimal sequences.
//
// Reference: none of the papers has an exact method beyond brute force (Lakshman and Yatindra 2017 Appendix [2],
// 27.68 min for 12 parts); this is the classic Held-Karp style DP over subsets, with the
// choice state added.
//
// Dead ends: a set that no feasible sequence starts with is never kept. The test is exact and
// polynomial (greedy disassembly, constraints/disassembly.hpp), made once per new set, so every
// state kept lies on a feasible sequence and a product whose parts block each other does not
// fill the layers with sets that lead nowhere.
//
// The K best values (best_count > 1): a state keeps, besides its least cost, the K least
// distinct costs of the prefixes that reach it. A complete sequence whose value is among the K
// best distinct values has, at each of its states, a prefix cost among that state's K least
// (K cheaper distinct prefixes there, each followed by the same suffix, would give K better
// distinct values), so the last layer's lists hold the K best values, and each is traced back
// to one sequence through the lists of the layers before. It is the K-best extension of a
// shortest-path DP (as in the K shortest paths of Eppstein 1998, kept per state here because
// the state graph is a layered DAG built once).
//
// Budget: every state is expanded once per remaining part. The memory budget (max_memory_mb, the
// layers' bytes as counted by memory_bytes; max_states for a budget independent of the machine)
// and the stop condition are checked while a layer is built; when either runs out the solver stops
// cleanly, returns the best sequence it can complete from the best state reached, and a lower
// bound from the open layer.
#include "solvers/exact.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "constraints/feasibility.hpp"
#include "util/errors.hpp"
#include "objective/step_cost.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec max_memory_mb{
    .name = "max_memory_mb", .default_value = 2048, .min = 1, .max = 1e6, .meaning = "memory budget of the DP layers, in MB"};
const ParamSpec max_states{.name = "max_states",
                           .default_value = 1e10,
                           .min = 1,
                           .max = 1e10,
                           .integer = true,
                           .meaning = "states kept at most (a budget that does not depend on the machine)"};
}  // namespace parameters
}  // namespace

namespace {

constexpr std::uint32_t no_ranking = 0xffffffffu;

struct State {
    std::uint8_t last = 0;
    std::uint8_t dir_run = 0;
    std::uint32_t ranking = no_ranking;  // index of its K least costs in the layer's rankings (K > 1)
    std::uint64_t tool_run = 0;
    double cost = 0;
    Count optimal;   // prefixes reaching this state at `cost`
    Count feasible;  // all feasible prefixes reaching this state
};

using Layer = std::unordered_map<PartMask, std::vector<State>>;

constexpr double tie_tolerance = 1e-9;

bool same_cost(double a, double b) { return std::fabs(a - b) <= tie_tolerance * (1 + std::fabs(a) + std::fabs(b)); }

struct Step {
    std::uint8_t dir_run;
    std::uint64_t tool_run;
    double cost;
};

// The cost of the prefix ending in `next` after state `from` over set `assembled` (the DP
// transition), or nullopt when `next` cannot be added there.
std::optional<Step> step(const Problem& pb, const LinearWeights& w, PartMask assembled, const State* from, int next) {
    const std::uint8_t dirs = pb.insertion_directions(next, assembled);
    if (!dirs) return std::nullopt;
    RunState run;
    if (from) run = RunState{from->last, from->dir_run, from->tool_run};
    const StepOutcome a = step_after(pb, w, run, next, dirs, assembled);
    return Step{a.after.dir_run, a.after.tool_run, (from ? from->cost : 0.0) + a.cost};
}

// The least any single step after the first can cost: a valid per-step lower bound.
double least_step_cost(const Problem& pb, const LinearWeights& w) {
    double least_travel = pb.has_transition ? std::numeric_limits<double>::infinity() : 0.0;
    for (int i = 0; i < pb.n; ++i)
        for (int j = 0; j < pb.n; ++j)
            if (i != j) least_travel = std::min(least_travel, pb.transition[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
    if (!std::isfinite(least_travel)) least_travel = 0;
    return -w.stability * pb.max_stability + w.transition * least_travel;
}

class Search {
public:
    Search(const Problem& pb, const Objective& obj, const StopCondition& stop, double max_states, double max_memory_bytes,
           int best_count, Observer* observer)
        : pb_(pb),
          w_(obj.weights),
          stop_(stop),
          max_states_(max_states),
          max_memory_(max_memory_bytes),
          best_count_(static_cast<std::size_t>(best_count)),
          observer_(observer) {}

    // Returns false when stopped by the budget.
    bool run() {
        layers_.assign(static_cast<std::size_t>(pb_.n + 1), Layer{});
        rankings_.assign(static_cast<std::size_t>(pb_.n + 1), {});
        for (int p = 0; p < pb_.n; ++p) {
            const auto s = step(pb_, w_, 0, nullptr, p);
            if (!s || !completable(layers_[1], bit_of(p))) continue;
            insert(1, bit_of(p), static_cast<std::uint8_t>(p), *s, Count(1), Count(1), nullptr);
        }
        for (int k = 1; k < pb_.n; ++k) {
            // Progress is the share of layers done: the middle layers hold the most states, so
            // the bar slows there.
            if (observer_)
                observer_->on_progress(
                    Progress{static_cast<double>(k) / pb_.n, states(), stop_.elapsed(), std::numeric_limits<double>::infinity()});
            if (stop_.reached(0, 0, std::numeric_limits<double>::infinity())) {
                open_layer_ = k;
                return false;
            }
            Layer& next = layers_[static_cast<std::size_t>(k + 1)];
            for (const auto& [assembled, states] : layers_[static_cast<std::size_t>(k)]) {
                for (const State& from : states) {
                    for (int p = 0; p < pb_.n; ++p) {
                        if (assembled & bit_of(p)) continue;
                        const auto s = step(pb_, w_, assembled, &from, p);
                        if (!s || !completable(next, assembled | bit_of(p))) continue;
                        insert(k + 1, assembled | bit_of(p), static_cast<std::uint8_t>(p), *s, from.optimal, from.feasible,
                               &from);
                        if ((++work_ & 4095) == 0 && (stop_.reached(0, 0, std::numeric_limits<double>::infinity()) ||
                                                      over_states() || over_memory())) {
                            open_layer_ = k;
                            return false;
                        }
                    }
                }
            }
            if (next.empty()) break;  // no feasible continuation: nothing reaches the end
            dead_.clear();
        }
        return true;
    }

    const Layer& layer(int k) const { return layers_[static_cast<std::size_t>(k)]; }
    std::uint64_t states() const { return states_; }
    // The memory the layers hold: each state, with the slack of its set's vector (which at most
    // doubles), and each set's hash node, bucket, vector header and the allocator's headers.
    // With K best values, each state's list adds its costs and a vector (header, heap block).
    double memory_bytes() const {
        constexpr double per_set = sizeof(std::pair<const PartMask, std::vector<State>>) + 2 * sizeof(void*) + sizeof(void*) + 2 * 16;
        const double per_ranking =
            best_count_ > 1 ? sizeof(std::vector<double>) * 1.5 + 16 + 8.0 * static_cast<double>(best_count_) : 0;
        return static_cast<double>(states_) * (sizeof(State) * 1.5 + per_ranking) + static_cast<double>(sets_) * per_set;
    }
    bool over_memory() const { return memory_bytes() > max_memory_; }
    bool over_states() const { return static_cast<double>(states_) > max_states_; }
    int open_layer() const { return open_layer_; }

    // Up to `limit` prefixes that reach `target` at its cost, as 0-based sequences.
    void collect(int k, PartMask assembled, const State& target, double cost, std::vector<int>& suffix,
                 std::vector<std::vector<int>>& out, std::size_t limit) const {
        if (out.size() >= limit) return;
        suffix.push_back(target.last);
        if (k == 1) {
            out.emplace_back(suffix.rbegin(), suffix.rend());
            suffix.pop_back();
            return;
        }
        const PartMask before = assembled & ~bit_of(target.last);
        const auto it = layers_[static_cast<std::size_t>(k - 1)].find(before);
        if (it != layers_[static_cast<std::size_t>(k - 1)].end()) {
            for (const State& from : it->second) {
                const auto s = step(pb_, w_, before, &from, target.last);
                if (!s || s->dir_run != target.dir_run || s->tool_run != target.tool_run || !same_cost(s->cost, cost))
                    continue;
                collect(k - 1, before, from, from.cost, suffix, out, limit);
                if (out.size() >= limit) break;
            }
        }
        suffix.pop_back();
    }

    // The K least distinct costs of the prefixes that reach `s` in layer `k`, least first.
    const std::vector<double>& costs(int k, const State& s) const {
        static const std::vector<double> none;
        return s.ranking == no_ranking ? none : rankings_[static_cast<std::size_t>(k)][s.ranking];
    }

    // One prefix that reaches `target` in layer `k` at cost `cost` (one of its K least), as a
    // 0-based sequence appended to `out` in order; false if none (rounding beyond the tolerance).
    bool trace(int k, PartMask assembled, const State& target, double cost, std::vector<int>& out) const {
        std::vector<int> reversed;
        const State* at = &target;
        while (true) {
            reversed.push_back(at->last);
            if (k == 1) break;
            const PartMask before = assembled & ~bit_of(at->last);
            const auto it = layers_[static_cast<std::size_t>(k - 1)].find(before);
            if (it == layers_[static_cast<std::size_t>(k - 1)].end()) return false;
            const State* found = nullptr;
            double found_cost = 0;
            for (const State& from : it->second) {
                const auto s = step(pb_, w_, before, &from, at->last);
                if (!s || s->dir_run != at->dir_run || s->tool_run != at->tool_run) continue;
                const double wanted = cost - (s->cost - from.cost);
                for (double c : costs(k - 1, from))
                    if (same_cost(c, wanted)) {
                        found = &from;
                        found_cost = c;
                        break;
                    }
                if (found) break;
            }
            if (!found) return false;
            at = found;
            cost = found_cost;
            assembled = before;
            --k;
        }
        out.assign(reversed.rbegin(), reversed.rend());
        return true;
    }

private:
    // Merges the K least costs of `from` (in layer k - 1), each plus the step `delta`, into
    // `into`: the K least distinct of both, least first.
    void merge_costs(std::vector<double>& into, const std::vector<double>& from, double delta) const {
        std::vector<double> merged;
        merged.reserve(best_count_);
        std::size_t a = 0, b = 0;
        while (merged.size() < best_count_ && (a < into.size() || b < from.size())) {
            const bool take_from = a == into.size() || (b < from.size() && from[b] + delta < into[a]);
            const double c = take_from ? from[b++] + delta : into[a++];
            if (merged.empty() || !same_cost(merged.back(), c)) merged.push_back(c);
        }
        into = std::move(merged);
    }

    // Whether `assembled` has a feasible completion: a set already in the layer being built was
    // tested when it entered, a set found dead is remembered for the rest of the layer.
    bool completable(const Layer& next, PartMask assembled) {
        if (!pb_.has_interference || next.count(assembled)) return true;
        if (dead_.count(assembled)) return false;
        if (can_complete(pb_, assembled)) return true;
        dead_.insert(assembled);
        return false;
    }

    // Adds the prefix `from` (in layer k - 1; none for the first part) + `last`, at cost s.cost,
    // to the state it reaches in layer k.
    void insert(int k, PartMask assembled, std::uint8_t last, const Step& s, const Count& optimal, const Count& feasible,
                const State* from) {
        auto& states = layers_[static_cast<std::size_t>(k)][assembled];
        auto& rankings = rankings_[static_cast<std::size_t>(k)];
        const std::vector<double> first{s.cost};
        const std::vector<double>& incoming = from ? costs(k - 1, *from) : first;
        const double delta = from ? s.cost - from->cost : 0.0;
        for (State& st : states) {
            if (st.last != last || st.dir_run != s.dir_run || st.tool_run != s.tool_run) continue;
            if (same_cost(s.cost, st.cost)) {
                st.optimal += optimal;
            } else if (s.cost < st.cost) {
                st.cost = s.cost;
                st.optimal = optimal;
            }
            st.feasible += feasible;
            if (best_count_ > 1) merge_costs(rankings[st.ranking], incoming, delta);
            return;
        }
        if (states.empty()) ++sets_;
        State added{last, s.dir_run, no_ranking, s.tool_run, s.cost, optimal, feasible};
        if (best_count_ > 1) {
            added.ranking = static_cast<std::uint32_t>(rankings.size());
            rankings.emplace_back();
            merge_costs(rankings.back(), incoming, delta);
        }
        states.push_back(added);
        ++states_;
    }

    const Problem& pb_;
    const LinearWeights& w_;
    const StopCondition& stop_;
    double max_states_;
    std::vector<Layer> layers_;
    std::vector<std::vector<std::vector<double>>> rankings_;  // per layer, the K least costs of its states
    std::unordered_set<PartMask> dead_;
    std::uint64_t states_ = 0;
    std::uint64_t sets_ = 0;
    std::uint64_t work_ = 0;
    double max_memory_;
    std::size_t best_count_;
    Observer* observer_;
    int open_layer_ = -1;
};

// Extends `prefix` to a full feasible sequence, cheapest step first among the parts after which
// a completion still exists: no dead end is ever entered, so no backtracking.
std::optional<std::vector<int>> complete_greedily(const Problem& pb, const LinearWeights& w, std::vector<int> prefix) {
    if (prefix.empty()) return find_witness(pb);
    State state{};
    PartMask assembled = 0;
    for (std::size_t k = 0; k < prefix.size(); ++k) {
        const auto s = step(pb, w, assembled, k == 0 ? nullptr : &state, prefix[k]);
        if (!s) return std::nullopt;
        state = State{static_cast<std::uint8_t>(prefix[k]), s->dir_run, no_ranking, s->tool_run, s->cost, {}, {}};
        assembled |= bit_of(prefix[k]);
    }
    if (!can_complete(pb, assembled)) return std::nullopt;
    while (assembled != pb.narrow.all) {
        std::optional<Step> best;
        int chosen = -1;
        for (int p = 0; p < pb.n; ++p) {
            if (assembled & bit_of(p)) continue;
            const auto s = step(pb, w, assembled, &state, p);
            if (!s || (best && s->cost >= best->cost) || !can_complete(pb, assembled | bit_of(p))) continue;
            best = s;
            chosen = p;
        }
        if (chosen < 0) return std::nullopt;  // cannot happen: the set was completable
        state = State{static_cast<std::uint8_t>(chosen), best->dir_run, no_ranking, best->tool_run, best->cost, {}, {}};
        assembled |= bit_of(chosen);
        prefix.push_back(chosen);
    }
    return prefix;
}

// The K best distinct values of the last layer, each with one sequence, best first; end states
// visited in a fixed order so the sequences do not depend on hashing.
std::vector<RankedSequence> ranked_values(const Search& search, const Problem& pb, int best_count) {
    struct End {
        double cost;
        const State* state;
    };
    std::vector<End> ends;
    for (const auto& [assembled, states] : search.layer(pb.n))
        for (const State& s : states)
            for (double c : search.costs(pb.n, s)) ends.push_back(End{c, &s});
    std::sort(ends.begin(), ends.end(), [](const End& a, const End& b) {
        return std::tie(a.cost, a.state->last, a.state->dir_run, a.state->tool_run) <
               std::tie(b.cost, b.state->last, b.state->dir_run, b.state->tool_run);
    });
    std::vector<RankedSequence> ranked;
    for (std::size_t i = 0; i < ends.size() && ranked.size() < static_cast<std::size_t>(best_count); ++i) {
        if (i > 0 && same_cost(ends[i].cost, ends[i - 1].cost)) continue;
        RankedSequence r;
        r.cost = ends[i].cost;
        // The first end state holding this value that traces back; rounding could in principle
        // refuse one, never all.
        for (std::size_t j = i; j < ends.size() && same_cost(ends[j].cost, ends[i].cost); ++j)
            if (search.trace(pb.n, pb.narrow.all, *ends[j].state, ends[j].cost, r.sequence)) break;
        if (!r.sequence.empty()) ranked.push_back(std::move(r));
    }
    return ranked;
}

}  // namespace

SolveResult ExactSolver::solve(const Problem& pb, const Objective& objective, const StopCondition& stop,
                               const SolverSettings& settings, Observer* observer) const {
    if (pb.n > exact_max_parts)
        throw UsageError(
            fmt::format("the exact solver handles at most {} parts (a state's set is one 64-bit word); "
                        "this product has {}: use a heuristic such as ils",
                        exact_max_parts, pb.n));
    SolveResult result;
    result.seed = settings.seed;
    const double max_states = settings.value(parameters::max_states);
    const double max_memory_mb = settings.value(parameters::max_memory_mb);
    Search search(pb, objective, stop, max_states, max_memory_mb * 1024 * 1024, settings.best_count, observer);
    const bool complete = search.run();
    if (observer && complete)
        observer->on_progress(Progress{1.0, search.states(), stop.elapsed(), std::numeric_limits<double>::infinity()});
    ExactSummary summary;
    summary.complete = complete;
    summary.states = search.states();
    result.evaluations = search.states();
    if (complete) {
        const Layer& last = search.layer(pb.n);
        double best = std::numeric_limits<double>::infinity();
        for (const auto& [assembled, states] : last)
            for (const State& s : states) best = std::min(best, s.cost);
        for (const auto& [assembled, states] : last)
            for (const State& s : states) {
                summary.feasible_sequences += s.feasible;
                if (same_cost(s.cost, best)) summary.optimal_sequences += s.optimal;
            }
        if (!std::isfinite(best)) {
            result.status = Status::Infeasible;
            result.message = find_feasible_sequence(pb).reason;
            summary.lower_bound = best;
        } else {
            const std::size_t limit = static_cast<std::size_t>(std::max(1, settings.max_solutions));
            std::vector<int> suffix;
            // Visit end states in a fixed order so the listed optima do not depend on hashing.
            std::vector<const State*> ends;
            for (const auto& [assembled, states] : last)
                for (const State& s : states)
                    if (same_cost(s.cost, best)) ends.push_back(&s);
            std::sort(ends.begin(), ends.end(), [](const State* a, const State* b) {
                return std::tie(a->last, a->dir_run, a->tool_run) < std::tie(b->last, b->dir_run, b->tool_run);
            });
            for (const State* s : ends) search.collect(pb.n, pb.narrow.all, *s, s->cost, suffix, summary.optimal_list, limit);
            result.best = summary.optimal_list.front();
            if (settings.best_count > 1) {
                result.ranked = ranked_values(search, pb, settings.best_count);
                // The first value is the optimum; its sequence is the one listed first.
                if (!result.ranked.empty()) result.ranked.front().sequence = result.best;
                result.ranking_proven = true;
            }
            if (settings.max_solutions <= 0) summary.optimal_list.clear();
            summary.optimal_weighted_cost = best;
            summary.lower_bound = best;
            result.status = Status::Optimal;
        }
    } else {
        // Stopped: the open layer bounds every completion from below.
        const int k = search.open_layer();
        double bound = std::numeric_limits<double>::infinity();
        const State* best_state = nullptr;
        PartMask best_set = 0;
        for (const auto& [assembled, states] : search.layer(k))
            for (const State& s : states)
                if (s.cost < bound) {
                    bound = s.cost;
                    best_state = &s;
                    best_set = assembled;
                }
        summary.lower_bound = bound + (pb.n - k) * least_step_cost(pb, objective.weights);
        std::vector<int> prefix;
        if (best_state) {
            std::vector<std::vector<int>> one;
            std::vector<int> suffix;
            search.collect(k, best_set, *best_state, best_state->cost, suffix, one, 1);
            if (!one.empty()) prefix = one.front();
        }
        if (auto full = complete_greedily(pb, objective.weights, prefix)) result.best = *full;
        else if (auto any = complete_greedily(pb, objective.weights, {})) result.best = *any;
        // Stopped, the DP knows no second value: the ranking is the one sequence it completed.
        if (settings.best_count > 1 && !result.best.empty()) result.ranked.push_back(RankedSequence{result.best, {}, 0, 0});
        result.status = Status::Timeout;
        const char* limit = search.over_memory()   ? "memory budget"
                            : search.over_states() ? "state budget"
                            : stop.time_is_up()    ? "time limit"
                                                   : "stop request";
        result.message = fmt::format("stopped by the {} at layer {} of {} after {} states ({:.0f} MB); lower bound "
                                     "{:.6g} on the weighted cost",
                                     limit, k, pb.n, search.states(), search.memory_bytes() / 1048576.0,
                                     summary.lower_bound);
    }
    result.exact = std::move(summary);
    result.seconds = stop.elapsed();
    finish_result(result, pb, objective);
    return result;
}

SolverInfo exact_info() {
    return {.id = "exact",
            .name = "Exact dynamic programme",
            .description = "DP over feasible partial sequences: proven optimum, number of optimal and feasible sequences",
            .reference = "beyond the papers (replaces the brute force of Lakshman and Yatindra 2017 Appendix [2])",
            .traits = {.exact = true, .proves_optimality = true},
            .params = {parameters::max_memory_mb, parameters::max_states},
            .factory = [] { return std::make_unique<ExactSolver>(); }};
}

}  // namespace asmplan
