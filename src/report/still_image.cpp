// SPDX-License-Identifier: Apache-2.0
#include "report/still_image.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace asmplan {

namespace {

constexpr double pi = 3.14159265358979323846;

Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& a) {
    const double n = std::sqrt(dot(a, a));
    return n > 0 ? Vec3{a[0] / n, a[1] / n, a[2] / n} : Vec3{0, 0, 0};
}

// The 3D view's lights: ambient 0.55 and a directional light of 0.75 from (1, -2, 3).
constexpr double ambient = 0.55, directional = 0.75;
const Vec3 towards_light = unit({1, -2, 3});
constexpr Rgb ground{0xf4, 0xf5, 0xf7};
constexpr Rgb seam{0x33, 0x33, 0x33};

struct Projected {
    double x, y, inverse_depth;
};

}  // namespace

Camera turntable_camera(const Box3& bounds, const TurntableView& view) {
    Vec3 centre{0, 0, 0};
    double size = 1;
    if (!bounds.empty) {
        for (int a = 0; a < 3; ++a)
            centre[static_cast<std::size_t>(a)] =
                (bounds.min[static_cast<std::size_t>(a)] + bounds.max[static_cast<std::size_t>(a)]) / 2;
        size = std::max({bounds.extent(0), bounds.extent(1), bounds.extent(2), 1.0});
    }
    const double d = size * view.distance_factor;
    Camera c;
    c.target = centre;
    c.eye = {centre[0] + d * std::cos(view.pitch) * std::cos(view.yaw), centre[1] + d * std::cos(view.pitch) * std::sin(view.yaw),
             centre[2] + d * std::sin(view.pitch)};
    c.up = {0, 0, 1};
    c.vertical_fov_degrees = view.vertical_fov_degrees;
    return c;
}

RgbImage render_still(const std::vector<const TriangleMesh*>& meshes, const std::vector<Rgb>& colours, const Camera& camera,
                      int width, int height) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("render_still: the picture needs a positive size");
    if (colours.empty()) throw std::invalid_argument("render_still: no colours");
    const Vec3 forward = unit(minus(camera.target, camera.eye));
    const Vec3 right = unit(cross(forward, camera.up));
    const Vec3 up = cross(right, forward);
    const double focal = (height / 2.0) / std::tan(camera.vertical_fov_degrees * pi / 360.0);  // pixels
    double nearest = std::numeric_limits<double>::infinity();
    for (const TriangleMesh* mesh : meshes)
        for (const Vec3& v : mesh->vertices) nearest = std::min(nearest, dot(minus(v, camera.eye), forward));
    // Whatever lies behind (or almost at) the eye cannot be drawn through a pinhole.
    const double near_plane = std::max(1e-9, std::isfinite(nearest) ? nearest * 1e-3 : 1e-9);

    RgbImage image(width, height, ground[0], ground[1], ground[2]);
    const std::size_t pixel_count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<double> depth(pixel_count, 0.0);  // 1/z; 0 is infinitely far
    std::vector<int> owner(pixel_count, -1);
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        const TriangleMesh& mesh = *meshes[k];
        const Rgb& base = colours[k % colours.size()];
        std::vector<Projected> projected(mesh.vertices.size());
        std::vector<bool> visible(mesh.vertices.size());
        for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
            const Vec3 p = minus(mesh.vertices[v], camera.eye);
            const double z = dot(p, forward);
            visible[v] = z > near_plane;
            if (!visible[v]) continue;
            projected[v] = {width / 2.0 + focal * dot(p, right) / z, height / 2.0 - focal * dot(p, up) / z, 1.0 / z};
        }
        for (const auto& t : mesh.triangles) {
            const auto a = static_cast<std::size_t>(t[0]), b = static_cast<std::size_t>(t[1]), c = static_cast<std::size_t>(t[2]);
            if (!visible[a] || !visible[b] || !visible[c]) continue;
            Vec3 normal = unit(cross(minus(mesh.vertices[b], mesh.vertices[a]), minus(mesh.vertices[c], mesh.vertices[a])));
            if (dot(normal, minus(camera.eye, mesh.vertices[a])) < 0) normal = {-normal[0], -normal[1], -normal[2]};
            const double light = std::min(1.0, ambient + directional * std::max(0.0, dot(normal, towards_light)));
            const Rgb shade{static_cast<std::uint8_t>(std::lround(base[0] * light)),
                            static_cast<std::uint8_t>(std::lround(base[1] * light)),
                            static_cast<std::uint8_t>(std::lround(base[2] * light))};
            const Projected &p0 = projected[a], &p1 = projected[b], &p2 = projected[c];
            const double area = (p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x);
            if (std::abs(area) < 1e-12) continue;
            if (!std::isfinite(area) || !std::isfinite(p0.inverse_depth + p1.inverse_depth + p2.inverse_depth)) continue;
            // Clamped to the picture as doubles first: a vertex near the eye projects far outside,
            // beyond what an int holds.
            auto clamp_to = [](double v, int high) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(high))); };
            const int x_lo = clamp_to(std::floor(std::min({p0.x, p1.x, p2.x})), width - 1);
            const int x_hi = clamp_to(std::ceil(std::max({p0.x, p1.x, p2.x})), width - 1);
            const int y_lo = clamp_to(std::floor(std::min({p0.y, p1.y, p2.y})), height - 1);
            const int y_hi = clamp_to(std::ceil(std::max({p0.y, p1.y, p2.y})), height - 1);
            for (int y = y_lo; y <= y_hi; ++y)
                for (int x = x_lo; x <= x_hi; ++x) {
                    const double px = x + 0.5, py = y + 0.5;
                    // Barycentric weights from the edge functions; a centre on an edge counts
                    // for both triangles, so no crack opens between them.
                    const double w0 = ((p1.x - px) * (p2.y - py) - (p1.y - py) * (p2.x - px)) / area;
                    const double w1 = ((p2.x - px) * (p0.y - py) - (p2.y - py) * (p0.x - px)) / area;
                    const double w2 = 1 - w0 - w1;
                    if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                    const double inverse_depth = w0 * p0.inverse_depth + w1 * p1.inverse_depth + w2 * p2.inverse_depth;
                    const std::size_t at =
                        static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
                    if (inverse_depth <= depth[at]) continue;
                    depth[at] = inverse_depth;
                    owner[at] = static_cast<int>(k);
                    std::uint8_t* out = image.at(x, y);
                    out[0] = shade[0];
                    out[1] = shade[1];
                    out[2] = shade[2];
                }
        }
    }
    // A seam where the nearest part changes between neighbours (a part against another or
    // against the ground), drawn on the pixel nearer the eye.
    std::vector<std::uint8_t> seams(pixel_count, 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
            for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
                if (x + dx >= width || y + dy >= height) continue;
                const std::size_t next =
                    at + static_cast<std::size_t>(dx) + static_cast<std::size_t>(dy) * static_cast<std::size_t>(width);
                if (owner[at] == owner[next]) continue;
                seams[depth[at] >= depth[next] ? at : next] = 1;
            }
        }
    for (std::size_t at = 0; at < pixel_count; ++at)
        if (seams[at]) std::copy(seam.begin(), seam.end(), image.pixels.begin() + static_cast<std::ptrdiff_t>(at * 3));
    return image;
}

}  // namespace asmplan
