// SPDX-License-Identifier: Apache-2.0
// A part's mesh as FCL's bounding-volume hierarchy (OBB-RSS), for the contact and overlap tests
// and the collision check of the parts in the cell.
#pragma once

#include <memory>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include "cad/cad_model.hpp"

namespace asmplan {

inline std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> fcl_mesh(const std::vector<Vec3>& vertices,
                                                             const std::vector<std::array<int, 3>>& faces) {
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> points;
    points.reserve(vertices.size());
    for (const Vec3& v : vertices) points.emplace_back(v[0], v[1], v[2]);
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(faces.size());
    for (const auto& t : faces)
        triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
    model->beginModel();
    model->addSubModel(points, triangles);
    model->endModel();
    return model;
}

inline std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> fcl_mesh(const TriangleMesh& mesh) {
    return fcl_mesh(mesh.vertices, mesh.triangles);
}

}  // namespace asmplan
