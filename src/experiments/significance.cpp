// SPDX-License-Identifier: Apache-2.0
#include "experiments/significance.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "util/text_table.hpp"

namespace asmplan {

namespace {

// The number of ways n1 + n2 distinct values split so that the first sample's U is u, for every
// u in [0, n1 n2] (the recursion of Mann and Whitney 1947: the largest value is in one sample or
// the other).
std::vector<double> u_distribution(int n1, int n2) {
    // counts[a][b] is the distribution for samples of a and b values.
    std::vector<std::vector<std::vector<double>>> counts(static_cast<std::size_t>(n1 + 1),
                                                         std::vector<std::vector<double>>(static_cast<std::size_t>(n2 + 1)));
    for (int a = 0; a <= n1; ++a)
        for (int b = 0; b <= n2; ++b) {
            auto& f = counts[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
            f.assign(static_cast<std::size_t>(a * b + 1), 0);
            if (a == 0 || b == 0) {
                f[0] = 1;
                continue;
            }
            // The largest value in the first sample beats all b of the second.
            const auto& first = counts[static_cast<std::size_t>(a - 1)][static_cast<std::size_t>(b)];
            for (std::size_t u = 0; u < first.size(); ++u) f[u + static_cast<std::size_t>(b)] += first[u];
            const auto& second = counts[static_cast<std::size_t>(a)][static_cast<std::size_t>(b - 1)];
            for (std::size_t u = 0; u < second.size(); ++u) f[u] += second[u];
        }
    return counts[static_cast<std::size_t>(n1)][static_cast<std::size_t>(n2)];
}

}  // namespace

RankTest mann_whitney(const std::vector<double>& first, const std::vector<double>& second, bool larger_is_better) {
    RankTest t;
    const auto n1 = static_cast<double>(first.size()), n2 = static_cast<double>(second.size());
    if (first.empty() || second.empty()) return t;
    bool ties = false;
    for (double a : first)
        for (double b : second) {
            if (a == b) {
                t.u += 0.5;
                ties = true;
            } else if (larger_is_better ? a > b : a < b) {
                t.u += 1;
            }
        }
    // Ties within a sample matter to the variance too.
    std::vector<double> pooled(first);
    pooled.insert(pooled.end(), second.begin(), second.end());
    std::sort(pooled.begin(), pooled.end());
    double tie_term = 0;
    for (std::size_t k = 0; k < pooled.size();) {
        std::size_t j = k;
        while (j < pooled.size() && pooled[j] == pooled[k]) ++j;
        const auto run = static_cast<double>(j - k);
        tie_term += run * run * run - run;
        ties = ties || run > 1;
        k = j;
    }
    const double mean = n1 * n2 / 2;
    if (!ties && first.size() <= exact_sample_limit && second.size() <= exact_sample_limit) {
        const std::vector<double> f = u_distribution(static_cast<int>(first.size()), static_cast<int>(second.size()));
        const double total = std::accumulate(f.begin(), f.end(), 0.0);
        // Two-sided: twice the smaller tail of the observed U (the distribution is symmetric).
        const double low = std::min(t.u, n1 * n2 - t.u);
        double tail = 0;
        for (std::size_t u = 0; static_cast<double>(u) <= low; ++u) tail += f[u];
        t.p_value = std::min(1.0, 2 * tail / total);
        t.exact = true;
        return t;
    }
    const double n = n1 + n2;
    const double variance = n1 * n2 / 12 * ((n + 1) - tie_term / (n * (n - 1)));
    if (variance <= 0) return t;  // every value the same
    const double z = std::max(0.0, std::fabs(t.u - mean) - 0.5) / std::sqrt(variance);
    t.p_value = std::min(1.0, std::erfc(z / std::sqrt(2.0)));
    return t;
}

std::vector<double> holm_adjusted(const std::vector<double>& p_values) {
    const std::size_t m = p_values.size();
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
    std::vector<double> adjusted(m);
    double running = 0;
    for (std::size_t k = 0; k < m; ++k) {
        running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p_values[order[k]]));
        adjusted[order[k]] = running;
    }
    return adjusted;
}

std::vector<PairwiseTest> pairwise_tests(const std::vector<std::string>& algorithms,
                                         const std::vector<std::vector<double>>& values, bool larger_is_better) {
    std::vector<PairwiseTest> tests;
    std::vector<double> pairs;
    for (std::size_t a = 0; a < algorithms.size(); ++a)
        for (std::size_t b = a + 1; b < algorithms.size(); ++b) {
            tests.push_back({algorithms[a], algorithms[b], mann_whitney(values[a], values[b], larger_is_better), 1, ""});
            pairs.push_back(static_cast<double>(values[a].size() * values[b].size()));
        }
    std::vector<double> p(tests.size());
    for (std::size_t k = 0; k < tests.size(); ++k) p[k] = tests[k].test.p_value;
    const std::vector<double> adjusted = holm_adjusted(p);
    for (std::size_t k = 0; k < tests.size(); ++k) {
        PairwiseTest& t = tests[k];
        t.holm_p = adjusted[k];
        if (t.holm_p < significance_level && 2 * t.test.u != pairs[k]) t.better = 2 * t.test.u > pairs[k] ? t.first : t.second;
    }
    return tests;
}

std::string format_pairwise_tests(const std::vector<PairwiseTest>& tests) {
    if (tests.empty()) return "";
    TextTable table({"pair", "U", "p", "Holm p", "ends better"});
    for (const auto& t : tests)
        table.add({fmt::format("{} vs {}", t.first, t.second), fmt::format("{:g}", t.test.u),
                   fmt::format("{:.3g}{}", t.test.p_value, t.test.exact ? " (exact)" : ""), fmt::format("{:.3g}", t.holm_p),
                   t.better.empty() ? std::string("no difference at 5%") : t.better});
    return fmt::format("Mann-Whitney U test of the runs' best values, two-sided, Holm-adjusted over {} pair{}:\n\n", tests.size(),
                       tests.size() == 1 ? "" : "s") +
           table.render();
}

nlohmann::json pairwise_tests_to_json(const std::vector<PairwiseTest>& tests) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& t : tests)
        list.push_back({{"first", t.first},
                        {"second", t.second},
                        {"u", t.test.u},
                        {"p_value", t.test.p_value},
                        {"exact", t.test.exact},
                        {"holm_p", t.holm_p},
                        {"better", t.better.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.better)}});
    return list;
}

}  // namespace asmplan
