// SPDX-License-Identifier: Apache-2.0
// Interference by assembly-by-disassembly: which part a part sweeps through when it is
// translated out of the assembled product along an axis direction.
#pragma once

#include <atomic>

#include <map>
#include <vector>

#include "cad/cad_model.hpp"
#include "model/direction.hpp"
#include "model/product.hpp"

namespace asmplan {

struct SweepOptions {
    // Surfaces closer than this (mm) touch; they do not collide. Parts that overlap by less
    // than it (a nut modelled on its bolt's diameter, meshing error on coincident cylinders)
    // slide past each other.
    double tolerance = 0.1;
    int threads = 0;  // 0: the machine's cores
    std::vector<Direction> directions{all_directions.begin(), all_directions.end()};
    // Once true, the pairs still to compare are skipped: the result is incomplete, and the
    // caller that set it throws it away (Python's Ctrl-C during an import).
    const std::atomic<bool>* stop = nullptr;
};

// removal[r][i][j] = 1 when part i, translated along r from its assembled place to beyond the
// assembly, sweeps through part j's material (both shrunk by tolerance / 2). The same whatever
// the number of threads and the order of the parts.
std::map<Direction, IntMatrix> removal_interference(const std::vector<TriangleMesh>& meshes, const SweepOptions& options);

// The part shrunk by `offset` (mm): every vertex moved inwards so that each face it touches
// moves by `offset` along its normal.
TriangleMesh shrink_mesh(const TriangleMesh& mesh, double offset);

}  // namespace asmplan
