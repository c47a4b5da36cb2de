// SPDX-License-Identifier: Apache-2.0
// Contact (liaison) between the parts of a CAD assembly: two parts are in contact when their
// surfaces come within the tolerance of each other.
#pragma once

#include <atomic>
#include <vector>

#include "cad/cad_model.hpp"
#include "model/product.hpp"

namespace asmplan {

// contact[i][j] = contact[j][i] = 1 when the meshes of parts i and j are at most `tolerance`
// (mm) apart (or overlap). Computed with FCL's bounding-volume hierarchies, pairs in parallel.
// `stop`, once true, skips the pairs still to measure (the caller throws the result away).
IntMatrix contact_matrix(const std::vector<TriangleMesh>& meshes, double tolerance, int threads,
                         const std::atomic<bool>* stop = nullptr);

}  // namespace asmplan
