// SPDX-License-Identifier: Apache-2.0
// Face fitting and shape guesses from a tessellated part.
//
// A cylinder is recognised from its mesh, not from its B-rep surface type: STEP writers often
// store cylinders as B-spline faces (every cylinder of AS1 is one). A face is a cylinder when
// its triangle normals are all perpendicular to one axis (the smallest eigenvector of the
// normals' scatter matrix) and its vertices lie at one distance from that axis.
#include "cad/shape_analysis.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

namespace asmplan {

namespace {

Eigen::Vector3d vec(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

struct FaceTriangles {
    std::vector<int> triangles;
};

}  // namespace

void analyse_faces(CadPart& part, double fit_tolerance) {
    const TriangleMesh& mesh = part.mesh;
    std::map<int, FaceTriangles> faces;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) faces[mesh.triangle_face[t]].triangles.push_back(static_cast<int>(t));
    part.cylinders.clear();
    part.planar_area = 0;
    std::vector<CylinderFace> found;
    for (const auto& [face, ft] : faces) {
        Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
        Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
        double area = 0;
        std::vector<int> nodes;
        for (int t : ft.triangles) {
            const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
            const Eigen::Vector3d a = vec(mesh.vertices[static_cast<std::size_t>(tri[0])]);
            const Eigen::Vector3d b = vec(mesh.vertices[static_cast<std::size_t>(tri[1])]);
            const Eigen::Vector3d c = vec(mesh.vertices[static_cast<std::size_t>(tri[2])]);
            const Eigen::Vector3d cross = (b - a).cross(c - a);
            const double twice = cross.norm();
            if (twice <= 0) continue;
            const Eigen::Vector3d n = cross / twice;
            scatter += 0.5 * twice * n * n.transpose();
            normal_sum += 0.5 * twice * n;
            area += 0.5 * twice;
            nodes.insert(nodes.end(), tri.begin(), tri.end());
        }
        if (area <= 0) continue;
        if (normal_sum.norm() > 0.9999 * area) {
            part.planar_area += area;
            continue;
        }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter / area);
        // Normals perpendicular to one axis: the smallest eigenvalue is ~0, and the face turns
        // far enough around it for the axis to be defined.
        if (eigen.eigenvalues()(0) > 1e-4 || eigen.eigenvalues()(1) < 0.01) continue;
        const Eigen::Vector3d axis = eigen.eigenvectors().col(0).normalized();
        Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
        std::sort(nodes.begin(), nodes.end());
        nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        // Circle fit in the plane across the axis (Kasa's algebraic fit).
        Eigen::MatrixXd rows(static_cast<Eigen::Index>(nodes.size()), 3);
        Eigen::VectorXd rhs(static_cast<Eigen::Index>(nodes.size()));
        double along_min = 1e300, along_max = -1e300;
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            const Eigen::Vector3d p = vec(mesh.vertices[static_cast<std::size_t>(nodes[k])]);
            const double x = p.dot(u), y = p.dot(v);
            rows.row(static_cast<Eigen::Index>(k)) << x, y, 1.0;
            rhs(static_cast<Eigen::Index>(k)) = x * x + y * y;
            along_min = std::min(along_min, p.dot(axis));
            along_max = std::max(along_max, p.dot(axis));
        }
        const Eigen::Vector3d sol = rows.colPivHouseholderQr().solve(rhs);
        const double cx = sol(0) / 2, cy = sol(1) / 2;
        const double radius = std::sqrt(std::max(0.0, sol(2) + cx * cx + cy * cy));
        double worst = 0;
        for (int node : nodes) {
            const Eigen::Vector3d p = vec(mesh.vertices[static_cast<std::size_t>(node)]);
            worst = std::max(worst, std::abs(std::hypot(p.dot(u) - cx, p.dot(v) - cy) - radius));
        }
        if (!(radius > 0) || worst > fit_tolerance + 1e-3 * radius) continue;
        // Outward normals point away from the axis on a shaft and towards it in a hole.
        const Eigen::Vector3d centre_line = cx * u + cy * v;
        double outward = 0;
        for (int t : ft.triangles) {
            const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
            const Eigen::Vector3d a = vec(mesh.vertices[static_cast<std::size_t>(tri[0])]);
            const Eigen::Vector3d n = (vec(mesh.vertices[static_cast<std::size_t>(tri[1])]) - a)
                                          .cross(vec(mesh.vertices[static_cast<std::size_t>(tri[2])]) - a);
            Eigen::Vector3d radial = a - centre_line;
            radial -= radial.dot(axis) * axis;
            outward += n.dot(radial);
        }
        CylinderFace c;
        c.axis = arr(axis);
        c.origin = arr(centre_line + 0.5 * (along_min + along_max) * axis);
        c.radius = radius;
        c.length = along_max - along_min;
        c.hole = outward < 0;
        c.area = area;
        found.push_back(c);
    }
    // A cylinder is often stored as two half faces: merge faces of one axis, radius and side.
    for (const CylinderFace& c : found) {
        bool merged = false;
        for (CylinderFace& m : part.cylinders) {
            const Eigen::Vector3d a = vec(m.axis), b = vec(c.axis);
            if (std::abs(a.dot(b)) < 0.9999 || m.hole != c.hole) continue;
            if (std::abs(m.radius - c.radius) > fit_tolerance + 1e-3 * m.radius) continue;
            Eigen::Vector3d offset = vec(c.origin) - vec(m.origin);
            const double along = offset.dot(a);
            if ((offset - along * a).norm() > fit_tolerance + 1e-3 * m.radius) continue;
            const double lo = std::min(-m.length / 2, along - c.length / 2), hi = std::max(m.length / 2, along + c.length / 2);
            if (hi - lo > m.length + c.length + fit_tolerance) continue;  // coaxial but apart: two faces
            m.origin = arr(vec(m.origin) + 0.5 * (lo + hi) * a);
            m.length = hi - lo;
            m.area += c.area;
            merged = true;
            break;
        }
        if (!merged) part.cylinders.push_back(c);
    }
}

std::vector<std::string> name_words(const std::string& name) {
    std::vector<std::string> words;
    std::string word;
    for (char ch : name) {
        if (std::isalpha(static_cast<unsigned char>(ch))) {
            word += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        } else if (!word.empty()) {
            words.push_back(word);
            word.clear();
        }
    }
    if (!word.empty()) words.push_back(word);
    return words;
}

namespace {

std::optional<std::string> fastener_from_name(const std::string& name) {
    static const std::map<std::string, std::string> words{
        {"bolt", "bolt"}, {"bolts", "bolt"}, {"screw", "screw"}, {"screws", "screw"}, {"nut", "nut"}, {"nuts", "nut"},
        {"washer", "washer"}, {"washers", "washer"}, {"rivet", "rivet"}, {"rivets", "rivet"}, {"pin", "pin"}, {"dowel", "pin"}};
    for (const std::string& w : name_words(name)) {
        if (auto it = words.find(w); it != words.end()) return it->second;
    }
    return std::nullopt;
}

// The part's extent along a unit axis and its widest extent across it, from the mesh.
std::pair<double, double> extents(const TriangleMesh& mesh, const Vec3& axis_in, const Vec3& through) {
    const Eigen::Vector3d axis = vec(axis_in), origin = vec(through);
    double lo = 1e300, hi = -1e300, across = 0;
    for (const Vec3& p : mesh.vertices) {
        const Eigen::Vector3d d = vec(p) - origin;
        const double along = d.dot(axis);
        lo = std::min(lo, along);
        hi = std::max(hi, along);
        across = std::max(across, (d - along * axis).norm());
    }
    return {hi - lo, across};
}

// The planar side faces parallel to the axis, grouped by normal: their count and the
// narrowest and widest across-flats distances (a hexagonal head has six sides, 3 opposite
// pairs; a square or rectangular nut four).
struct Flats {
    int sides = 0;
    double narrow = 0, wide = 0;
};

Flats flats_around(const TriangleMesh& mesh, const Vec3& axis_in) {
    const Eigen::Vector3d axis = vec(axis_in);
    std::map<int, std::pair<Eigen::Vector3d, double>> faces;  // weighted normal sum, area
    std::map<int, double> offset;                             // n . p of the face
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3d a = vec(mesh.vertices[static_cast<std::size_t>(tri[0])]);
        const Eigen::Vector3d n = (vec(mesh.vertices[static_cast<std::size_t>(tri[1])]) - a)
                                      .cross(vec(mesh.vertices[static_cast<std::size_t>(tri[2])]) - a);
        // Eigen leaves a default-constructed vector uninitialised.
        auto& f = faces.try_emplace(mesh.triangle_face[t], Eigen::Vector3d::Zero(), 0.0).first->second;
        f.first += n;
        f.second += n.norm();
        offset[mesh.triangle_face[t]] = a.dot(n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero());
    }
    std::vector<std::pair<Eigen::Vector3d, double>> sides;  // unit normal, n . p
    for (const auto& [face, f] : faces) {
        if (f.second <= 0 || f.first.norm() < 0.9999 * f.second) continue;  // not planar
        const Eigen::Vector3d n = f.first.normalized();
        if (std::abs(n.dot(axis)) > 1e-3) continue;
        sides.push_back({n, offset[face]});
    }
    Flats out;
    int pairs = 0;
    for (std::size_t i = 0; i < sides.size(); ++i) {
        for (std::size_t j = i + 1; j < sides.size(); ++j) {
            if (sides[i].first.dot(sides[j].first) > -0.9999) continue;
            const double across = sides[i].second + sides[j].second;
            out.narrow = pairs == 0 ? across : std::min(out.narrow, across);
            out.wide = std::max(out.wide, across);
            ++pairs;
        }
    }
    if (pairs * 2 == static_cast<int>(sides.size())) out.sides = static_cast<int>(sides.size());
    return out;
}

double round_to(double x, double step) { return std::round(x / step) * step; }

}  // namespace

ShapeGuess guess_shape(const CadPart& part) {
    ShapeGuess g;
    std::array<double, 3> size = part.local_size;
    std::sort(size.begin(), size.end(), std::greater<>());
    g.length = size[0];
    g.breadth = size[1];
    g.height = size[2];
    double cylinder_area = 0;
    int widest_shaft = -1, widest_hole = -1;
    for (std::size_t k = 0; k < part.cylinders.size(); ++k) {
        const CylinderFace& c = part.cylinders[k];
        cylinder_area += c.area;
        int& best = c.hole ? widest_hole : widest_shaft;
        if (best < 0 || c.area > part.cylinders[static_cast<std::size_t>(best)].area) best = static_cast<int>(k);
    }
    const double area = part.area > 0 ? part.area : 1.0;
    // The shape class, by the proportions and the kind of surface that dominates.
    if (widest_shaft >= 0 && cylinder_area > 0.4 * area) {
        const CylinderFace& c = part.cylinders[static_cast<std::size_t>(widest_shaft)];
        g.shape = c.length < 0.5 * 2 * c.radius ? "disc_shaped" : "cylindrical";
    } else if (g.height < 0.2 * g.breadth) {
        g.shape = "flat";
    } else if (part.planar_area > 0.9 * area) {
        g.shape = part.volume > 0.6 * size[0] * size[1] * size[2] ? "cuboidal" : "others";
    } else {
        g.shape = "others";
    }
    // Fasteners: by name, then by shape.
    const auto by_name = fastener_from_name(part.product_name + " " + part.name);
    std::optional<std::string> by_shape;
    if (widest_shaft >= 0) {
        const CylinderFace& shaft = part.cylinders[static_cast<std::size_t>(widest_shaft)];
        const auto [along, across] = extents(part.mesh, shaft.axis, shaft.origin);
        // A shank at least twice its diameter long under a head wider than it.
        if (along >= 4 * shaft.radius && across > 1.3 * shaft.radius && shaft.length < 0.95 * along) by_shape = "bolt";
    }
    if (!by_shape && widest_hole >= 0) {
        const CylinderFace& hole = part.cylinders[static_cast<std::size_t>(widest_hole)];
        const auto [along, across] = extents(part.mesh, hole.axis, hole.origin);
        // A through hole in a small ring: a nut, or a washer when thin.
        if (hole.length >= 0.95 * along && across < 4 * hole.radius + 1e-9 && across > 1.2 * hole.radius)
            by_shape = along < 0.25 * 2 * hole.radius ? "washer" : "nut";
    }
    if (by_name) {
        g.fastener = by_name;
        g.fastener_reason = by_shape == by_name ? "name and shape" : "name";
    } else if (by_shape) {
        g.fastener = by_shape;
        g.fastener_reason = "shape";
    }
    if (!g.fastener) return g;
    const bool female = *g.fastener == "nut" || *g.fastener == "washer";
    const int axis_cylinder = female ? (widest_hole >= 0 ? widest_hole : widest_shaft) : (widest_shaft >= 0 ? widest_shaft : widest_hole);
    if (axis_cylinder < 0) return g;
    g.main_cylinder = axis_cylinder;
    const CylinderFace& c = part.cylinders[static_cast<std::size_t>(axis_cylinder)];
    g.diameter = round_to(2 * c.radius, 0.01);
    const Flats flats = flats_around(part.mesh, c.axis);
    const double across = extents(part.mesh, c.axis, c.origin).second;
    if (flats.sides == 6 && flats.wide - flats.narrow < 0.02 * flats.wide) {
        g.head_type = "hexagonal";
        g.head_size = round_to(flats.narrow, 0.01);
    } else if (flats.sides == 4) {
        // Square, or a rectangular plate nut: a wrench takes it across its narrow flats.
        g.head_type = "square";
        g.head_size = round_to(flats.narrow, 0.01);
        g.head_size_2 = round_to(flats.wide, 0.01);
    } else {
        g.head_size = round_to(2 * across, 0.01);
    }
    return g;
}

}  // namespace asmplan
