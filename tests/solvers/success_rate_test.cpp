// SPDX-License-Identifier: Apache-2.0
// Known optima as fixtures: with default options and a budget of 500 evaluations, every
// algorithm reaches the exact solver's optimum of the papers' products in at least 95 of 100
// runs; random search with the same budget is the control that shows the bar can be missed.
#include <gtest/gtest.h>

#include "experiments/compare.hpp"
#include "io/product_json.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

constexpr std::uint64_t budget = 500;

CompareReport compare(const std::string& product_name, const std::string& objective, const std::vector<std::string>& algos,
                      int runs, std::uint64_t evaluations, Product& product, Problem& pb) {
    product = read_product_file(testing::product_path(product_name));
    pb = compile_problem(product);
    CompareConfig config;
    config.algorithms = algos;
    config.runs = runs;
    config.threads = 2;
    config.stop.max_evaluations = evaluations;
    return run_comparison(pb, make_objective(objective, pb), config);
}

const std::vector<std::string> algorithms{"ga", "sa", "gsa", "cs", "ics", "aco", "pso", "ihs"};

void expect_success(const std::string& product_name, double optimum) {
    Product product;
    Problem pb;
    std::vector<std::string> algos = algorithms;
    algos.push_back("random");
    const CompareReport report = compare(product_name, "lakshman", algos, 100, budget, product, pb);
    ASSERT_EQ(report.optimum_source, "exact");
    // The optimum: the fewest direction + tool changes, from DESIGN.md's exhaustive check.
    EXPECT_NEAR(report.reference_value, 0.0005 * optimum, 1e-12);
    for (const auto& s : report.summaries) {
        EXPECT_EQ(s.runs_feasible, 100) << s.algorithm;
        if (s.algorithm == "random") continue;
        EXPECT_GE(s.runs_optimal, 95) << s.algorithm << " on " << product_name;
    }
}

TEST(SuccessRate, MotorDriveEveryAlgorithmReachesTheOptimum) { expect_success("motor_drive", 12); }

TEST(SuccessRate, PunchingMachineEveryAlgorithmReachesTheOptimum) { expect_success("punching_machine", 9); }

TEST(SuccessRate, RandomSearchIsAControlThatMissesTheBar) {
    // 3,072 optima among 870,912 feasible sequences: 500 random samples are not enough.
    Product product;
    Problem pb;
    const CompareReport report = compare("punching_machine", "lakshman", {"random"}, 100, budget, product, pb);
    EXPECT_LT(report.summaries.front().runs_optimal, 95);
}

TEST(SuccessRate, CuckooSearchFindsTheFourteenComponentOptimumInEveryRun) {
    Product product;
    Problem pb;
    const CompareReport report = compare("fourteen_component", "mishra-deb", {"cs"}, 30, 0, product, pb);
    ASSERT_EQ(report.optimum_source, "exact");
    EXPECT_GE(report.reference_value, 1.5269 - 5e-5);
    EXPECT_EQ(report.summaries.front().runs_optimal, 30);
}

TEST(SuccessRate, ResultsDoNotDependOnTheThreadCount) {
    Product product;
    Problem pb;
    product = read_product_file(testing::product_path("punching_machine"));
    pb = compile_problem(product);
    CompareConfig config;
    config.algorithms = {"cs", "ga"};
    config.runs = 6;
    config.stop.max_evaluations = 300;
    const Objective o = make_objective("lakshman", pb);
    config.threads = 1;
    const CompareReport one = run_comparison(pb, o, config);
    config.threads = 2;
    const CompareReport two = run_comparison(pb, o, config);
    ASSERT_EQ(one.runs.size(), two.runs.size());
    for (std::size_t k = 0; k < one.runs.size(); ++k) {
        EXPECT_EQ(one.runs[k].result.best, two.runs[k].result.best);
        EXPECT_EQ(one.runs[k].seed, two.runs[k].seed);
    }
}

}  // namespace
}  // namespace asmplan
