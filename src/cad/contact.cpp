// SPDX-License-Identifier: Apache-2.0
// Mesh-to-mesh distance with FCL (the Flexible Collision Library, Pan et al. 2012): an OBB-RSS hierarchy per part, a box test first, then FCL's distance query.
#include "cad/contact.hpp"

#include <memory>

#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "cad/fcl_mesh.hpp"
#include "util/parallel.hpp"

namespace asmplan {

IntMatrix contact_matrix(const std::vector<TriangleMesh>& meshes, double tolerance, int threads, const std::atomic<bool>* stop) {
    const int n = static_cast<int>(meshes.size());
    std::vector<std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>>> models;
    std::vector<Box3> boxes;
    for (const TriangleMesh& mesh : meshes) {
        if (stop && stop->load()) return IntMatrix(static_cast<std::size_t>(n), std::vector<int>(static_cast<std::size_t>(n), 0));
        models.push_back(fcl_mesh(mesh));
        boxes.push_back(mesh.bounds());
    }
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
            const Box3 &a = boxes[static_cast<std::size_t>(i)], &b = boxes[static_cast<std::size_t>(j)];
            bool apart = false;
            for (int k = 0; k < 3; ++k) apart = apart || a.min[k] > b.max[k] + tolerance || b.min[k] > a.max[k] + tolerance;
            if (!apart) pairs.push_back({i, j});
        }
    }
    std::vector<char> touching(pairs.size(), 0);
    parallel_for(pairs.size(), threads, [&](std::size_t k) {
        if (stop && stop->load(std::memory_order_relaxed)) return;
        fcl::CollisionObjectd a(models[static_cast<std::size_t>(pairs[k].first)]);
        fcl::CollisionObjectd b(models[static_cast<std::size_t>(pairs[k].second)]);
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        fcl::distance(&a, &b, request, result);
        touching[k] = result.min_distance <= tolerance;
    });
    IntMatrix contact(static_cast<std::size_t>(n), std::vector<int>(static_cast<std::size_t>(n), 0));
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        if (!touching[k]) continue;
        contact[static_cast<std::size_t>(pairs[k].first)][static_cast<std::size_t>(pairs[k].second)] = 1;
        contact[static_cast<std::size_t>(pairs[k].second)][static_cast<std::size_t>(pairs[k].first)] = 1;
    }
    return contact;
}

}  // namespace asmplan
