// SPDX-License-Identifier: Apache-2.0
// The Mann-Whitney U test and Holm's adjustment against computations made here another way: the
// exact p-value by listing every split of the pooled values, Holm's by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "experiments/significance.hpp"

namespace asmplan {
namespace {

// The two-sided exact p-value by brute force: every way to choose which of the pooled values
// are the first sample's, counting the splits whose U lies at least as far from its mean.
double brute_force_p(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> pooled(a);
    pooled.insert(pooled.end(), b.begin(), b.end());
    const std::size_t n = pooled.size(), n1 = a.size();
    auto u_of = [&](const std::vector<bool>& in_first) {
        double u = 0;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j)
                if (in_first[i] && !in_first[j] && pooled[i] < pooled[j]) u += 1;  // smaller is better
        return u;
    };
    std::vector<bool> observed(n, false);
    for (std::size_t i = 0; i < n1; ++i) observed[i] = true;
    const double mean = static_cast<double>(n1 * b.size()) / 2;
    const double distance = std::fabs(u_of(observed) - mean);
    std::vector<bool> split(n, false);
    std::fill(split.begin(), split.begin() + static_cast<long>(n1), true);
    std::sort(split.begin(), split.end());
    double total = 0, extreme = 0;
    do {
        total += 1;
        if (std::fabs(u_of(split) - mean) >= distance - 1e-9) extreme += 1;
    } while (std::next_permutation(split.begin(), split.end()));
    return extreme / total;
}

TEST(Significance, TheExactPValueEqualsTheCountOfEverySplit) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 40; ++trial) {
        const std::size_t n1 = 1 + rng() % 7, n2 = 1 + rng() % 7;
        std::vector<double> values(n1 + n2);
        std::iota(values.begin(), values.end(), 1.0);
        std::shuffle(values.begin(), values.end(), rng);
        const std::vector<double> a(values.begin(), values.begin() + static_cast<long>(n1)),
            b(values.begin() + static_cast<long>(n1), values.end());
        const RankTest t = mann_whitney(a, b, false);
        ASSERT_TRUE(t.exact);
        EXPECT_NEAR(t.p_value, brute_force_p(a, b), 1e-12) << "trial " << trial;
    }
}

TEST(Significance, UCountsThePairsWonInTheObjectivesSense) {
    // 1 < 2 < 3 < 4: minimising, the first sample wins all four pairs.
    EXPECT_EQ(mann_whitney({1, 2}, {3, 4}, false).u, 4);
    EXPECT_EQ(mann_whitney({1, 2}, {3, 4}, true).u, 0);
    EXPECT_EQ(mann_whitney({1, 3}, {3, 4}, false).u, 3.5);  // the tie 3 = 3 counts half
}

TEST(Significance, TheNormalApproximationFollowsItsFormula) {
    // 10 runs each, all of the first better: U = 100, mean 50, variance 10*10*21/12 = 175; with
    // the continuity correction z = 49.5 / sqrt(175).
    std::vector<double> a, b;
    for (int k = 0; k < 10; ++k) {
        a.push_back(k);
        b.push_back(100 + k);
    }
    const RankTest t = mann_whitney(a, b, false);
    EXPECT_FALSE(t.exact);
    EXPECT_EQ(t.u, 100);
    EXPECT_NEAR(t.p_value, std::erfc(49.5 / std::sqrt(175.0) / std::sqrt(2.0)), 1e-15);
    // Every value the same: nothing to tell apart.
    EXPECT_EQ(mann_whitney({5, 5, 5}, {5, 5, 5, 5}, false).p_value, 1);
}

TEST(Significance, HolmMultipliesTheKthSmallestByTheHypothesesLeft) {
    // By hand: sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 = 0.02, 0.03, 0.06, 0.04, made
    // monotone: 0.02, 0.03, 0.06, 0.06.
    const std::vector<double> adjusted = holm_adjusted({0.01, 0.04, 0.03, 0.005});
    ASSERT_EQ(adjusted.size(), 4u);
    EXPECT_NEAR(adjusted[0], 0.03, 1e-15);
    EXPECT_NEAR(adjusted[1], 0.06, 1e-15);
    EXPECT_NEAR(adjusted[2], 0.06, 1e-15);
    EXPECT_NEAR(adjusted[3], 0.02, 1e-15);
    EXPECT_EQ(holm_adjusted({0.6, 0.7})[1], 1);  // never above 1
}

TEST(Significance, PairwiseTestsNameTheAlgorithmThatEndsBetter) {
    std::vector<double> good, bad, same;
    for (int k = 0; k < 30; ++k) {
        good.push_back(k);
        bad.push_back(1000 + k);
        same.push_back(k + 0.5);
    }
    const std::vector<PairwiseTest> tests = pairwise_tests({"good", "bad", "same"}, {good, bad, same}, false);
    ASSERT_EQ(tests.size(), 3u);
    EXPECT_EQ(tests[0].better, "good");  // good vs bad
    EXPECT_EQ(tests[1].better, "");      // good vs same: interleaved
    EXPECT_EQ(tests[2].better, "same");  // bad vs same
    EXPECT_GE(tests[0].holm_p, tests[0].test.p_value);
}

}  // namespace
}  // namespace asmplan
