// SPDX-License-Identifier: Apache-2.0
#include "solvers/pareto.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>

#include "util/errors.hpp"

namespace asmplan {

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
    bool better = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] > b[i]) return false;
        if (a[i] < b[i]) better = true;
    }
    return better;
}

std::vector<ParetoPoint> non_dominated(std::vector<ParetoPoint> points) {
    // Sorted, a point can only be dominated by one before it; equal vectors keep the first met.
    std::stable_sort(points.begin(), points.end(),
                     [](const ParetoPoint& a, const ParetoPoint& b) { return a.values < b.values; });
    std::vector<ParetoPoint> front;
    for (ParetoPoint& p : points) {
        const bool beaten = std::any_of(front.begin(), front.end(), [&](const ParetoPoint& q) {
            return q.values == p.values || dominates(q.values, p.values);
        });
        if (!beaten) front.push_back(std::move(p));
    }
    return front;
}

namespace {

// The hypervolume of `points` (all strictly below `reference`) in their first `dims` values.
double slice_volume(std::vector<std::vector<double>> points, const std::vector<double>& reference, std::size_t dims) {
    if (points.empty()) return 0;
    const std::size_t last = dims - 1;
    if (dims == 1) {
        double least = reference[0];
        for (const auto& p : points) least = std::min(least, p[0]);
        return reference[0] - least;
    }
    std::sort(points.begin(), points.end(), [last](const auto& a, const auto& b) { return a[last] < b[last]; });
    if (dims == 2) {
        // A sweep along the second value: each point adds the strip its first value opens.
        double volume = 0, best_first = reference[0];
        for (std::size_t i = 0; i < points.size(); ++i) {
            best_first = std::min(best_first, points[i][0]);
            const double next = i + 1 < points.size() ? points[i + 1][1] : reference[1];
            volume += (reference[0] - best_first) * (next - points[i][1]);
        }
        return volume;
    }
    double volume = 0;
    std::vector<std::vector<double>> below;
    for (std::size_t i = 0; i < points.size(); ++i) {
        below.push_back(points[i]);
        const double next = i + 1 < points.size() ? points[i + 1][last] : reference[last];
        if (next > points[i][last]) volume += slice_volume(below, reference, dims - 1) * (next - points[i][last]);
    }
    return volume;
}

}  // namespace

double hypervolume(const std::vector<std::vector<double>>& front, const std::vector<double>& reference) {
    std::vector<std::vector<double>> inside;
    for (const auto& p : front) {
        bool below = p.size() == reference.size();
        for (std::size_t i = 0; below && i < p.size(); ++i) below = p[i] < reference[i];
        if (below) inside.push_back(p);
    }
    return reference.empty() ? 0 : slice_volume(std::move(inside), reference, reference.size());
}

std::vector<double> reference_point(const std::vector<std::vector<ParetoPoint>>& fronts) {
    std::vector<double> reference;
    for (const auto& front : fronts)
        for (const auto& p : front) {
            if (reference.empty()) reference.assign(p.values.size(), -std::numeric_limits<double>::infinity());
            for (std::size_t i = 0; i < p.values.size(); ++i) reference[i] = std::max(reference[i], p.values[i]);
        }
    for (double& r : reference) r += 1;
    return reference;
}

const std::vector<ParetoAlgorithmInfo>& pareto_algorithms() {
    static const std::vector<ParetoAlgorithmInfo> rows{pareto_exact_info(), nsga2_info()};
    return rows;
}

const ParetoAlgorithmInfo& find_pareto_algorithm(const std::string& id) {
    std::vector<std::string> ids;
    for (const auto& row : pareto_algorithms()) {
        if (row.id == id) return row;
        ids.push_back(row.id);
    }
    throw UsageError(
        fmt::format("pareto: unknown front algorithm '{}' (front algorithms: {}, or auto)", id, fmt::join(ids, ", ")));
}

}  // namespace asmplan
