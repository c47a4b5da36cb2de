// SPDX-License-Identifier: Apache-2.0
// Pareto fronts: the exact front against a brute force of every feasible sequence, NSGA-II
// against the exact front, and the hypervolume against a count of grid cells.
#include "solvers/pareto.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <set>

#include "io/product_json.hpp"
#include "planning/pareto.hpp"
#include "util/errors.hpp"
#include "../support/feasible_sequences.hpp"
#include "../support/paths.hpp"
#include "../support/random_product.hpp"

namespace asmplan {
namespace {

std::vector<double> values_of(const Problem& pb, const std::vector<Criterion>& criteria, const std::vector<int>& sequence) {
    const Metrics m = evaluate(pb, sequence);
    std::vector<double> v;
    for (Criterion c : criteria) v.push_back(criterion_value(c, m));
    return v;
}

// The non-dominated value vectors of every feasible sequence, each valued by evaluate(),
// dominance checked pairwise.
std::set<std::vector<double>> brute_force_front(const Problem& pb, const std::vector<Criterion>& criteria) {
    std::set<std::vector<double>> all;
    testing::for_each_feasible_sequence(pb,
                                        [&](const std::vector<int>& sequence) { all.insert(values_of(pb, criteria, sequence)); });
    std::set<std::vector<double>> front;
    for (const auto& a : all) {
        bool beaten = false;
        for (const auto& b : all) beaten = beaten || dominates(b, a);
        if (!beaten) front.insert(a);
    }
    return front;
}

ParetoOutcome front_of(const Problem& pb, const std::string& criteria, const std::string& algorithm, std::uint64_t seed = 1,
                       std::uint64_t evaluations = 0) {
    ParetoRequest request;
    request.criteria = criteria;
    request.algorithm = algorithm;
    request.seed = seed;
    request.stop.max_evaluations = evaluations;
    return pareto_front(pb, request);
}

const char* const criteria_sets[] = {"direction,tool", "tool,stability", "direction,tool,operation,stability"};

TEST(Pareto, TheExactFrontIsTheBruteForceFront) {
    for (const char* name : {"wall_rack", "motor_drive", "fourteen_component", "punching_machine", "eccentric_milling"}) {
        const Problem pb = compile_problem(read_product_file(testing::product_path(name)));
        for (const char* criteria : criteria_sets) {
            SCOPED_TRACE(std::string(name) + " " + criteria);
            const ParetoOutcome exact = front_of(pb, criteria, "exact");
            ASSERT_TRUE(exact.result.complete);
            std::set<std::vector<double>> got;
            for (const ParetoPoint& p : exact.result.front) {
                EXPECT_TRUE(evaluate(pb, p.sequence).feasible);
                // The sequence traced back really has the point's values.
                EXPECT_EQ(values_of(pb, exact.criteria, p.sequence), p.values);
                got.insert(p.values);
            }
            EXPECT_EQ(got.size(), exact.result.front.size());
            EXPECT_EQ(got, brute_force_front(pb, exact.criteria));
        }
    }
}

TEST(Pareto, TheExactFrontWithTravelOnRandomProducts) {
    for (int seed = 1; seed <= testing::random_cases(12); ++seed) {
        testing::RandomProductOptions options;
        options.parts = 7;
        options.transition = true;
        options.interference = seed % 2 == 0;
        options.keep_feasible = true;
        const Problem pb = compile_problem(testing::random_product(static_cast<std::uint64_t>(seed), options));
        SCOPED_TRACE(seed);
        const ParetoOutcome exact = front_of(pb, "travel,tool,stability", "exact");
        std::set<std::vector<double>> got;
        for (const ParetoPoint& p : exact.result.front) got.insert(p.values);
        EXPECT_EQ(got, brute_force_front(pb, exact.criteria));
    }
}

TEST(Pareto, NsgaTwoFindsNoPointBeyondTheExactFront) {
    const Problem pb = compile_problem(read_product_file(testing::product_path("fourteen_component")));
    const std::string criteria = "direction,tool,operation,stability";
    const ParetoOutcome exact = front_of(pb, criteria, "exact");
    const ParetoOutcome heuristic = front_of(pb, criteria, "nsga2", 3, 20000);
    ASSERT_FALSE(heuristic.result.front.empty());
    EXPECT_FALSE(heuristic.result.exact);
    for (const ParetoPoint& p : heuristic.result.front) {
        EXPECT_TRUE(evaluate(pb, p.sequence).feasible);
        EXPECT_EQ(values_of(pb, heuristic.criteria, p.sequence), p.values);
        // Weakly dominated by a point of the proven front.
        bool covered = false;
        for (const ParetoPoint& q : exact.result.front)
            covered = covered || q.values == p.values || dominates(q.values, p.values);
        EXPECT_TRUE(covered);
        for (const ParetoPoint& q : heuristic.result.front) EXPECT_FALSE(dominates(q.values, p.values));
    }
    const std::vector<double> reference = reference_point({exact.result.front, heuristic.result.front});
    std::vector<std::vector<double>> e, h;
    for (const ParetoPoint& p : exact.result.front) e.push_back(p.values);
    for (const ParetoPoint& p : heuristic.result.front) h.push_back(p.values);
    EXPECT_LE(hypervolume(h, reference), hypervolume(e, reference) + 1e-9);
    // The same seed gives the same front.
    const ParetoOutcome again = front_of(pb, criteria, "nsga2", 3, 20000);
    ASSERT_EQ(again.result.front.size(), heuristic.result.front.size());
    for (std::size_t k = 0; k < again.result.front.size(); ++k)
        EXPECT_EQ(again.result.front[k].sequence, heuristic.result.front[k].sequence);
}

TEST(Pareto, HypervolumeCountsTheDominatedCells) {
    // Integer points: the dominated region below the reference is a union of unit cells, counted
    // one by one.
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int> coordinate(0, 5);
    for (std::size_t d = 2; d <= 4; ++d)
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<std::vector<double>> points(5, std::vector<double>(d));
            for (auto& p : points)
                for (double& x : p) x = coordinate(rng);
            const std::vector<double> reference(d, 6.0);
            long cells = 0;
            std::vector<int> cell(d, 0);
            while (true) {
                bool inside = false;
                for (const auto& p : points) {
                    bool below = true;
                    for (std::size_t i = 0; i < d; ++i) below = below && p[i] <= cell[i];
                    inside = inside || below;
                }
                cells += inside;
                std::size_t i = 0;
                while (i < d && ++cell[i] == 6) cell[i++] = 0;
                if (i == d) break;
            }
            EXPECT_DOUBLE_EQ(hypervolume(points, reference), static_cast<double>(cells)) << "d " << d << " trial " << trial;
        }
}

TEST(Pareto, BadRequestsAreRefused) {
    const Problem pb = compile_problem(read_product_file(testing::product_path("motor_drive")));
    EXPECT_THROW(front_of(pb, "direction", "auto"), UsageError);
    EXPECT_THROW(front_of(pb, "direction,speed", "auto"), UsageError);
    EXPECT_THROW(front_of(pb, "direction,direction", "auto"), UsageError);
    EXPECT_THROW(front_of(pb, "direction,tool,operation,stability,travel", "auto"), UsageError);
    EXPECT_THROW(front_of(pb, "direction,cycle", "auto"), UsageError);  // no cell given
    EXPECT_THROW(front_of(pb, "direction,tool", "ga"), UsageError);
}

}  // namespace
}  // namespace asmplan
