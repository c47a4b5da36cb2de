// SPDX-License-Identifier: Apache-2.0
#include "solvers/assignment.hpp"

#include <algorithm>
#include <limits>

namespace asmplan {

double least_assignment(const std::vector<std::vector<double>>& cost, double forbidden) {
    return least_assignment_with_duals(cost, forbidden).value;
}

Assignment least_assignment_with_duals(const std::vector<std::vector<double>>& cost, double forbidden) {
    const std::size_t m = cost.size();
    std::vector<double> u(m + 1, 0), v(m + 1, 0), way_cost(m + 1);
    std::vector<std::size_t> match(m + 1, 0), way(m + 1, 0);
    std::vector<char> used(m + 1);
    for (std::size_t row = 1; row <= m; ++row) {
        match[0] = row;
        std::size_t column = 0;
        std::fill(way_cost.begin(), way_cost.end(), std::numeric_limits<double>::max());
        std::fill(used.begin(), used.end(), 0);
        do {
            used[column] = 1;
            const std::size_t i = match[column];
            double delta = std::numeric_limits<double>::max();
            std::size_t next = 0;
            for (std::size_t j = 1; j <= m; ++j) {
                if (used[j]) continue;
                const double reduced = cost[i - 1][j - 1] - u[i] - v[j];
                if (reduced < way_cost[j]) {
                    way_cost[j] = reduced;
                    way[j] = column;
                }
                if (way_cost[j] < delta) {
                    delta = way_cost[j];
                    next = j;
                }
            }
            for (std::size_t j = 0; j <= m; ++j) {
                if (used[j]) {
                    u[match[j]] += delta;
                    v[j] -= delta;
                } else {
                    way_cost[j] -= delta;
                }
            }
            column = next;
        } while (match[column] != 0);
        do {
            const std::size_t previous = way[column];
            match[column] = match[previous];
            column = previous;
        } while (column);
    }
    Assignment out;
    for (std::size_t j = 1; j <= m; ++j) out.value += cost[match[j] - 1][j - 1];
    if (out.value >= forbidden) out.value = std::numeric_limits<double>::infinity();
    out.row.assign(u.begin() + 1, u.end());
    out.column.assign(v.begin() + 1, v.end());
    return out;
}

}  // namespace asmplan
