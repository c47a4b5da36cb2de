// SPDX-License-Identifier: Apache-2.0
// The still picture of the report: its PNG decodes (zlib inflate, CRCs, the "Up" filter undone
// here) to the pixels drawn; a box covers the area its eight corners span when projected by this
// test's own pinhole camera; the nearer of two parts is the one seen, whatever the order they are
// drawn in; the face turned to the light is the brighter.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>

#include "report/still_image.hpp"
#include "report/png.hpp"

namespace asmplan {
namespace {

TriangleMesh box(Vec3 lo, Vec3 hi) {
    TriangleMesh m;
    for (int k = 0; k < 8; ++k) m.vertices.push_back({k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]});
    // Two triangles per face; winding does not matter to a two-sided picture.
    const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        m.triangles.push_back({f[0], f[1], f[2]});
        m.triangles.push_back({f[0], f[2], f[3]});
    }
    return m;
}

std::uint32_t be32(const std::string& s, std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

bool is_ground(const RgbImage& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return p[0] == 0xf4 && p[1] == 0xf5 && p[2] == 0xf7;
}

TEST(StillImage, ThePngDecodesToThePixelsDrawn) {
    RgbImage image(7, 5, 10, 20, 30);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) {
            image.at(x, y)[0] = static_cast<std::uint8_t>(x * 37 + y);
            image.at(x, y)[2] = static_cast<std::uint8_t>(255 - y * 50);
        }
    const std::string png = png_bytes(image);
    ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n"));
    std::string idat;
    std::size_t at = 8;
    std::vector<std::string> types;
    while (at < png.size()) {
        const std::uint32_t length = be32(png, at);
        const std::string type = png.substr(at + 4, 4), data = png.substr(at + 8, length);
        const std::string body = png.substr(at + 4, 4 + length);
        EXPECT_EQ(be32(png, at + 8 + length),
                  crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())))
            << type;
        if (type == "IHDR") {
            EXPECT_EQ(be32(data, 0), 7u);
            EXPECT_EQ(be32(data, 4), 5u);
            EXPECT_EQ(data[8], 8);  // bit depth
            EXPECT_EQ(data[9], 2);  // truecolour
        }
        if (type == "IDAT") idat += data;
        types.push_back(type);
        at += 12 + length;
    }
    EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
    std::string raw(5 * (7 * 3 + 1), '\0');
    uLongf size = static_cast<uLongf>(raw.size());
    ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(raw.data()), &size, reinterpret_cast<const Bytef*>(idat.data()),
                         static_cast<uLong>(idat.size())),
              Z_OK);
    ASSERT_EQ(size, raw.size());
    std::vector<std::uint8_t> previous(21, 0);
    for (int y = 0; y < 5; ++y) {
        const std::size_t line = static_cast<std::size_t>(y) * 22;
        ASSERT_EQ(raw[line], 2) << "filter Up";
        for (std::size_t k = 0; k < 21; ++k) {
            const auto value = static_cast<std::uint8_t>(static_cast<std::uint8_t>(raw[line + 1 + k]) + previous[k]);
            EXPECT_EQ(value, image.at(0, y)[k]) << "row " << y << " byte " << k;
            previous[k] = value;
        }
    }
    EXPECT_EQ(base64("Man"), "TWFu");
    EXPECT_EQ(base64("Ma"), "TWE=");
    EXPECT_EQ(base64("M"), "TQ==");
    EXPECT_THROW(png_bytes(RgbImage{}), std::invalid_argument);
}

// The silhouette of a convex box is the convex hull of its projected corners.
TEST(StillImage, ABoxCoversTheHullOfItsProjectedCorners) {
    const TriangleMesh mesh = box({-20, -10, -5}, {20, 10, 5});
    Box3 bounds;
    for (const Vec3& v : mesh.vertices) bounds.add(v);
    const Camera camera = turntable_camera(bounds);
    const int width = 400, height = 300;
    const RgbImage image = render_still({&mesh}, {{200, 40, 40}}, camera, width, height);
    long covered = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) covered += !is_ground(image, x, y);

    // This test's own camera: eye on the turntable (yaw -0.9, pitch 0.55, 2.6 x the largest
    // extent, 40 mm), looking at the origin, 35 degrees vertical field of view.
    const double d = 2.6 * 40, yaw = -0.9, pitch = 0.55;
    const double ex = d * std::cos(pitch) * std::cos(yaw), ey = d * std::cos(pitch) * std::sin(yaw), ez = d * std::sin(pitch);
    EXPECT_NEAR(camera.eye[0], ex, 1e-9);
    EXPECT_NEAR(camera.eye[2], ez, 1e-9);
    // Basis: forward to the origin, right = forward x z, up = right x forward.
    const double fn = std::sqrt(ex * ex + ey * ey + ez * ez);
    const double f[3] = {-ex / fn, -ey / fn, -ez / fn};
    double r[3] = {f[1], -f[0], 0};
    const double rn = std::hypot(r[0], r[1]);
    r[0] /= rn;
    r[1] /= rn;
    const double u[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
    const double focal = 150 / std::tan(17.5 * 3.14159265358979323846 / 180);
    std::vector<std::pair<double, double>> points;
    for (const Vec3& v : mesh.vertices) {
        const double p[3] = {v[0] - ex, v[1] - ey, v[2] - ez};
        const double z = p[0] * f[0] + p[1] * f[1] + p[2] * f[2];
        points.emplace_back(200 + focal * (p[0] * r[0] + p[1] * r[1] + p[2] * r[2]) / z,
                            150 - focal * (p[0] * u[0] + p[1] * u[1] + p[2] * u[2]) / z);
    }
    // Andrew's monotone chain, then the shoelace formula.
    std::sort(points.begin(), points.end());
    auto turn = [](auto o, auto a, auto b) {
        return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
    };
    std::vector<std::pair<double, double>> hull(2 * points.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        while (k >= 2 && turn(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
        hull[k++] = points[i];
    }
    for (std::size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && turn(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
        hull[k++] = points[i - 1];
    }
    hull.resize(k - 1);
    double area = 0;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const auto& a = hull[i];
        const auto& b = hull[(i + 1) % hull.size()];
        area += a.first * b.second - b.first * a.second;
    }
    area = std::abs(area) / 2;
    ASSERT_GT(area, 2000.0) << "the box fills a fair part of the picture";
    double perimeter = 0;
    for (std::size_t i = 0; i < hull.size(); ++i)
        perimeter +=
            std::hypot(hull[(i + 1) % hull.size()].first - hull[i].first, hull[(i + 1) % hull.size()].second - hull[i].second);
    // Pixels are counted by their centres: the error is at most about half a pixel along the outline.
    EXPECT_NEAR(static_cast<double>(covered), area, perimeter * 0.75);
}

TEST(StillImage, TheNearerPartIsSeenWhateverTheOrderTheyAreDrawnIn) {
    // Looking straight down -z at two plates, one above the other.
    const TriangleMesh lower = box({-10, -10, 0}, {10, 10, 1}), upper = box({-5, -5, 10}, {5, 5, 11});
    Camera camera;
    camera.eye = {0, 0, 100};
    camera.target = {0, 0, 0};
    camera.up = {0, 1, 0};
    const Rgb red{200, 0, 0}, blue{0, 0, 200};
    for (bool upper_first : {true, false}) {
        const RgbImage image = upper_first ? render_still({&upper, &lower}, {blue, red}, camera, 200, 200)
                                           : render_still({&lower, &upper}, {red, blue}, camera, 200, 200);
        const std::uint8_t* centre = image.at(100, 100);
        EXPECT_EQ(centre[0], 0) << "upper first: " << upper_first;
        EXPECT_GT(centre[2], 100);
        // Beside the upper plate the lower one shows, and outside both the ground.
        const std::uint8_t* side = image.at(100, 100 + 30);
        EXPECT_GT(side[0], 100);
        EXPECT_EQ(side[2], 0);
        EXPECT_TRUE(is_ground(image, 5, 5));
    }
}

TEST(StillImage, TheFaceTurnedToTheLightIsTheBrighter) {
    // The light comes from (1, -2, 3): seen from above, the top face (normal +z, cosine 3/sqrt(14))
    // is lit more than from below the bottom face (-z: ambient only).
    const TriangleMesh plate = box({-10, -10, 0}, {10, 10, 1});
    Camera above, below;
    above.eye = {0, 0, 100};
    above.up = below.up = {0, 1, 0};
    above.target = below.target = {0, 0, 0.5};
    below.eye = {0, 0, -100};
    const Rgb grey{200, 200, 200};
    const int top = render_still({&plate}, {grey}, above, 100, 100).at(50, 50)[0];
    const int bottom = render_still({&plate}, {grey}, below, 100, 100).at(50, 50)[0];
    EXPECT_EQ(top, std::lround(200 * std::min(1.0, 0.55 + 0.75 * 3 / std::sqrt(14.0))));
    EXPECT_EQ(bottom, std::lround(200 * 0.55));
}

TEST(StillImage, ABadSizeIsRefused) {
    const TriangleMesh plate = box({0, 0, 0}, {1, 1, 1});
    EXPECT_THROW(render_still({&plate}, {{1, 2, 3}}, Camera{}, 0, 10), std::invalid_argument);
    EXPECT_THROW(render_still({&plate}, {}, Camera{}, 10, 10), std::invalid_argument);
}

}  // namespace
}  // namespace asmplan
