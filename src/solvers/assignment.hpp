// SPDX-License-Identifier: Apache-2.0
// The linear assignment problem: the least total cost of matching every row of a square cost
// matrix to a distinct column, by the Hungarian method (the O(m^3) form with row
// and column potentials). The branch and bound's root bound for travel, and the potentials its
// node bounds price the arcs with (solvers/completion_bound.cpp).
#pragma once

#include <vector>

namespace asmplan {

/// Entries at or above `forbidden` are arcs that may not be chosen; the result is infinity when
/// every assignment needs one.
double least_assignment(const std::vector<std::vector<double>>& cost, double forbidden);

/// The least assignment with its dual solution: row and column potentials with
/// cost[i][j] - row[i] - column[j] >= 0 for every entry (0 on the chosen ones) and their sum
/// equal to the value (linear programming duality).
struct Assignment {
    double value = 0;  ///< infinity when every assignment needs a forbidden entry
    std::vector<double> row, column;
};
Assignment least_assignment_with_duals(const std::vector<std::vector<double>>& cost, double forbidden);

}  // namespace asmplan
