// SPDX-License-Identifier: Apache-2.0
// The linear assignment problem: the least total cost of matching every row of a square cost
// matrix to a distinct column, by the Hungarian method (the O(m^3) form with row
// and column potentials). The branch and bound's root bound for travel (solvers/branch_and_bound.cpp).
#pragma once

#include <vector>

namespace asmplan {

/// Entries at or above `forbidden` are arcs that may not be chosen; the result is infinity when
/// every assignment needs one.
double least_assignment(const std::vector<std::vector<double>>& cost, double forbidden);

}  // namespace asmplan
