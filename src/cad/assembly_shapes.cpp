// SPDX-License-Identifier: Apache-2.0
#include "cad/assembly_shapes.hpp"

#include <optional>

#include <cmath>

#include "cad/cad_model.hpp"

namespace asmplan {

bool AssemblyShapes::mate(int part, int other) const {
    if (mates.empty()) return true;
    const auto i = static_cast<std::size_t>(part - 1), j = static_cast<std::size_t>(other - 1);
    return i < mates.size() && j < mates[i].size() && (mates[i][j] != 0 || mates[j][i] != 0);
}

PartShape box_shape(const std::array<double, 3>& size) {
    PartShape s;
    for (int k = 0; k < 8; ++k)
        s.vertices.push_back({(k & 1 ? 0.5 : -0.5) * size[0], (k & 2 ? 0.5 : -0.5) * size[1], (k & 4 ? 0.5 : -0.5) * size[2]});
    // Two triangles a face, wound outwards.
    s.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    s.from = "box";
    return s;
}

PartShape cylinder_shape(double diameter, double height) {
    constexpr int sides = 24;
    const double pi = std::acos(-1.0);
    // The polygon's sides touch the circle, so its corners lie outside it.
    const double corner = diameter / 2 / std::cos(pi / sides);
    PartShape s;
    for (int k = 0; k < sides; ++k) {
        const double a = 2 * pi * k / sides;
        s.vertices.push_back({corner * std::cos(a), corner * std::sin(a), -height / 2});
        s.vertices.push_back({corner * std::cos(a), corner * std::sin(a), height / 2});
    }
    const int bottom = static_cast<int>(s.vertices.size());
    s.vertices.push_back({0, 0, -height / 2});
    s.vertices.push_back({0, 0, height / 2});
    for (int k = 0; k < sides; ++k) {
        const int a = 2 * k, b = 2 * ((k + 1) % sides);
        s.triangles.push_back({a, b, a + 1});
        s.triangles.push_back({b, b + 1, a + 1});
        s.triangles.push_back({bottom, b, a});
        s.triangles.push_back({bottom + 1, a + 1, b + 1});
    }
    s.from = "cylinder";
    return s;
}

namespace {

// The part's solid from its attributes, when they give one.
std::optional<PartShape> shape_from_dimensions(const Part& part) {
    const PartAttributes& a = part.attributes;
    const bool round = a.shape && (*a.shape == "cylindrical" || *a.shape == "disc_shaped");
    if (round && a.diameter && a.height && *a.diameter > 0 && *a.height > 0) return cylinder_shape(*a.diameter, *a.height);
    if (a.length && a.breadth && a.height && *a.length > 0 && *a.breadth > 0 && *a.height > 0)
        return box_shape({*a.length, *a.breadth, *a.height});
    if (a.diameter && a.height && *a.diameter > 0 && *a.height > 0) return cylinder_shape(*a.diameter, *a.height);
    return std::nullopt;
}

PartShape shape_from_mesh(const TriangleMesh& mesh) {
    const Box3 b = mesh.bounds();
    const std::array<double, 3> centre{(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2};
    PartShape s;
    s.vertices.reserve(mesh.vertices.size());
    for (const Vec3& v : mesh.vertices) s.vertices.push_back({v[0] - centre[0], v[1] - centre[1], v[2] - centre[2]});
    s.triangles = mesh.triangles;
    s.from = "mesh";
    return s;
}

}  // namespace

AssemblyShapes assembly_shapes(const Product& product, const CadAssembly* geometry) {
    AssemblyShapes out;
    out.mates = product.contact;
    const bool meshes = geometry && static_cast<int>(geometry->parts.size()) == product.size();
    const bool imported = product.provenance.is_object() && product.provenance.value("derived_by", "") == "asmplan import-cad";
    if (imported && !meshes)
        out.unshaped_reason =
            "the product was imported from a STEP file, whose meshes are not given here (its sizes are in each "
            "part's own axes): plan the STEP file itself to check its parts";
    out.laid_out = !product.parts.empty();
    for (const Part& p : product.parts) {
        out.names[p.id] = p.name;
        if (p.mounting.empty()) out.laid_out = false;
        else out.mounting[p.id] = p.mounting;
        std::optional<PartShape> shape;
        if (meshes) {
            const TriangleMesh& mesh = geometry->parts[static_cast<std::size_t>(p.id - 1)].mesh;
            if (!mesh.triangles.empty()) shape = shape_from_mesh(mesh);
        }
        if (!shape && !imported) shape = shape_from_dimensions(p);
        if (shape) out.parts.emplace(p.id, std::move(*shape));
        else out.unshaped.push_back(p.name);
    }
    return out;
}

}  // namespace asmplan
