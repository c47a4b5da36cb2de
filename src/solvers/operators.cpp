// SPDX-License-Identifier: Apache-2.0
#include "solvers/operators.hpp"

#include <algorithm>
#include <functional>
#include <numeric>

#include "constraints/disassembly.hpp"
#include "constraints/feasibility.hpp"
#include "constraints/frontier.hpp"
#include "objective/step_cost.hpp"

namespace asmplan::ops {

const ParamSpec feasible_space{.name = "feasible_space",
                               .default_value = 1,
                               .min = 0,
                               .max = 1,
                               .integer = true,
                               .meaning = "1: construct and repair into the feasible space; 0: raw permutations as in the paper"};

std::vector<int> identity(int n) {
    std::vector<int> s(static_cast<std::size_t>(n));
    std::iota(s.begin(), s.end(), 0);
    return s;
}

std::vector<int> random_permutation(int n, Rng& rng) {
    std::vector<int> s = identity(n);
    std::shuffle(s.begin(), s.end(), rng);
    return s;
}

namespace {

int pick(Rng& rng, std::size_t count) {
    return static_cast<int>(std::uniform_int_distribution<std::size_t>(0, count - 1)(rng));
}

bool coin(Rng& rng, double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }

std::vector<int> fallback_witness(const Problem& pb) {
    const auto& found = find_witness(pb);
    return found ? *found : identity(pb.n);
}

}  // namespace

namespace {

// Draws from `options` (by `draw`, which returns an index into it) until the guard allows the
// part drawn, taking each refused one out: the draw is then the same as among the allowed parts
// alone. -1 when none is allowed (an infeasible product).
template <class Option, class Draw, class PartOf>
int draw_allowed(std::vector<Option>& options, CompletionGuard& guard, Draw draw, PartOf part_of) {
    while (!options.empty()) {
        const std::size_t k = draw();
        const int p = part_of(options[k]);
        if (guard.allows(p)) return p;
        options.erase(options.begin() + static_cast<std::ptrdiff_t>(k));
    }
    return -1;
}

}  // namespace

std::vector<int> construct(const Problem& pb, int attempts, const std::function<std::vector<int>(bool exact)>& build) {
    if (pb.n <= exact_guard_parts) return build(true);
    std::vector<int> seq;
    for (int attempt = 0; attempt < attempts; ++attempt) {
        seq = build(false);
        if (static_cast<int>(seq.size()) == pb.n) break;
    }
    return seq;
}

namespace {

// A construction that met dead ends in all its attempts takes the product's witness.
std::vector<int> whole_or_witness(const Problem& pb, const std::vector<int>& seq) {
    return static_cast<int>(seq.size()) == pb.n ? seq : fallback_witness(pb);
}

// Beyond exact_guard_parts, the cheap look-ahead of the unguarded attempts: parts whose
// placement leaves every other part a free direction first, since the others lead into dead ends.
template <class Option, class PartOf>
void prefer_look_ahead(const Frontier& frontier, std::vector<Option>& options, PartOf part_of) {
    std::vector<Option> ahead;
    for (const Option& o : options)
        if (frontier.leaves_all_free(part_of(o))) ahead.push_back(o);
    if (!ahead.empty()) options = std::move(ahead);
}

}  // namespace

std::vector<int> random_feasible(const Problem& pb, Rng& rng) {
    return whole_or_witness(pb, construct(pb, 100, [&](bool exact) { return random_feasible(pb, rng, exact); }));
}

std::vector<int> random_feasible(const Problem& pb, Rng& rng, bool exact) {
    std::vector<int> candidates;
    std::vector<int> seq;
    Frontier frontier(pb);
    CompletionGuard guard(pb, exact);
    while (static_cast<int>(seq.size()) < pb.n) {
        candidates.clear();
        frontier.ready().for_each([&](int p) {
            if (frontier.free_directions(p)) candidates.push_back(p);
        });
        if (!exact) prefer_look_ahead(frontier, candidates, [](int q) { return q; });
        const int p = draw_allowed(candidates, guard, [&] { return static_cast<std::size_t>(pick(rng, candidates.size())); },
                                   [](int q) { return q; });
        if (p < 0) return seq;
        seq.push_back(p);
        frontier.add(p);
        guard.add(p);
    }
    return seq;
}

std::vector<int> greedy_feasible(const Problem& pb, const LinearWeights& w, Rng& rng, double greediness) {
    return whole_or_witness(pb, construct(pb, 100, [&](bool exact) { return greedy_feasible(pb, w, rng, greediness, exact); }));
}

std::vector<int> greedy_feasible(const Problem& pb, const LinearWeights& w, Rng& rng, double greediness, bool exact) {
    std::vector<int> seq;
    Frontier frontier(pb);
    CompletionGuard guard(pb, exact);
    RunState run;
    std::vector<std::pair<double, int>> options;
    std::vector<RunState> next_runs(static_cast<std::size_t>(pb.n));
    std::vector<std::size_t> best;
    while (static_cast<int>(seq.size()) < pb.n) {
        options.clear();
        frontier.ready().for_each([&](int p) {
            const std::uint8_t dirs = frontier.free_directions(p);
            if (!dirs) return;
            const StepOutcome a = step_after(pb, w, run, p, dirs, frontier.assembled());
            options.emplace_back(a.cost, p);
            next_runs[static_cast<std::size_t>(p)] = a.after;
        });
        if (!exact) prefer_look_ahead(frontier, options, [](const std::pair<double, int>& o) { return o.second; });
        const bool greedy = coin(rng, greediness);
        const int chosen = draw_allowed(
            options, guard,
            [&] {
                if (!greedy) return static_cast<std::size_t>(pick(rng, options.size()));
                double least = options.front().first;
                for (const auto& o : options) least = std::min(least, o.first);
                best.clear();
                for (std::size_t k = 0; k < options.size(); ++k)
                    if (options[k].first <= least + 1e-12) best.push_back(k);
                return best[static_cast<std::size_t>(pick(rng, best.size()))];
            },
            [](const std::pair<double, int>& o) { return o.second; });
        if (chosen < 0) return seq;
        seq.push_back(chosen);
        frontier.add(chosen);
        guard.add(chosen);
        run = next_runs[static_cast<std::size_t>(chosen)];
    }
    return seq;
}

std::vector<int> least_precedences(const Problem& pb, Rng& rng, double p, bool feasible_only) {
    if (!feasible_only) return least_precedences(pb, rng, p, false, false);
    return whole_or_witness(pb, construct(pb, 1, [&](bool exact) { return least_precedences(pb, rng, p, true, exact); }));
}

std::vector<int> least_precedences(const Problem& pb, Rng& rng, double p, bool feasible_only, bool exact) {
    std::vector<int> seq;
    Frontier frontier(pb);
    CompletionGuard guard(pb, exact && feasible_only);
    std::vector<int> pool;
    std::vector<std::size_t> ties;
    while (static_cast<int>(seq.size()) < pb.n) {
        pool.clear();
        if (feasible_only) {
            frontier.ready().for_each([&](int q) {
                if (frontier.free_directions(q)) pool.push_back(q);
            });
        } else {
            for (int q = 0; q < pb.n; ++q)
                if (!frontier.assembled().contains(q)) pool.push_back(q);
        }
        const bool fewest_first = coin(rng, p);
        auto draw = [&] {
            if (!fewest_first) return static_cast<std::size_t>(pick(rng, pool.size()));
            int fewest = pb.n + 1;
            ties.clear();
            for (std::size_t k = 0; k < pool.size(); ++k) {
                const int count = pb.predecessors[static_cast<std::size_t>(pool[k])].count();
                if (count < fewest) {
                    fewest = count;
                    ties.clear();
                }
                if (count == fewest) ties.push_back(k);
            }
            return ties[static_cast<std::size_t>(pick(rng, ties.size()))];
        };
        int chosen;
        if (feasible_only) {
            // Only parts after which the sequence can still be completed: no dead end.
            chosen = draw_allowed(pool, guard, draw, [](int q) { return q; });
            if (chosen < 0) return seq;
            guard.add(chosen);
        } else {
            chosen = pool[draw()];
        }
        seq.push_back(chosen);
        frontier.add(chosen);
    }
    return seq;
}

void repair_permutation(std::vector<int>& seq, int n) {
    std::vector<char> seen(static_cast<std::size_t>(n), 0);
    std::vector<std::size_t> repeated;
    for (std::size_t k = 0; k < seq.size(); ++k) {
        const int v = seq[k];
        if (v < 0 || v >= n || seen[static_cast<std::size_t>(v)]) {
            repeated.push_back(k);
        } else {
            seen[static_cast<std::size_t>(v)] = 1;
        }
    }
    std::size_t r = 0;
    for (int v = 0; v < n && r < repeated.size(); ++v)
        if (!seen[static_cast<std::size_t>(v)]) seq[repeated[r++]] = v;
}

void repair_precedence(const Problem& pb, std::vector<int>& seq) {
    const std::vector<int> given = seq;
    seq = construct(pb, 1, [&](bool exact) {
        std::vector<int> attempt = given;
        repair_precedence(pb, attempt, exact);
        return attempt;
    });
}

void repair_precedence(const Problem& pb, std::vector<int>& seq, bool exact) {
    std::vector<int> out;
    out.reserve(seq.size());
    std::vector<char> used(seq.size(), 0);
    Frontier frontier(pb);
    CompletionGuard guard(pb, exact);
    std::size_t first_unused = 0;
    for (std::size_t placed = 0; placed < seq.size(); ++placed) {
        while (first_unused < seq.size() && used[first_unused]) ++first_unused;
        std::size_t chosen = seq.size();
        for (std::size_t k = first_unused; k < seq.size(); ++k)
            if (!used[k] && frontier.insertion_directions(seq[k]) && guard.allows(seq[k])) {
                chosen = k;
                break;
            }
        if (chosen == seq.size()) {
            for (std::size_t k = 0; k < seq.size(); ++k)
                if (!used[k]) out.push_back(seq[k]);
            break;
        }
        used[chosen] = 1;
        out.push_back(seq[chosen]);
        frontier.add(seq[chosen]);
        guard.add(seq[chosen]);
    }
    seq = std::move(out);
}

void swap_move(std::vector<int>& seq, int i, int j) {
    std::swap(seq[static_cast<std::size_t>(i)], seq[static_cast<std::size_t>(j)]);
}

void insert_move(std::vector<int>& seq, int i, int j) {
    const int v = seq[static_cast<std::size_t>(i)];
    seq.erase(seq.begin() + i);
    seq.insert(seq.begin() + j, v);
}

void shift_subsequence(std::vector<int>& seq, int a, int b, int to) {
    std::vector<int> block(seq.begin() + a, seq.begin() + b + 1);
    seq.erase(seq.begin() + a, seq.begin() + b + 1);
    to = std::clamp(to, 0, static_cast<int>(seq.size()));
    seq.insert(seq.begin() + to, block.begin(), block.end());
}

void reverse_subsequence(std::vector<int>& seq, int a, int b) {
    std::reverse(seq.begin() + a, seq.begin() + b + 1);
}

std::vector<std::uint8_t> step_free_directions(const Problem& pb, const std::vector<int>& seq) {
    std::vector<std::uint8_t> free(seq.size(), 0);
    Frontier frontier(pb);
    for (std::size_t k = 0; k < seq.size(); ++k) {
        free[k] = frontier.insertion_directions(seq[k]);
        frontier.add(seq[k]);
    }
    return free;
}

// Moving a block over its neighbours changes two things only: the block's parts see the jumped
// parts placed before them (moving later: they may collide now, or precede a successor), and the
// jumped parts see the block placed before them (moving earlier: they may collide with it, or the
// block may pass one of its own predecessors). Both only get worse the farther the block goes, so
// each direction is scanned outward until the first failure.
void block_move_targets(const Problem& pb, const std::vector<int>& seq, const std::vector<std::uint8_t>& free, int a,
                        int b, std::vector<int>& targets) {
    targets.clear();
    const auto at = [&](int k) { return seq[static_cast<std::size_t>(k)]; };
    const int n = static_cast<int>(seq.size());
    auto needs = [&](int later, int earlier) { return pb.predecessors[static_cast<std::size_t>(later)].contains(earlier); };
    // Earlier: the block goes to position `to`, over seq[to..a-1].
    for (int to = a - 1; to >= 0; --to) {
        const int jumped = at(to);
        bool ok = true;
        std::uint8_t left = free[static_cast<std::size_t>(to)];
        for (int k = a; k <= b && ok; ++k) {
            if (needs(at(k), jumped)) ok = false;
            left = static_cast<std::uint8_t>(left & ~pb.collision_directions(jumped, at(k)));
        }
        if (!ok || !left) break;
        targets.push_back(to);
    }
    // Later: the block goes after seq[b+1..b+m], i.e. to position a + m of the rest.
    std::vector<std::uint8_t> left;
    for (int k = a; k <= b; ++k) left.push_back(free[static_cast<std::size_t>(k)]);
    for (int m = 1; b + m < n; ++m) {
        const int jumped = at(b + m);
        bool ok = true;
        for (int k = a; k <= b && ok; ++k) {
            auto& dirs = left[static_cast<std::size_t>(k - a)];
            if (needs(jumped, at(k))) ok = false;
            dirs = static_cast<std::uint8_t>(dirs & ~pb.collision_directions(at(k), jumped));
            if (!dirs) ok = false;
        }
        if (!ok) break;
        targets.push_back(a + m);
    }
}

std::string ants_at_dead_ends(std::uint64_t dead_ends, std::uint64_t ants) {
    return std::to_string(dead_ends) + " of " + std::to_string(ants) +
           " ants met a dead end and took a feasible sequence instead";
}

void random_feasible_move(const Problem& pb, std::vector<int>& seq, Rng& rng) {
    const int n = static_cast<int>(seq.size());
    if (n < 2) return;
    const std::vector<std::uint8_t> free = step_free_directions(pb, seq);
    if (n != pb.n || std::find(free.begin(), free.end(), std::uint8_t{0}) != free.end()) {
        // Outside the feasible space a plain insert move and the repair lead back into it.
        const int i = pick(rng, static_cast<std::size_t>(n));
        int j = pick(rng, static_cast<std::size_t>(n - 1));
        if (j >= i) ++j;
        insert_move(seq, i, j);
        repair_precedence(pb, seq);
        return;
    }
    // Move a random part that has another feasible position to a random such position. Random
    // parts are drawn a few times first (on most products nearly every part can move); then all
    // parts are tried in random order, so a part that can move is always found. Finding the
    // positions is a constraint check, not an evaluation.
    std::vector<int> targets;
    for (int draw = 0; draw < 8; ++draw) {
        const int i = pick(rng, static_cast<std::size_t>(n));
        block_move_targets(pb, seq, free, i, i, targets);
        if (targets.empty()) continue;
        insert_move(seq, i, targets[static_cast<std::size_t>(pick(rng, targets.size()))]);
        return;
    }
    std::vector<int> parts = identity(n);
    std::shuffle(parts.begin(), parts.end(), rng);
    for (int i : parts) {
        block_move_targets(pb, seq, free, i, i, targets);
        if (targets.empty()) continue;
        insert_move(seq, i, targets[static_cast<std::size_t>(pick(rng, targets.size()))]);
        return;
    }
}

void initial_population(const Problem& pb, RunTracker& tracker, Rng& rng, int size, bool feasible_space,
                        std::vector<std::vector<int>>& population, std::vector<double>& costs) {
    for (int k = 0; k < size && !tracker.should_stop(); ++k) {
        population.push_back(feasible_space ? random_feasible(pb, rng) : random_permutation(pb.n, rng));
        costs.push_back(tracker.evaluate(population.back()));
    }
}

std::vector<int> cut_crossfill(const std::vector<int>& mom, const std::vector<int>& dad, int cut) {
    std::vector<int> child(mom.begin(), mom.begin() + cut);
    std::vector<char> in(mom.size(), 0);
    for (int v : child) in[static_cast<std::size_t>(v)] = 1;
    for (int v : dad)
        if (!in[static_cast<std::size_t>(v)]) child.push_back(v);
    return child;
}

int swap_mutation(std::vector<int>& seq, double pmut, Rng& rng) {
    const int n = static_cast<int>(seq.size());
    if (pmut <= 0 || n < 2) return 0;
    int swaps = 0;
    const double expected = pmut * n;
    if (expected < 1.0) {
        for (int k = 0; k < n; ++k)
            if (coin(rng, pmut)) {
                swap_move(seq, k, pick(rng, static_cast<std::size_t>(n)));
                ++swaps;
            }
    } else {
        const int count = static_cast<int>(std::lround(expected));
        for (int k = 0; k < count; ++k) {
            swap_move(seq, pick(rng, static_cast<std::size_t>(n)), pick(rng, static_cast<std::size_t>(n)));
            ++swaps;
        }
    }
    return swaps;
}

double insertion_descent(const Problem& pb, RunTracker& tracker, std::vector<int>& seq, double cost, Rng& rng) {
    const int n = static_cast<int>(seq.size());
    if (!is_feasible(pb, seq)) {
        // The moves below keep a feasible sequence feasible; an infeasible one is repaired first
        // and kept when that makes it cheaper.
        std::vector<int> repaired = seq;
        repair_precedence(pb, repaired);
        if (!is_feasible(pb, repaired)) return cost;
        const double c = tracker.evaluate(repaired);
        if (c >= cost) return cost;
        seq = std::move(repaired);
        cost = c;
    }
    bool improved = true;
    std::vector<int> order = identity(n);
    std::vector<int> targets;
    while (improved && !tracker.should_stop()) {
        improved = false;
        std::shuffle(order.begin(), order.end(), rng);
        const std::vector<std::uint8_t> free = step_free_directions(pb, seq);
        for (int length = 1; length <= 3 && !improved; ++length) {
            for (int a : order) {
                const int b = a + length - 1;
                if (b >= n) continue;
                block_move_targets(pb, seq, free, a, b, targets);
                for (int to : targets) {
                    std::vector<int> trial = seq;
                    shift_subsequence(trial, a, b, to);
                    const double c = tracker.evaluate(trial);
                    if (c < cost - 1e-12) {
                        seq = std::move(trial);
                        cost = c;
                        improved = true;
                    }
                    if (tracker.should_stop()) return cost;
                    if (improved) break;
                }
                if (improved) break;
            }
        }
    }
    return cost;
}

}  // namespace asmplan::ops
