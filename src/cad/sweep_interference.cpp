// SPDX-License-Identifier: Apache-2.0
// Swept-volume interference on triangle meshes, exact for the meshes.
//
// Part i translated along r sweeps through part j exactly when some line parallel to r meets
// j's surface ahead of i's surface. Both surfaces are unions of triangles, so it is enough to
// find one pair (A of i, B of j) whose projections on the plane across r overlap with positive
// area and where B's plane lies ahead of A's at some point of the overlap; both depths are
// affine over the (convex) overlap polygon, so its vertices decide. One pass over the pairs of
// one axis answers +r and -r at once: j ahead of i blocks i along +r, j behind i blocks it along
// -r (and j along the other sense).
//
// Touching is not colliding: both parts are first shrunk by half the tolerance, so coincident
// faces (a block on a plate, a bolt in a hole of its own diameter) end a tolerance apart and
// their projections no longer overlap, while any real obstruction keeps its order along r.
//
// The broad phase keeps, per pair and axis, only the triangles inside the overlap of the two
// parts' projected boxes, and buckets j's triangles on a grid; pairs run in parallel, each
// writing its own cells, so the result does not depend on the thread count.
#include "cad/sweep_interference.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "util/parallel.hpp"

namespace asmplan {

namespace {

Eigen::Vector3d vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

struct KeyHash {
    std::size_t operator()(const std::array<long long, 3>& k) const {
        std::size_t h = 1469598103934665603ull;
        for (long long x : k) h = (h ^ static_cast<std::size_t>(x)) * 1099511628211ull;
        return h;
    }
};

}  // namespace

TriangleMesh shrink_mesh(const TriangleMesh& mesh, double offset) {
    TriangleMesh out = mesh;
    if (offset <= 0) return out;
    // Faces are meshed apart, so the nodes of a shared edge are repeated: weld them by position.
    std::unordered_map<std::array<long long, 3>, int, KeyHash> welded;
    std::vector<int> weld(mesh.vertices.size());
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
        const Vec3& p = mesh.vertices[k];
        const std::array<long long, 3> key{std::llround(p[0] * 1e6), std::llround(p[1] * 1e6), std::llround(p[2] * 1e6)};
        weld[k] = welded.emplace(key, static_cast<int>(welded.size())).first->second;
    }
    // Per welded vertex and face, the area-weighted normal of the face's triangles there.
    std::vector<std::vector<std::pair<int, Eigen::Vector3d>>> normals(welded.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3d a = vec(mesh.vertices[static_cast<std::size_t>(tri[0])]);
        const Eigen::Vector3d n = (vec(mesh.vertices[static_cast<std::size_t>(tri[1])]) - a)
                                      .cross(vec(mesh.vertices[static_cast<std::size_t>(tri[2])]) - a);
        for (int corner : tri) {
            auto& list = normals[static_cast<std::size_t>(weld[static_cast<std::size_t>(corner)])];
            const int face = mesh.triangle_face[t];
            auto it = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.first == face; });
            if (it == list.end()) list.push_back({face, n});
            else it->second += n;
        }
    }
    std::vector<Vec3> moved(welded.size());
    for (std::size_t w = 0; w < welded.size(); ++w) {
        // Least squares for the move v with n_k . v = -offset for every face normal n_k.
        Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        std::vector<Eigen::Vector3d> distinct;
        for (const auto& [face, n] : normals[w]) {
            if (n.norm() <= 0) continue;
            const Eigen::Vector3d u = n.normalized();
            if (std::any_of(distinct.begin(), distinct.end(), [&](const Eigen::Vector3d& d) { return d.dot(u) > 1 - 1e-6; })) continue;
            distinct.push_back(u);
            m += u * u.transpose();
            b -= offset * u;
        }
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        if (!distinct.empty()) {
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
            for (int k = 0; k < 3; ++k) {
                const double lambda = eigen.eigenvalues()(k);
                if (lambda < 1e-6 * eigen.eigenvalues()(2)) continue;
                const Eigen::Vector3d e = eigen.eigenvectors().col(k);
                v += e * (e.dot(b) / lambda);
            }
            // A sharp edge would move far; a shrunk part need only stay within its own volume.
            if (v.norm() > 3 * offset) v *= 3 * offset / v.norm();
        }
        moved[w] = {v.x(), v.y(), v.z()};
    }
    for (std::size_t k = 0; k < out.vertices.size(); ++k) {
        const Vec3& d = moved[static_cast<std::size_t>(weld[k])];
        for (int a = 0; a < 3; ++a) out.vertices[k][a] += d[a];
    }
    return out;
}

namespace {

struct Point2 {
    double u, v;
};

// A triangle seen along an axis: its projection (counter-clockwise), its plane as a depth
// function and its projected box.
struct Flat {
    Point2 p[3];
    double c0, cu, cv;  // depth = c0 + cu u + cv v
    double umin, umax, vmin, vmax;
    double depth(Point2 q) const { return c0 + cu * q.u + cv * q.v; }
};

struct Projection {
    std::vector<Flat> flats;
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
};

Projection project(const TriangleMesh& mesh, int axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    Projection out;
    for (const auto& tri : mesh.triangles) {
        const Vec3& p0 = mesh.vertices[static_cast<std::size_t>(tri[0])];
        const Vec3& p1 = mesh.vertices[static_cast<std::size_t>(tri[1])];
        const Vec3& p2 = mesh.vertices[static_cast<std::size_t>(tri[2])];
        Flat f;
        f.p[0] = {p0[a], p0[b]};
        f.p[1] = {p1[a], p1[b]};
        f.p[2] = {p2[a], p2[b]};
        const double area2 = (f.p[1].u - f.p[0].u) * (f.p[2].v - f.p[0].v) - (f.p[2].u - f.p[0].u) * (f.p[1].v - f.p[0].v);
        const double scale = std::max({std::abs(f.p[1].u - f.p[0].u), std::abs(f.p[2].u - f.p[0].u), std::abs(f.p[1].v - f.p[0].v),
                                       std::abs(f.p[2].v - f.p[0].v)});
        // A triangle parallel to the axis covers no area across it; its neighbours do.
        if (!(std::abs(area2) > 1e-9 * scale * scale) || scale == 0) continue;
        // Solve depth = c0 + cu u + cv v through the three corners.
        const double w0 = p0[axis], w1 = p1[axis], w2 = p2[axis];
        const double du1 = f.p[1].u - f.p[0].u, dv1 = f.p[1].v - f.p[0].v, du2 = f.p[2].u - f.p[0].u, dv2 = f.p[2].v - f.p[0].v;
        f.cu = ((w1 - w0) * dv2 - (w2 - w0) * dv1) / area2;
        f.cv = ((w2 - w0) * du1 - (w1 - w0) * du2) / area2;
        f.c0 = w0 - f.cu * f.p[0].u - f.cv * f.p[0].v;
        if (area2 < 0) std::swap(f.p[1], f.p[2]);
        f.umin = std::min({f.p[0].u, f.p[1].u, f.p[2].u});
        f.umax = std::max({f.p[0].u, f.p[1].u, f.p[2].u});
        f.vmin = std::min({f.p[0].v, f.p[1].v, f.p[2].v});
        f.vmax = std::max({f.p[0].v, f.p[1].v, f.p[2].v});
        out.umin = std::min(out.umin, f.umin);
        out.umax = std::max(out.umax, f.umax);
        out.vmin = std::min(out.vmin, f.vmin);
        out.vmax = std::max(out.vmax, f.vmax);
        out.flats.push_back(f);
    }
    return out;
}

// Clips polygon `poly` (in place) to the left side of the directed edge a->b.
int clip(Point2* poly, int count, Point2 a, Point2 b, Point2* scratch) {
    int out = 0;
    auto side = [&](Point2 p) { return (b.u - a.u) * (p.v - a.v) - (b.v - a.v) * (p.u - a.u); };
    for (int k = 0; k < count; ++k) {
        const Point2 cur = poly[k], next = poly[(k + 1) % count];
        const double sc = side(cur), sn = side(next);
        if (sc >= 0) scratch[out++] = cur;
        if ((sc >= 0) != (sn >= 0)) {
            const double t = sc / (sc - sn);
            scratch[out++] = {cur.u + t * (next.u - cur.u), cur.v + t * (next.v - cur.v)};
        }
    }
    std::copy(scratch, scratch + out, poly);
    return out;
}

// The sign pattern of depth_B - depth_A over the overlap of A and B: bit 0 when B is ahead
// somewhere, bit 1 when behind; 0 when the overlap has no area.
int compare(const Flat& a, const Flat& b, double min_area, double min_gap) {
    Point2 poly[12], scratch[12];
    int count = 3;
    std::copy(b.p, b.p + 3, poly);
    for (int e = 0; e < 3 && count > 0; ++e) count = clip(poly, count, a.p[e], a.p[(e + 1) % 3], scratch);
    if (count < 3) return 0;
    double area2 = 0;
    for (int k = 0; k < count; ++k) area2 += poly[k].u * poly[(k + 1) % count].v - poly[(k + 1) % count].u * poly[k].v;
    if (area2 < 2 * min_area) return 0;
    int bits = 0;
    for (int k = 0; k < count; ++k) {
        const double gap = b.depth(poly[k]) - a.depth(poly[k]);
        if (gap > min_gap) bits |= 1;
        if (gap < -min_gap) bits |= 2;
    }
    return bits;
}

// Bits 1 (j ahead of i along +axis) and 2 (j behind i) for one pair.
int compare_parts(const Projection& pi, const Projection& pj, double min_area, double min_gap) {
    const double u0 = std::max(pi.umin, pj.umin), u1 = std::min(pi.umax, pj.umax);
    const double v0 = std::max(pi.vmin, pj.vmin), v1 = std::min(pi.vmax, pj.vmax);
    if (!(u1 > u0) || !(v1 > v0)) return 0;
    auto inside = [&](const Flat& f) { return f.umax > u0 && f.umin < u1 && f.vmax > v0 && f.vmin < v1; };
    std::vector<const Flat*> ai, bj;
    for (const Flat& f : pi.flats) if (inside(f)) ai.push_back(&f);
    for (const Flat& f : pj.flats) if (inside(f)) bj.push_back(&f);
    if (ai.empty() || bj.empty()) return 0;
    const int cells = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(bj.size()))), 1, 256);
    const double cu = (u1 - u0) / cells, cv = (v1 - v0) / cells;
    auto cell_of = [&](double x, double lo, double step) { return std::clamp(static_cast<int>((x - lo) / step), 0, cells - 1); };
    std::vector<std::vector<int>> grid(static_cast<std::size_t>(cells * cells));
    for (std::size_t k = 0; k < bj.size(); ++k) {
        const Flat& f = *bj[k];
        for (int x = cell_of(f.umin, u0, cu); x <= cell_of(f.umax, u0, cu); ++x)
            for (int y = cell_of(f.vmin, v0, cv); y <= cell_of(f.vmax, v0, cv); ++y)
                grid[static_cast<std::size_t>(x * cells + y)].push_back(static_cast<int>(k));
    }
    std::vector<std::size_t> stamp(bj.size(), static_cast<std::size_t>(-1));
    int bits = 0;
    for (std::size_t k = 0; k < ai.size() && bits != 3; ++k) {
        const Flat& a = *ai[k];
        for (int x = cell_of(a.umin, u0, cu); x <= cell_of(a.umax, u0, cu) && bits != 3; ++x) {
            for (int y = cell_of(a.vmin, v0, cv); y <= cell_of(a.vmax, v0, cv) && bits != 3; ++y) {
                for (int index : grid[static_cast<std::size_t>(x * cells + y)]) {
                    if (stamp[static_cast<std::size_t>(index)] == k) continue;
                    stamp[static_cast<std::size_t>(index)] = k;
                    const Flat& b = *bj[static_cast<std::size_t>(index)];
                    if (b.umax <= a.umin || b.umin >= a.umax || b.vmax <= a.vmin || b.vmin >= a.vmax) continue;
                    bits |= compare(a, b, min_area, min_gap);
                    if (bits == 3) break;
                }
            }
        }
    }
    return bits;
}

}  // namespace

std::map<Direction, IntMatrix> removal_interference(const std::vector<TriangleMesh>& meshes, const SweepOptions& options) {
    const int n = static_cast<int>(meshes.size());
    std::vector<TriangleMesh> shrunk(meshes.size());
    for (std::size_t k = 0; k < meshes.size(); ++k) shrunk[k] = shrink_mesh(meshes[k], options.tolerance / 2);
    // Numerical noise, not geometry: an overlap thinner than a thousandth of the tolerance.
    const double min_gap = std::max(1e-9, options.tolerance * 1e-3);
    const double min_area = min_gap * min_gap;
    std::map<Direction, IntMatrix> out;
    for (Direction d : options.directions) out[d] = IntMatrix(static_cast<std::size_t>(n), std::vector<int>(static_cast<std::size_t>(n), 0));
    for (int axis = 0; axis < 3; ++axis) {
        if (options.stop && options.stop->load()) break;
        const Direction plus = all_directions[static_cast<std::size_t>(2 * axis)];
        const Direction minus = all_directions[static_cast<std::size_t>(2 * axis + 1)];
        const bool want_plus = out.count(plus) > 0, want_minus = out.count(minus) > 0;
        if (!want_plus && !want_minus) continue;
        std::vector<Projection> projections(meshes.size());
        for (std::size_t k = 0; k < meshes.size(); ++k) projections[k] = project(shrunk[k], axis);
        std::vector<std::pair<int, int>> pairs;
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) pairs.push_back({i, j});
        std::vector<int> bits(pairs.size(), 0);
        parallel_for(pairs.size(), options.threads, [&](std::size_t k) {
            if (options.stop && options.stop->load(std::memory_order_relaxed)) return;
            bits[k] = compare_parts(projections[static_cast<std::size_t>(pairs[k].first)],
                                    projections[static_cast<std::size_t>(pairs[k].second)], min_area, min_gap);
        });
        for (std::size_t k = 0; k < pairs.size(); ++k) {
            const auto i = static_cast<std::size_t>(pairs[k].first), j = static_cast<std::size_t>(pairs[k].second);
            const bool j_ahead = bits[k] & 1, j_behind = bits[k] & 2;
            if (want_plus) {
                out[plus][i][j] = j_ahead;
                out[plus][j][i] = j_behind;
            }
            if (want_minus) {
                out[minus][i][j] = j_behind;
                out[minus][j][i] = j_ahead;
            }
        }
    }
    return out;
}

}  // namespace asmplan
