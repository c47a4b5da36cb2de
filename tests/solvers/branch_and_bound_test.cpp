// SPDX-License-Identifier: Apache-2.0
// The branch and bound against brute force and the exact DP, its bounds against the proven
// optimum, the products whose feasible space is one sequence, and its threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "constraints/frontier.hpp"
#include "solvers/completion_bound.hpp"
#include "solvers/registry.hpp"
#include "../support/random_product.hpp"

namespace asmplan {
namespace {

// The least objective cost over every feasible permutation (the independent oracle).
std::optional<double> brute_force_best(const Problem& pb, const Objective& o) {
    std::vector<int> seq(static_cast<std::size_t>(pb.n));
    for (int i = 0; i < pb.n; ++i) seq[static_cast<std::size_t>(i)] = i;
    std::optional<double> best;
    do {
        if (!is_feasible(pb, seq)) continue;
        const double c = o.cost(evaluate(pb, seq));
        if (!best || c < *best) best = c;
    } while (std::next_permutation(seq.begin(), seq.end()));
    return best;
}

TEST(BranchAndBound, AgreesWithBruteForceAndTheDpOnRandomProductsOfEveryObjective) {
    const std::vector<std::string> objectives{"lakshman", "mishra-deb", "shan", "murali:w=0.3",
                                              "weighted:direction=1,tool=2,operation=1,stability=0.5,base=3,transition=0.25,separation=2",
                                              "weighted:direction=0,tool=0,transition=1",
                                              "lexicographic:order=tool_changes>-stability_index>direction_changes",
                                              "song"};
    int checked = 0;
    const int cases = testing::random_cases(60);
    for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(cases); ++seed) {
        testing::RandomProductOptions opt;
        opt.parts = 3 + static_cast<int>(seed % 6);  // 3..8
        opt.interference = seed % 2 == 0;
        opt.transition = seed % 3 != 1;
        opt.subassemblies = seed % 4 == 1;
        opt.precedence_density = seed % 5 == 0 ? 0.05 : 0.25;
        const Problem pb = compile_problem(testing::random_product(seed, opt));
        for (const auto& spec : objectives) {
            const Objective o = make_objective(spec, pb);
            SCOPED_TRACE("seed " + std::to_string(seed) + " objective " + spec);
            const auto best = brute_force_best(pb, o);
            const SolveResult r = run_solver("bnb", pb, o, StopCondition{}, SolverOptions{});
            if (!best) {
                EXPECT_EQ(r.status, Status::Infeasible);
                continue;
            }
            ASSERT_EQ(r.status, Status::Optimal);
            EXPECT_TRUE(is_feasible(pb, r.best));
            EXPECT_NEAR(r.cost, *best, 1e-9 * (1 + std::fabs(*best)));
            const SolveResult dp = run_solver("exact", pb, o, StopCondition{}, SolverOptions{});
            EXPECT_NEAR(r.exact->optimal_weighted_cost, dp.exact->optimal_weighted_cost, 1e-9 * (1 + std::fabs(*best)));
            ++checked;
        }
    }
    EXPECT_GT(checked, 5 * cases);
}

TEST(BranchAndBound, AStoppedSearchNeverBoundsAboveTheOptimum) {
    int stopped = 0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        testing::RandomProductOptions opt;
        opt.parts = 13;
        opt.transition = true;
        opt.interference = seed % 2 == 0;
        opt.interference_density = 0.05;
        opt.precedence_density = 0.1;
        const Problem pb = compile_problem(testing::random_product(seed, opt));
        for (const std::string spec : {"weighted:direction=0,tool=0,transition=1", "lakshman",
                                       "weighted:direction=1,tool=1,operation=1,stability=0.2,transition=0.1"}) {
            const Objective o = make_objective(spec, pb);
            const SolveResult dp = run_solver("exact", pb, o, StopCondition{}, SolverOptions{});
            if (dp.status != Status::Optimal) continue;
            for (const char* nodes : {"1", "50", "2000"}) {
                SolverOptions options;
                options.params = {{"max_nodes", nodes}};
                const SolveResult r = run_solver("bnb", pb, o, StopCondition{}, options);
                SCOPED_TRACE("seed " + std::to_string(seed) + " " + spec + " nodes " + nodes);
                const double optimum = dp.exact->optimal_weighted_cost;
                EXPECT_LE(r.exact->lower_bound, optimum + 1e-9 * (1 + std::fabs(optimum)));
                EXPECT_TRUE(is_feasible(pb, r.best));
                if (r.status == Status::Timeout) {
                    ++stopped;
                    EXPECT_NE(r.message.find("stopped by the node budget"), std::string::npos) << r.message;
                    EXPECT_NE(r.message.find("gap"), std::string::npos);
                } else {
                    EXPECT_EQ(r.status, Status::Optimal);
                    EXPECT_NEAR(r.exact->optimal_weighted_cost, optimum, 1e-9 * (1 + std::fabs(optimum)));
                }
            }
        }
    }
    EXPECT_GT(stopped, 10) << "the budgets should stop some searches";
}

// The bound of every child computed at once equals the bound computed for each child alone,
// on random prefixes of random products (travel with precedences; each child is a part whose
// predecessors are placed).
TEST(BranchAndBound, TheChildrensTravelBoundsAtOnceEqualEachChildsOwn) {
    int compared = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        testing::RandomProductOptions opt;
        opt.parts = 6 + static_cast<int>(seed % 30);
        opt.transition = true;
        opt.precedence_density = seed % 3 == 0 ? 0.02 : 0.15;
        const Problem pb = compile_problem(testing::random_product(seed, opt));
        const Objective o = make_objective("weighted:direction=0,tool=0,transition=1", pb);
        const CompletionBound bound(pb, o.weights);
        std::mt19937_64 rng(seed);
        for (int trial = 0; trial < 20; ++trial) {
            // A random feasible prefix: parts whose predecessors are placed, in random order.
            PartSet placed = pb.empty_set();
            std::vector<int> prefix;
            const int length = static_cast<int>(rng() % static_cast<std::uint64_t>(pb.n - 1));
            for (int step = 0; step < length; ++step) {
                std::vector<int> ready;
                for (int p = 0; p < pb.n; ++p)
                    if (!placed.contains(p) && (pb.predecessors[static_cast<std::size_t>(p)] - placed).none()) ready.push_back(p);
                const int p = ready[rng() % ready.size()];
                placed.insert(p);
                prefix.push_back(p);
            }
            const PartSet remaining = pb.all - placed;
            std::vector<int> children;
            remaining.for_each([&](int p) {
                if ((pb.predecessors[static_cast<std::size_t>(p)] - placed).none()) children.push_back(p);
            });
            std::vector<double> travel;
            bound.travel_after_each(remaining, children, travel);
            ASSERT_EQ(travel.size(), children.size());
            for (std::size_t k = 0; k < children.size(); ++k) {
                PartSet after = remaining;
                after.erase(children[k]);
                RunState run;
                run.last = children[k];
                const double alone = bound.after(after, run);
                const double without_travel = bound.after(after, run, false);
                SCOPED_TRACE("seed " + std::to_string(seed) + " prefix of " + std::to_string(prefix.size()));
                if (std::isinf(alone)) EXPECT_TRUE(std::isinf(travel[k]));
                else EXPECT_NEAR(travel[k] + without_travel, alone, 1e-9 * (1 + std::fabs(alone)));
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 500);
}

// The bound after a prefix, with the arcs priced by the root assignment, never exceeds the
// cheapest completion of that prefix, counted by brute force over every order of the parts left.
TEST(BranchAndBound, TheBoundAfterAPrefixNeverExceedsItsCheapestCompletion) {
    int compared = 0;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        testing::RandomProductOptions opt;
        opt.parts = 5 + static_cast<int>(seed % 4);
        opt.transition = true;
        opt.precedence_density = seed % 2 == 0 ? 0.1 : 0.3;
        const Problem pb = compile_problem(testing::random_product(seed, opt));
        const Objective o = make_objective("weighted:direction=0,tool=0,transition=1", pb);
        const CompletionBound bound(pb, o.weights);
        std::vector<int> order(static_cast<std::size_t>(pb.n));
        for (int i = 0; i < pb.n; ++i) order[static_cast<std::size_t>(i)] = i;
        // Every feasible sequence gives each of its prefixes (of at least one part) a completion.
        std::map<std::pair<std::vector<int>, int>, double> cheapest;  // (placed parts, last) -> travel left
        do {
            if (!is_feasible(pb, order)) continue;
            for (std::size_t length = 1; length < order.size(); ++length) {
                double left = 0;
                for (std::size_t k = length; k < order.size(); ++k)
                    left += pb.transition[static_cast<std::size_t>(order[k - 1])][static_cast<std::size_t>(order[k])];
                std::vector<int> placed(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(length));
                std::sort(placed.begin(), placed.end());
                const auto key = std::make_pair(placed, order[length - 1]);
                const auto it = cheapest.find(key);
                if (it == cheapest.end() || left < it->second) cheapest[key] = left;
            }
        } while (std::next_permutation(order.begin(), order.end()));
        for (const auto& [key, left] : cheapest) {
            PartSet remaining = pb.all;
            for (int p : key.first) remaining.erase(p);
            RunState run;
            run.last = key.second;
            EXPECT_LE(bound.after(remaining, run), left + 1e-9) << "seed " << seed;
            ++compared;
        }
    }
    EXPECT_GT(compared, 300);
}

// The same seed gives the same proven sequence with one, two and three threads, on products with
// and without interference and on the bundled SOP instances the search proves quickly, and the
// optimum is the exact DP's.
TEST(BranchAndBound, ThreadsChangeNeitherTheOptimumNorTheSequence) {
    int compared = 0;
    for (std::uint64_t seed = 1; seed <= 16; ++seed) {
        testing::RandomProductOptions opt;
        opt.parts = 11 + static_cast<int>(seed % 5);
        opt.transition = true;
        opt.interference = seed % 2 == 0;
        opt.interference_density = 0.05;
        opt.precedence_density = 0.08;
        const Problem pb = compile_problem(testing::random_product(seed, opt));
        for (const std::string spec : {"weighted:direction=0,tool=0,transition=1", "lakshman",
                                       "weighted:direction=1,tool=1,operation=1,stability=0.2,transition=0.1"}) {
            const Objective o = make_objective(spec, pb);
            SCOPED_TRACE("seed " + std::to_string(seed) + " objective " + spec);
            SolverOptions options;
            options.seed = seed;
            // ils is given nothing: the search, not the first incumbent, finds the optimum.
            options.params["warm_start"] = "0";
            const SolveResult one = run_solver("bnb", pb, o, StopCondition{}, options);
            const SolveResult dp = run_solver("exact", pb, o, StopCondition{}, SolverOptions{});
            if (dp.status == Status::Infeasible) {
                EXPECT_EQ(one.status, Status::Infeasible);
                continue;
            }
            ASSERT_EQ(one.status, Status::Optimal);
            EXPECT_NEAR(one.cost, dp.cost, 1e-9 * (1 + std::fabs(dp.cost)));
            for (int threads : {2, 3}) {
                options.threads = threads;
                const SolveResult many = run_solver("bnb", pb, o, StopCondition{}, options);
                ASSERT_EQ(many.status, Status::Optimal) << threads << " threads";
                EXPECT_EQ(many.best, one.best) << threads << " threads";
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 40);
}

}  // namespace
}  // namespace asmplan
