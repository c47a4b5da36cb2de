// SPDX-License-Identifier: Apache-2.0
// Whether one algorithm's runs end better than another's: the Mann-Whitney U test (Mann and
// Whitney 1947) of each run's best value for every pair of algorithms, two-sided, its p-values
// adjusted for the number of pairs by Holm's step-down method (Holm 1979), as comparisons of
// metaheuristics report them. The U of the first algorithm counts the pairs of runs in which its
// value is better (in the objective's sense), ties half. The p-value is exact (every split of
// the pooled runs counted) when neither sample exceeds exact_sample_limit runs and no values tie,
// otherwise the normal approximation with the tie correction of the variance and a continuity
// correction of 0.5.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace asmplan {

inline constexpr int exact_sample_limit = 8;
inline constexpr double significance_level = 0.05;

struct RankTest {
    double u = 0;        ///< of the first sample: pairs in which it is better, ties half
    double p_value = 1;  ///< two-sided
    bool exact = false;
};

/// `larger_is_better`: the objective is maximised. Samples of fewer than one value give p = 1.
RankTest mann_whitney(const std::vector<double>& first, const std::vector<double>& second, bool larger_is_better);

/// Holm's adjusted p-values, in the order given: the k-th smallest p times (m - k + 1), made
/// monotone and at most 1.
std::vector<double> holm_adjusted(const std::vector<double>& p_values);

struct PairwiseTest {
    std::string first, second;
    RankTest test;
    double holm_p = 1;
    std::string better;  ///< the algorithm whose runs end better, when holm_p < significance_level; else empty
};

/// Every pair of `algorithms` (in their order), from `values[a]`, the best value of each run of
/// algorithm a.
std::vector<PairwiseTest> pairwise_tests(const std::vector<std::string>& algorithms,
                                         const std::vector<std::vector<double>>& values, bool larger_is_better);

std::string format_pairwise_tests(const std::vector<PairwiseTest>& tests);
nlohmann::json pairwise_tests_to_json(const std::vector<PairwiseTest>& tests);

}  // namespace asmplan
