// SPDX-License-Identifier: Apache-2.0
// The exact solver against the papers' checked counts and against brute-force enumeration.
#include "solvers/exact.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "io/product_json.hpp"
#include "solvers/registry.hpp"
#include "../support/paths.hpp"
#include "../support/random_product.hpp"

namespace asmplan {
namespace {

SolveResult solve_exact(const Problem& pb, const std::string& objective, int list = 0, double max_states = 2e7) {
    SolverOptions options;
    options.max_solutions = list;
    options.params["max_states"] = std::to_string(static_cast<long long>(max_states));
    return run_solver("exact", pb, make_objective(objective, pb), StopCondition{}, options);
}

TEST(Exact, MotorDriveCountsOfDesign) {
    const Product product = read_product_file(testing::product_path("motor_drive"));
    const Problem pb = compile_problem(product);
    const SolveResult dirs = solve_exact(pb, "weighted:direction=1,tool=0");
    ASSERT_EQ(dirs.status, Status::Optimal);
    EXPECT_EQ(dirs.exact->feasible_sequences.to_string(), "180");
    EXPECT_EQ(dirs.metrics.direction_changes, 4);
    EXPECT_EQ(dirs.exact->optimal_sequences.to_string(), "180");  // every one has 4
    const SolveResult tools = solve_exact(pb, "weighted:direction=0,tool=1");
    EXPECT_EQ(tools.metrics.tool_changes, 8);
    EXPECT_EQ(tools.exact->optimal_sequences.to_string(), "48");
    const SolveResult sum = solve_exact(pb, "lakshman", 100);
    EXPECT_EQ(sum.metrics.direction_changes + sum.metrics.tool_changes, 12);
    EXPECT_EQ(sum.exact->optimal_sequences.to_string(), "48");
    EXPECT_EQ(sum.exact->optimal_list.size(), 48u);
    // The two sequences Lakshman and Yatindra 2017 prints from its brute force are among the optima.
    std::vector<std::vector<int>> listed;
    for (const auto& s : sum.exact->optimal_list) listed.push_back(ids_from_sequence(s));
    EXPECT_NE(std::find(listed.begin(), listed.end(), std::vector<int>{1, 2, 3, 5, 7, 8, 11, 4, 9, 12, 6, 10}), listed.end());
    EXPECT_NE(std::find(listed.begin(), listed.end(), std::vector<int>{1, 2, 3, 5, 11, 8, 7, 4, 9, 12, 6, 10}), listed.end());
    for (const auto& s : sum.exact->optimal_list) {
        const Metrics m = evaluate(pb, s);
        EXPECT_TRUE(m.feasible);
        EXPECT_EQ(m.direction_changes + m.tool_changes, 12);
    }
}

TEST(Exact, PunchingMachineCountsOfDesign) {
    const Product product = read_product_file(testing::product_path("punching_machine"));
    const Problem pb = compile_problem(product);
    const SolveResult sum = solve_exact(pb, "murali");
    ASSERT_EQ(sum.status, Status::Optimal);
    EXPECT_EQ(sum.exact->feasible_sequences.to_string(), "870912");
    EXPECT_EQ(sum.metrics.direction_changes + sum.metrics.tool_changes, 9);
    EXPECT_EQ(sum.exact->optimal_sequences.to_string(), "3072");
    EXPECT_EQ(solve_exact(pb, "weighted:direction=1,tool=0").metrics.direction_changes, 3);
    EXPECT_EQ(solve_exact(pb, "weighted:direction=0,tool=1").metrics.tool_changes, 6);
}

TEST(Exact, FourteenComponentOptimumIsAtLeastThePapers) {
    const Product product = read_product_file(testing::product_path("fourteen_component"));
    const Problem pb = compile_problem(product);
    const SolveResult r = solve_exact(pb, "mishra-deb");
    ASSERT_EQ(r.status, Status::Optimal);
    EXPECT_GE(r.value, 1.5269 - 5e-5);  // the paper's CS result is feasible, so the optimum is no worse
    EXPECT_TRUE(r.metrics.feasible);
}

// Brute force: every permutation, feasibility and cost from evaluate() and the objective.
struct Brute {
    double best = INFINITY;
    unsigned long long feasible = 0, optimal = 0;
};

Brute brute_force(const Problem& pb, const Objective& o) {
    std::vector<int> seq(static_cast<std::size_t>(pb.n));
    for (int i = 0; i < pb.n; ++i) seq[static_cast<std::size_t>(i)] = i;
    Brute b;
    std::vector<double> costs;
    do {
        const Metrics m = evaluate(pb, seq);
        if (!m.feasible) continue;
        ++b.feasible;
        costs.push_back(o.cost(m));
    } while (std::next_permutation(seq.begin(), seq.end()));
    for (double c : costs) b.best = std::min(b.best, c);
    for (double c : costs) b.optimal += std::fabs(c - b.best) <= 1e-9 * (1 + std::fabs(b.best));
    return b;
}

TEST(Exact, AgreesWithBruteForceOnRandomProducts) {
    const std::vector<std::string> objectives{"lakshman", "mishra-deb", "shan", "murali:w=0.3",
                                              "weighted:direction=1,tool=2,operation=1,stability=0.5,base=3,transition=0.25,separation=2",
                                              "lexicographic:order=tool_changes>-stability_index>direction_changes",
                                              "song"};
    int checked = 0;
    const int cases = testing::random_cases(100);
    for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(cases); ++seed) {
        testing::RandomProductOptions opt;
        opt.parts = 3 + static_cast<int>(seed % 7);  // 3..9
        if (opt.parts > 8 && seed % 3) opt.parts = 8;  // keep the 9! enumerations few
        opt.interference = seed % 2 == 0;
        opt.transition = seed % 3 == 0;
        opt.subassemblies = seed % 4 == 1;
        opt.precedence_density = seed % 5 == 0 ? 0.05 : 0.25;
        const Product product = testing::random_product(seed, opt);
        const Problem pb = compile_problem(product);
        for (const auto& spec : objectives) {
            const Objective o = make_objective(spec, pb);
            const Brute b = brute_force(pb, o);
            const SolveResult r = run_solver("exact", pb, o, StopCondition{}, SolverOptions{});
            SCOPED_TRACE("seed " + std::to_string(seed) + " objective " + spec + " parts " + std::to_string(opt.parts));
            ASSERT_EQ(r.exact->feasible_sequences.to_string(), std::to_string(b.feasible));
            if (b.feasible == 0) {
                EXPECT_EQ(r.status, Status::Infeasible);
                continue;
            }
            ASSERT_EQ(r.status, Status::Optimal);
            EXPECT_NEAR(r.cost, b.best, 1e-9 * (1 + std::fabs(b.best)));
            EXPECT_EQ(r.exact->optimal_sequences.to_string(), std::to_string(b.optimal));
            ++checked;
        }
    }
    EXPECT_GT(checked, 4 * cases);
}

TEST(Exact, CountsBeyond64BitsExactly) {
    // Three independent chains of 21 parts have 63! / (21!)^3 = C(63,21) * C(42,21) orders:
    // 27619435402363035 * 538257874440 = 14866378592908813372327325400 (computed with
    // arbitrary-precision integers outside asmplan), far above 2^64.
    Product p;
    p.source = "chains";
    const int n = 63;
    for (int i = 1; i <= n; ++i) {
        Part part;
        part.id = i;
        part.tools = {"A"};
        part.directions = {Direction::MinusZ};
        p.parts.push_back(part);
    }
    p.precedence.assign(n, std::vector<int>(n, 0));
    for (int i = 0; i < n; ++i)
        if (i % 21 != 0) p.precedence[static_cast<std::size_t>(i)][static_cast<std::size_t>(i - 1)] = 1;
    p.stability.assign(n, std::vector<int>(n, 0));
    const Problem pb = compile_problem(p);
    const SolveResult r = run_solver("exact", pb, make_objective("lakshman", pb), StopCondition{}, SolverOptions{});
    ASSERT_EQ(r.status, Status::Optimal);
    EXPECT_EQ(r.exact->feasible_sequences.to_string(), "14866378592908813372327325400");
    EXPECT_FALSE(r.exact->feasible_sequences.fits_u64());
}

TEST(Exact, CountSaturatesInsteadOfOverflowing) {
    Count c;
    c.value = ~uint128{0} - 1;
    c += Count(5);
    EXPECT_TRUE(c.saturated);
    EXPECT_EQ(c.to_string().rfind("more than ", 0), 0u);
}

TEST(Exact, StopsCleanlyOnItsBudgetWithABestSequenceAndALowerBound) {
    testing::RandomProductOptions opt;
    opt.parts = 22;
    opt.precedence_density = 0.02;
    const Product product = testing::random_product(7, opt);
    const Problem pb = compile_problem(product);
    const Objective o = make_objective("weighted:direction=1,tool=1,stability=0.5", pb);
    SolverOptions options;
    options.params["max_states"] = "20000";
    const SolveResult r = run_solver("exact", pb, o, StopCondition{}, options);
    EXPECT_EQ(r.status, Status::Timeout);
    ASSERT_EQ(r.best.size(), 22u);
    EXPECT_TRUE(r.metrics.feasible);
    EXPECT_LE(r.exact->lower_bound, o.weights.of(r.metrics) + 1e-9);
    EXPECT_FALSE(r.message.empty());
}

TEST(Exact, StopNowIsHonouredPromptly) {
    testing::RandomProductOptions opt;
    opt.parts = 24;
    opt.precedence_density = 0.0;
    const Product product = testing::random_product(3, opt);
    const Problem pb = compile_problem(product);
    std::atomic<bool> stop_now{true};
    StopCondition stop;
    stop.stop_now = &stop_now;
    const SolveResult r = run_solver("exact", pb, make_objective("lakshman", pb), stop, SolverOptions{});
    EXPECT_EQ(r.status, Status::Timeout);
    EXPECT_TRUE(r.metrics.feasible);
}

}  // namespace
}  // namespace asmplan
