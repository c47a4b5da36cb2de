// SPDX-License-Identifier: Apache-2.0
// Overlaps in the assembled state, on the parts' meshes.
//
// Two parts overlap when, both shrunk by half the sweep's tolerance (cad/sweep_interference.hpp),
// their surfaces still cross (FCL's collision query, Pan et al. 2012) or one holds a point of
// the other (ray parity). The volume is measured by columns: along each of at most 64 x 64
// vertical lines across the two parts' common box, the intervals inside each part (the line's
// crossings with its triangles, paired in height order) are intersected and summed. The depth
// is the least shrink that parts them, by bisection.
//
// A fit is recognised as ISO 965's thread profile and a press fit are modelled: a cylinder of
// one part (not a hole) coaxial with a hole of the other, the shaft wider than the hole by at
// most a quarter of its radius (an M5 screw at its 4.13 mm minor diameter is 17 % wider), the
// two reaching over each other along the axis. It is a fit only if narrowing the shaft to the
// hole removes the overlap; then the pair is swept with the narrowed shaft, so the shaft slides
// along its axis and is held in the other directions as far as the two parts' other surfaces
// hold it. This departs from an exact boolean (BRepAlgoAPI_Common): the meshes are what the
// sweep decides on, and a boolean in the caller's process is what the STEP reader's child
// process keeps OpenCASCADE from.
#include "cad/overlaps.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include "cad/fcl_mesh.hpp"
#include "cad/sweep_interference.hpp"
#include "util/parallel.hpp"

namespace asmplan {

namespace {

Eigen::Vector3d vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

// Crossings of the ray from p along a direction no modelled face is parallel to, with every
// triangle (Moller and Trumbore 1997); odd: inside.
bool inside(const TriangleMesh& mesh, const Vec3& point) {
    const Eigen::Vector3d p = vec(point);
    const Eigen::Vector3d d = Eigen::Vector3d(0.5773, 0.3137, 0.7541).normalized();
    int crossings = 0;
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d a = vec(mesh.vertices[static_cast<std::size_t>(t[0])]);
        const Eigen::Vector3d e1 = vec(mesh.vertices[static_cast<std::size_t>(t[1])]) - a;
        const Eigen::Vector3d e2 = vec(mesh.vertices[static_cast<std::size_t>(t[2])]) - a;
        const Eigen::Vector3d h = d.cross(e2);
        const double det = e1.dot(h);
        if (std::abs(det) < 1e-14) continue;
        const Eigen::Vector3d s = p - a;
        const double u = s.dot(h) / det;
        if (u < 0 || u > 1) continue;
        const Eigen::Vector3d q = s.cross(e1);
        const double v = d.dot(q) / det;
        if (v < 0 || u + v > 1) continue;
        if (e2.dot(q) / det > 0) ++crossings;
    }
    return crossings % 2 == 1;
}

Box3 common_box(const TriangleMesh& a, const TriangleMesh& b) {
    const Box3 x = a.bounds(), y = b.bounds();
    Box3 out;
    for (int k = 0; k < 3; ++k) {
        out.min[k] = std::max(x.min[k], y.min[k]);
        out.max[k] = std::min(x.max[k], y.max[k]);
        if (out.min[k] > out.max[k]) return Box3{};
    }
    out.empty = false;
    return out;
}

bool surfaces_cross(const TriangleMesh& a, const TriangleMesh& b) {
    fcl::CollisionObjectd x(fcl_mesh(a)), y(fcl_mesh(b));
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&x, &y, request, result);
    return result.isCollision();
}

// Whether a and b, each shrunk by shrink / 2, overlap.
bool overlapping(const TriangleMesh& a, const TriangleMesh& b, double shrink) {
    const TriangleMesh x = shrink_mesh(a, shrink / 2), y = shrink_mesh(b, shrink / 2);
    if (common_box(x, y).empty || x.vertices.empty() || y.vertices.empty()) return false;
    return surfaces_cross(x, y) || inside(y, x.vertices.front()) || inside(x, y.vertices.front());
}

// The heights at which the vertical line through (x, y) crosses the mesh, sorted.
std::vector<double> column_crossings(const TriangleMesh& mesh, const std::vector<int>& candidates, double x, double y) {
    std::vector<double> out;
    for (int k : candidates) {
        const auto& t = mesh.triangles[static_cast<std::size_t>(k)];
        const Vec3 &a = mesh.vertices[static_cast<std::size_t>(t[0])], &b = mesh.vertices[static_cast<std::size_t>(t[1])],
                   &c = mesh.vertices[static_cast<std::size_t>(t[2])];
        const double det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
        if (std::abs(det) < 1e-14) continue;
        const double u = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / det;
        const double v = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / det;
        if (u < 0 || v < 0 || u + v > 1) continue;
        out.push_back(a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2]));
    }
    std::sort(out.begin(), out.end());
    return out;
}

double overlap_volume(const TriangleMesh& a, const TriangleMesh& b) {
    const Box3 box = common_box(a, b);
    if (box.empty) return 0;
    constexpr int columns = 64;
    const double dx = box.extent(0) / columns, dy = box.extent(1) / columns;
    if (!(dx > 0) || !(dy > 0)) return 0;
    // Each mesh's triangles by the columns their shadow covers.
    const auto bucket = [&](const TriangleMesh& mesh) {
        std::vector<std::vector<int>> cells(static_cast<std::size_t>(columns * columns));
        for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
            double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
            for (int corner : mesh.triangles[k]) {
                const Vec3& p = mesh.vertices[static_cast<std::size_t>(corner)];
                x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
            }
            const int i0 = std::max(0, static_cast<int>(std::floor((x0 - box.min[0]) / dx)));
            const int i1 = std::min(columns - 1, static_cast<int>(std::floor((x1 - box.min[0]) / dx)));
            const int j0 = std::max(0, static_cast<int>(std::floor((y0 - box.min[1]) / dy)));
            const int j1 = std::min(columns - 1, static_cast<int>(std::floor((y1 - box.min[1]) / dy)));
            for (int i = i0; i <= i1; ++i)
                for (int j = j0; j <= j1; ++j) cells[static_cast<std::size_t>(i * columns + j)].push_back(static_cast<int>(k));
        }
        return cells;
    };
    const auto cells_a = bucket(a), cells_b = bucket(b);
    double volume = 0;
    for (int i = 0; i < columns; ++i) {
        for (int j = 0; j < columns; ++j) {
            // Off the cell's centre by an irrational fraction: a line through a mesh's edges
            // would count a crossing twice.
            const double x = box.min[0] + (i + 0.5 + 0.0137) * dx, y = box.min[1] + (j + 0.5 - 0.0119) * dy;
            const auto za = column_crossings(a, cells_a[static_cast<std::size_t>(i * columns + j)], x, y);
            const auto zb = column_crossings(b, cells_b[static_cast<std::size_t>(i * columns + j)], x, y);
            for (std::size_t p = 0; p + 1 < za.size(); p += 2)
                for (std::size_t q = 0; q + 1 < zb.size(); q += 2)
                    volume += std::max(0.0, std::min(za[p + 1], zb[q + 1]) - std::max(za[p], zb[q])) * dx * dy;
        }
    }
    return volume;
}

// A's shaft cylinder and B's hole cylinder that could make the overlap a fit: coaxial, the
// shaft wider than the hole by at most a quarter of its radius, reaching over each other.
std::optional<std::pair<CylinderFace, CylinderFace>> fit_cylinders(const CadPart& a, const CadPart& b, double tolerance) {
    std::optional<std::pair<CylinderFace, CylinderFace>> best;
    double best_reach = 0;
    for (const CylinderFace& shaft : a.cylinders) {
        if (shaft.hole) continue;
        for (const CylinderFace& hole : b.cylinders) {
            if (!hole.hole) continue;
            const Eigen::Vector3d axis = vec(hole.axis);
            if (std::abs(vec(shaft.axis).dot(axis)) < 0.9999) continue;
            if (!(shaft.radius > hole.radius) || shaft.radius - hole.radius > 0.25 * shaft.radius + tolerance) continue;
            const Eigen::Vector3d offset = vec(shaft.origin) - vec(hole.origin);
            const double along = offset.dot(axis);
            if ((offset - along * axis).norm() > tolerance + 1e-3 * hole.radius) continue;
            const double reach = 0.5 * (shaft.length + hole.length) - std::abs(along);
            if (reach <= 0 || reach <= best_reach) continue;
            best = std::make_pair(shaft, hole);
            best_reach = reach;
        }
    }
    return best;
}

// The shaft narrowed to the hole over the shaft cylinder's length (and a tolerance past its
// ends): every vertex there between the two radii is moved onto the hole's radius, so the
// faces that meet the cylinder (a head's underside, a chamfer) follow it.
TriangleMesh narrowed(const TriangleMesh& mesh, const CylinderFace& shaft, double hole_radius, double tolerance) {
    TriangleMesh out = mesh;
    const Eigen::Vector3d axis = vec(shaft.axis).normalized(), origin = vec(shaft.origin);
    for (Vec3& v : out.vertices) {
        const Eigen::Vector3d r = vec(v) - origin;
        const double along = r.dot(axis);
        if (std::abs(along) > shaft.length / 2 + tolerance) continue;
        const Eigen::Vector3d radial = r - along * axis;
        const double rho = radial.norm();
        if (rho <= hole_radius || rho > shaft.radius + tolerance) continue;
        const Eigen::Vector3d moved = origin + along * axis + radial * (hole_radius / rho);
        v = {moved.x(), moved.y(), moved.z()};
    }
    return out;
}

// The least shrink (mm) that parts the two, or 0 when half the thinner part's least extent
// does not. Parted means no crossing and no point of one in the other, or what is left of the
// overlap is below a thousandth of its volume at the tolerance: a mesh shrunk far turns inside
// out at its concave edges, and real files' meshes have cracks, either of which keeps a trace.
double parting_depth(const TriangleMesh& a, const TriangleMesh& b, double from, double volume) {
    const Box3 x = a.bounds(), y = b.bounds();
    const double thinnest = std::min({x.extent(0), x.extent(1), x.extent(2), y.extent(0), y.extent(1), y.extent(2)});
    const auto apart = [&](double shrink) {
        if (!overlapping(a, b, shrink)) return true;
        return overlap_volume(shrink_mesh(a, shrink / 2), shrink_mesh(b, shrink / 2)) < 1e-3 * volume;
    };
    double lo = from, hi = std::max(from, thinnest / 2);
    if (!apart(hi)) return 0;
    const double precision = 1e-3 * (hi - lo);
    while (hi - lo > precision) {
        const double mid = (lo + hi) / 2;
        (apart(mid) ? hi : lo) = mid;
    }
    return hi;
}

bool threaded(const ShapeGuess& g) { return g.fastener == "bolt" || g.fastener == "screw" || g.fastener == "nut"; }

}  // namespace

std::vector<Overlap> find_overlaps(const CadAssembly& assembly, const std::vector<TriangleMesh>& meshes,
                                   const std::map<Direction, IntMatrix>& removal, const std::vector<ShapeGuess>& guesses,
                                   const OverlapOptions& options) {
    const std::size_t n = meshes.size();
    std::vector<std::pair<int, int>> candidates;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            bool everywhere = !removal.empty();
            for (const auto& [direction, m] : removal) everywhere = everywhere && m[i][j] == 1 && m[j][i] == 1;
            if (everywhere) candidates.push_back({static_cast<int>(i), static_cast<int>(j)});
        }
    }
    std::vector<std::optional<Overlap>> found(candidates.size());
    parallel_for(candidates.size(), options.threads, [&](std::size_t k) {
        if (options.stop && options.stop->load(std::memory_order_relaxed)) return;
        auto [i, j] = candidates[k];
        const TriangleMesh &a = meshes[static_cast<std::size_t>(i)], &b = meshes[static_cast<std::size_t>(j)];
        if (!overlapping(a, b, options.tolerance)) return;
        Overlap o;
        o.first = i;
        o.second = j;
        o.volume = overlap_volume(shrink_mesh(a, options.tolerance / 2), shrink_mesh(b, options.tolerance / 2));
        // A fit, the shaft in either part.
        for (int side = 0; side < 2; ++side) {
            const int inner = side == 0 ? i : j, outer = side == 0 ? j : i;
            const auto cylinders = fit_cylinders(assembly.parts[static_cast<std::size_t>(inner)],
                                                 assembly.parts[static_cast<std::size_t>(outer)], options.tolerance);
            if (!cylinders) continue;
            const auto& [shaft, hole] = *cylinders;
            if (overlapping(narrowed(meshes[static_cast<std::size_t>(inner)], shaft, hole.radius, options.tolerance),
                            meshes[static_cast<std::size_t>(outer)], options.tolerance))
                continue;
            o.first = inner;
            o.second = outer;
            o.kind = threaded(guesses[static_cast<std::size_t>(inner)]) || threaded(guesses[static_cast<std::size_t>(outer)])
                         ? OverlapKind::Thread
                         : OverlapKind::PressFit;
            o.axis = shaft.axis;
            o.axis_point = shaft.origin;
            o.shaft_radius = shaft.radius;
            o.hole_radius = hole.radius;
            o.shaft_length = shaft.length;
            o.depth = shaft.radius - hole.radius;
            found[k] = o;
            return;
        }
        o.depth = parting_depth(a, b, options.tolerance, o.volume);
        o.kind = o.depth > 0 && o.depth <= options.contact_depth ? OverlapKind::Contact : OverlapKind::Defect;
        found[k] = o;
    });
    std::vector<Overlap> out;
    for (const auto& o : found)
        if (o) out.push_back(*o);
    return out;
}

void resolve_overlaps(const std::vector<Overlap>& overlaps, const std::vector<TriangleMesh>& meshes,
                      const OverlapOptions& options, std::map<Direction, IntMatrix>& removal) {
    std::vector<std::map<Direction, IntMatrix>> pair_removal(overlaps.size());
    parallel_for(overlaps.size(), options.threads, [&](std::size_t k) {
        const Overlap& o = overlaps[k];
        if (o.kind == OverlapKind::Defect && o.depth == 0) return;
        std::vector<TriangleMesh> pair{meshes[static_cast<std::size_t>(o.first)], meshes[static_cast<std::size_t>(o.second)]};
        SweepOptions sweep;
        sweep.tolerance = options.tolerance;
        sweep.threads = 1;
        sweep.directions.clear();
        for (const auto& entry : removal) sweep.directions.push_back(entry.first);
        if (o.kind == OverlapKind::Thread || o.kind == OverlapKind::PressFit) {
            CylinderFace shaft;
            shaft.origin = o.axis_point;
            shaft.axis = o.axis;
            shaft.radius = o.shaft_radius;
            shaft.length = o.shaft_length;
            pair[0] = narrowed(pair[0], shaft, o.hole_radius, options.tolerance);
        } else {
            sweep.tolerance = options.tolerance + o.depth;
        }
        pair_removal[k] = removal_interference(pair, sweep);
    });
    for (std::size_t k = 0; k < overlaps.size(); ++k) {
        const auto first = static_cast<std::size_t>(overlaps[k].first), second = static_cast<std::size_t>(overlaps[k].second);
        for (auto& [direction, m] : removal) {
            const auto it = pair_removal[k].find(direction);
            m[first][second] = it == pair_removal[k].end() ? 0 : it->second[0][1];
            m[second][first] = it == pair_removal[k].end() ? 0 : it->second[1][0];
        }
    }
}

}  // namespace asmplan
