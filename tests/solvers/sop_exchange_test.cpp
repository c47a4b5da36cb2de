// SPDX-License-Identifier: Apache-2.0
// The SOP-3-exchange neighbourhood (solvers/sop_exchange.hpp) against a brute-force scan of the
// same moves, and the iterated local search that uses it against the exact DP.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "constraints/frontier.hpp"
#include "solvers/registry.hpp"
#include "solvers/sop_exchange.hpp"
#include "../support/random_product.hpp"

namespace asmplan {
namespace {

double travel_of(const Problem& pb, const std::vector<int>& seq) {
    double t = 0;
    for (std::size_t k = 1; k < seq.size(); ++k)
        t += pb.transition[static_cast<std::size_t>(seq[k - 1])][static_cast<std::size_t>(seq[k])];
    return t;
}

// The best travel among every exchange of two adjacent segments of seq that keeps precedence,
// found by building each candidate sequence and testing it as a whole. With `reversals`, also
// every such exchange with one of the two segments turned around, and every segment turned
// around in place.
double best_exchange(const Problem& pb, const std::vector<int>& seq, bool reversals) {
    const int n = pb.n;
    double best = travel_of(pb, seq);
    auto consider = [&](const std::vector<int>& moved) {
        if (is_feasible(pb, moved)) best = std::min(best, travel_of(pb, moved));
    };
    for (int start = 0; start < n; ++start)
        for (int middle = start + 1; middle < n; ++middle)
            for (int end = middle + 1; end <= n; ++end) {
                std::vector<int> moved = seq;
                std::rotate(moved.begin() + start, moved.begin() + middle, moved.begin() + end);
                consider(moved);
                if (!reversals) continue;
                // Now seq[middle..end) comes first, then seq[start..middle).
                const int split = start + (end - middle);
                std::vector<int> left_turned = moved;
                std::reverse(left_turned.begin() + split, left_turned.begin() + end);
                consider(left_turned);
                std::vector<int> right_turned = moved;
                std::reverse(right_turned.begin() + start, right_turned.begin() + split);
                consider(right_turned);
            }
    if (reversals)
        for (int start = 0; start < n; ++start)
            for (int end = start + 2; end <= n; ++end) {
                std::vector<int> turned = seq;
                std::reverse(turned.begin() + start, turned.begin() + end);
                consider(turned);
            }
    return best;
}

Problem random_sop(std::uint64_t seed, int parts, double density) {
    testing::RandomProductOptions opt;
    opt.parts = parts;
    opt.precedence_density = density;
    opt.transition = true;
    return compile_problem(testing::random_product(seed, opt));
}

// With every position before a change scanned again, the descent ends where no move of its
// neighbourhood is better (with and without turned segments, on costs that are not symmetric),
// keeps precedence, and reports the travel of what it returns; whole and fractional costs alike.
void expect_local_optimum(bool reversals) {
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        Problem pb = random_sop(seed, 5 + static_cast<int>(seed % 20), seed % 3 == 0 ? 0.05 : 0.2);
        // Odd seeds have fractional costs: the matrix is then scanned as doubles.
        if (seed % 2 == 1)
            for (auto& row : pb.transition)
                for (double& c : row) c *= 1.37;
        SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(pb.n) + " parts");
        const Objective o = make_objective("weighted:direction=0,tool=0,transition=1", pb);
        ASSERT_TRUE(TravelExchange::applies(pb));
        TravelExchange exchange(pb, pb.n, pb.n, reversals);
        Rng rng(seed);
        std::vector<int> seq = topological_order(pb);
        const double start = travel_of(pb, seq);
        const StopCondition unlimited;  // the tracker keeps a reference to it
        RunTracker tracker(pb, o, unlimited, nullptr);
        const double reached = exchange.descend(seq, tracker, rng, true);
        EXPECT_TRUE(is_feasible(pb, seq));
        EXPECT_NEAR(reached, travel_of(pb, seq), 1e-9);
        EXPECT_LE(reached, start + 1e-9);
        EXPECT_NEAR(best_exchange(pb, seq, reversals), reached, 1e-9) << "an improving move was left";
    }
}

TEST(SopExchange, TheDescentEndsAtALocalOptimumOfTheNeighbourhood) { expect_local_optimum(false); }

TEST(SopExchange, WithTurnedSegmentsTheDescentEndsAtALocalOptimumOfTheLargerNeighbourhood) {
    expect_local_optimum(true);
}

// Where costs are symmetric, the one improvement left to the pure exchange can be a turned
// segment. Arcs cost 10, except 1 both ways on 0-3, 3-2, 2-1 and 1-4, and 100 into part 0 and
// out of part 4 (so 0 starts and 4 ends). The only path of four cheap arcs, the optimum, is
// 0 3 2 1 4. From 0 1 2 3 4 (travel 22) the exchanges that keep 0 first and 4 last give the
// middle orders 2 1 3, 1 3 2 (31) and 2 3 1, 3 1 2 (22), and the others pay 100: only turning
// 1 2 3 around improves it.
TEST(SopExchange, ATurnedSegmentIsFoundWhereNoExchangeImproves) {
    testing::RandomProductOptions opt;
    opt.parts = 5;
    opt.precedence_density = 0;
    opt.transition = true;
    Problem pb = compile_problem(testing::random_product(1, opt));
    for (auto& row : pb.transition) std::fill(row.begin(), row.end(), 10.0);
    auto cheap = [&](int x, int y) { pb.transition[x][y] = pb.transition[y][x] = 1.0; };
    cheap(0, 3);
    cheap(3, 2);
    cheap(2, 1);
    cheap(1, 4);
    for (int x = 1; x < 5; ++x) pb.transition[x][0] = 100.0;
    for (int y = 0; y < 4; ++y) pb.transition[4][y] = 100.0;
    const Objective o = make_objective("weighted:direction=0,tool=0,transition=1", pb);
    const StopCondition unlimited;
    const std::vector<int> start = {0, 1, 2, 3, 4};
    EXPECT_NEAR(best_exchange(pb, start, false), travel_of(pb, start), 1e-9)
        << "the example must be a local optimum of the pure exchange";
    for (const bool reversals : {false, true}) {
        TravelExchange exchange(pb, pb.n, pb.n, reversals);
        Rng rng(1);
        RunTracker tracker(pb, o, unlimited, nullptr);
        std::vector<int> seq = start;
        exchange.descend(seq, tracker, rng, true);
        if (reversals) EXPECT_EQ(seq, (std::vector<int>{0, 3, 2, 1, 4}));
        else EXPECT_EQ(seq, start);
    }
}

// The asymmetry that decides whether the iterated local search turns segments: 0 for symmetric
// costs, whatever the costs between parts that precedence orders (that arc is never taken one
// way); 1 when every pair costs something one way and nothing the other; in between the share
// of the costs' sum that differs.
TEST(SopExchange, AsymmetryIsTheShareOfTheCostsThatDiffersBetweenTheTwoWays) {
    Problem pb = random_sop(5, 12, 0.2);
    const int n = pb.n;
    auto at = [&](int a, int b) -> double& {
        return pb.transition[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
    };
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) at(a, b) = at(b, a) = 1 + (a * 7 + b * 3) % 11;
    EXPECT_DOUBLE_EQ(TravelExchange::asymmetry(pb), 0.0);
    int ordered_pairs = 0;
    for (int a = 0; a < n; ++a)
        for (const int later : pb.successors[static_cast<std::size_t>(a)]) {
            at(later, a) = 999;  // against the precedence: never on a feasible path
            ++ordered_pairs;
        }
    ASSERT_GT(ordered_pairs, 0);
    EXPECT_DOUBLE_EQ(TravelExchange::asymmetry(pb), 0.0);
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) {
            at(a, b) = 2;
            at(b, a) = 0;
        }
    EXPECT_DOUBLE_EQ(TravelExchange::asymmetry(pb), 1.0);
    // 3 one way and 1 the other on every pair: |3 - 1| / (3 + 1).
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) {
            at(a, b) = 3;
            at(b, a) = 1;
        }
    EXPECT_DOUBLE_EQ(TravelExchange::asymmetry(pb), 0.5);
}

// A kick keeps precedence, on products where most exchanges would break it.
TEST(SopExchange, RandomExchangesKeepPrecedence) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const Problem pb = random_sop(seed, 30, 0.3);
        TravelExchange exchange(pb, pb.n, 10, true);
        Rng rng(seed);
        std::vector<int> seq = topological_order(pb);
        int moved = 0;
        for (int k = 0; k < 200; ++k) {
            const std::vector<int> before = seq;
            if (exchange.random_exchange(seq, 1 + k % 8, rng)) moved += seq != before;
            ASSERT_TRUE(is_feasible(pb, seq)) << "seed " << seed << ", kick " << k;
        }
        EXPECT_GT(moved, 0);
    }
}

// The travel objective of an SOP product and its optimum, proven by the exact DP.
struct ProvenSop {
    Problem pb;
    Objective objective;
    double optimum;
};

ProvenSop proven_sop(std::uint64_t seed, int n, double density) {
    Problem pb = random_sop(seed, n, density);
    Objective objective = make_objective("weighted:direction=0,tool=0,transition=1", pb);
    const SolveResult dp = run_solver("exact", pb, objective, StopCondition{}, SolverOptions{});
    EXPECT_EQ(dp.status, Status::Optimal);
    const double optimum = dp.exact ? dp.exact->optimal_weighted_cost : -1;
    return {std::move(pb), std::move(objective), optimum};
}

// The iterated local search under travel alone reaches the exact DP's optimum on small random
// products, and the same seed gives the same sequence.
TEST(SopExchange, TheLocalSearchReachesTheExactOptimumOfSmallProducts) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const auto [pb, o, optimum] = proven_sop(seed, 8 + static_cast<int>(seed % 7), 0.15);
        StopCondition stop;
        stop.max_evaluations = 2'000'000;
        SolverOptions options;
        options.seed = seed;
        const SolveResult ils = run_solver("ils", pb, o, stop, options);
        EXPECT_TRUE(is_feasible(pb, ils.best));
        EXPECT_NEAR(ils.cost, optimum, 1e-9) << "seed " << seed;
        EXPECT_EQ(run_solver("ils", pb, o, stop, options).best, ils.best);
    }
}

// With walks that start afresh every few rounds, the run still keeps the best of all its walks:
// it ends at the DP's optimum, its history of improvements never gets worse, and the same seed
// gives the same sequence.
TEST(SopExchange, FreshWalksKeepTheBestOfTheRun) {
    struct History : Observer {
        std::vector<double> costs;
        void on_improvement(const HistoryPoint& p) override { costs.push_back(p.best_cost); }
    };
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const auto [pb, o, optimum] = proven_sop(100 + seed, 10 + static_cast<int>(seed % 5), 0.1);
        StopCondition stop;
        stop.max_evaluations = 1'000'000;
        SolverOptions options;
        options.seed = seed;
        options.params = {{"fresh_start", "20"}, {"restart", "5"}};
        History history;
        const SolveResult ils = run_solver("ils", pb, o, stop, options, &history);
        EXPECT_TRUE(is_feasible(pb, ils.best));
        EXPECT_NEAR(ils.cost, optimum, 1e-9) << "seed " << seed;
        ASSERT_FALSE(history.costs.empty());
        for (std::size_t k = 1; k < history.costs.size(); ++k) EXPECT_LT(history.costs[k], history.costs[k - 1]) << "seed " << seed;
        EXPECT_NEAR(history.costs.back(), ils.cost, 1e-9);
        EXPECT_EQ(run_solver("ils", pb, o, stop, options).best, ils.best);
    }
}

}  // namespace
}  // namespace asmplan
