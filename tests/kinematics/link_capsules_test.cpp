// SPDX-License-Identifier: Apache-2.0
// The links' capsules (kinematics/link_capsules.hpp): carried rigidly by forward kinematics,
// their distances against a brute-force sampling of the segments, the arms' own poses free of
// self-collision, a folded elbow of a robot whose overlap is computed by hand, and the robot
// file's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/robot_json.hpp"
#include "kinematics/link_capsules.hpp"
#include "util/errors.hpp"

namespace asmplan {
namespace {

using Vec = std::array<double, 3>;

const char* const bundled[] = {"motoman_gp7", "kuka_kr6_r900_sixx", "ur5e"};

double distance(const Vec& a, const Vec& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

// x in the frame f: f^-1 x.
Vec in_frame(const Frame3& f, const Vec& x) {
    const Vec d{x[0] - f.p[0], x[1] - f.p[1], x[2] - f.p[2]};
    return {f.r[0] * d[0] + f.r[3] * d[1] + f.r[6] * d[2], f.r[1] * d[0] + f.r[4] * d[1] + f.r[7] * d[2],
            f.r[2] * d[0] + f.r[5] * d[1] + f.r[8] * d[2]};
}

JointAngles random_joints(const RobotArm& robot, std::mt19937& rng) {
    JointAngles q{};
    for (std::size_t k = 0; k < q.size(); ++k)
        q[k] = std::uniform_real_distribution<double>(robot.joints[k].lower_deg, robot.joints[k].upper_deg)(rng);
    return q;
}

TEST(LinkCapsules, EveryBundledRobotGivesEachLinkAShape) {
    for (const char* name : bundled) {
        const RobotArm robot = bundled_robot(name);
        ASSERT_GE(robot.collision_capsules.size(), 7u) << name;
    }
}

// The hand's capsule (link 6) stays where it is in the flange's frame, whatever the joints, and
// every capsule keeps its length: forward kinematics (KDL's solver to the flange) against the
// posing through the joint frames.
TEST(LinkCapsules, TheyMoveRigidlyWithTheirLinks) {
    std::mt19937 rng(7);
    for (const char* name : bundled) {
        const RobotArm robot = bundled_robot(name);
        const JointAngles zero{};
        const std::vector<PosedCapsule> at_zero = posed_link_capsules(robot, zero);
        const Frame3 flange_zero = forward_kinematics(robot, zero);
        for (int trial = 0; trial < 50; ++trial) {
            const JointAngles q = random_joints(robot, rng);
            const std::vector<PosedCapsule> posed = posed_link_capsules(robot, q);
            const Frame3 flange = forward_kinematics(robot, q);
            ASSERT_EQ(posed.size(), at_zero.size());
            for (std::size_t k = 0; k < posed.size(); ++k) {
                EXPECT_NEAR(distance(posed[k].from, posed[k].to), distance(at_zero[k].from, at_zero[k].to), 1e-6) << name;
                if (posed[k].link != robot_axes) continue;
                const Vec a = in_frame(flange, posed[k].from), a0 = in_frame(flange_zero, at_zero[k].from);
                EXPECT_NEAR(distance(a, a0), 0.0, 1e-6) << name << " trial " << trial;
            }
        }
    }
}

// The closest distance of two segments against the least over 1,001 x 1,001 sampled points
// (which can only be larger, by at most half a sample step times the two lengths).
TEST(LinkCapsules, SegmentDistanceAgreesWithSampling) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coordinate(-100, 100);
    const auto random_point = [&] { return Vec{coordinate(rng), coordinate(rng), coordinate(rng)}; };
    for (int trial = 0; trial < 40; ++trial) {
        const Vec p = random_point(), q = random_point(), r = random_point(), s = random_point();
        double sampled = 1e18;
        constexpr int steps = 1000;
        for (int i = 0; i <= steps; ++i) {
            const double u = static_cast<double>(i) / steps;
            const Vec x{p[0] + (q[0] - p[0]) * u, p[1] + (q[1] - p[1]) * u, p[2] + (q[2] - p[2]) * u};
            for (int j = 0; j <= steps; ++j) {
                const double v = static_cast<double>(j) / steps;
                sampled = std::min(sampled,
                                   distance(x, {r[0] + (s[0] - r[0]) * v, r[1] + (s[1] - r[1]) * v, r[2] + (s[2] - r[2]) * v}));
            }
        }
        const double exact = segment_distance(p, q, r, s);
        const double step = (distance(p, q) + distance(r, s)) / steps;
        EXPECT_LE(exact, sampled + 1e-9);
        EXPECT_GE(exact, sampled - step) << "trial " << trial;
    }
    // Degenerate and parallel cases, by hand.
    EXPECT_DOUBLE_EQ(segment_distance({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}), 5.0);
    EXPECT_DOUBLE_EQ(segment_distance({0, 0, 0}, {10, 0, 0}, {5, 2, 0}, {5, 2, 0}), 2.0);
    EXPECT_DOUBLE_EQ(segment_distance({0, 0, 0}, {10, 0, 0}, {2, 3, 0}, {8, 3, 0}), 3.0);
    EXPECT_DOUBLE_EQ(segment_distance({0, 0, 0}, {10, 0, 0}, {12, 0, 0}, {20, 0, 0}), 2.0);
    EXPECT_DOUBLE_EQ(segment_distance({0, 0, 0}, {10, 0, 0}, {5, -5, 7}, {5, 5, 7}), 7.0);
}

// The zero angles and the published reference poses are poses the arms take: no checked pair
// of links may overlap there.
TEST(LinkCapsules, TheArmsOwnPosesAreFreeOfSelfCollision) {
    for (const char* name : bundled) {
        const RobotArm robot = bundled_robot(name);
        EXPECT_TRUE(self_collisions(robot, JointAngles{}).empty()) << name;
        for (const ReferencePose& pose : robot.reference_poses) {
            const auto found = self_collisions(robot, pose.joints_deg);
            EXPECT_TRUE(found.empty()) << name << ": links " << (found.empty() ? 0 : found[0].link_a) << " and "
                                       << (found.empty() ? 0 : found[0].link_b);
        }
    }
}

std::string with_collision(const std::string& collision) {
    return R"({"format": "asmplan-robot", "version": 1, "name": "r",
      "joints": [
        {"origin_xyz": [0, 0, 0], "axis": [0, 0, 1], "limits_deg": [-170, 170], "max_speed_deg_s": 100, "max_accel_deg_s2": 300},
        {"origin_xyz": [0, 0, 300], "axis": [0, 1, 0], "limits_deg": [-90, 90], "max_speed_deg_s": 100, "max_accel_deg_s2": 300},
        {"origin_xyz": [0, 0, 300], "axis": [0, 1, 0], "limits_deg": [-90, 90], "max_speed_deg_s": 100, "max_accel_deg_s2": 300},
        {"origin_xyz": [300, 0, 0], "axis": [1, 0, 0], "limits_deg": [-170, 170], "max_speed_deg_s": 100, "max_accel_deg_s2": 300},
        {"origin_xyz": [0, 0, 0], "axis": [0, 1, 0], "limits_deg": [-120, 120], "max_speed_deg_s": 100, "max_accel_deg_s2": 300},
        {"origin_xyz": [0, 0, 0], "axis": [1, 0, 0], "limits_deg": [-350, 350], "max_speed_deg_s": 100, "max_accel_deg_s2": 300}],
      "flange": {"origin_xyz": [80, 0, 0]}, "collision": )" +
           collision + "}";
}

std::string capsules(int links, const std::string& radius = "20") {
    std::string out;
    for (int k = 0; k < links; ++k)
        out += (k ? ", " : "") + std::string(R"({"link": )") + std::to_string(k) +
               R"(, "from": [0, 0, 0], "to": [0, 0, 10], "radius": )" + radius + "}";
    return "[" + out + "]";
}

// The test robot of with_collision: a column (link 1, z from 0 to 250), an upper arm standing
// 300 mm above it (link 2, 300 long, up), a forearm out along x (link 3, 300 long), the wrist a
// sphere of 20 mm at its end (link 4), links 5 and 6 small spheres 100 and 200 mm beside it
// (out of everyone's way). Folding the elbow (joint 3) down by 90 degrees brings the
// wrist onto the upper arm's foot: the two overlap by their radii, 40 mm; at 45 degrees the
// wrist is 300 cos 45 = 212 mm from the upper arm. Computed by hand from the file below.
std::string test_capsules(const std::string& unchecked) {
    return R"({"capsules": [
        {"link": 0, "from": [0, 0, -100], "to": [0, 0, -100], "radius": 20},
        {"link": 1, "from": [0, 0, 0], "to": [0, 0, 250], "radius": 20},
        {"link": 2, "from": [0, 0, 0], "to": [0, 0, 300], "radius": 20},
        {"link": 3, "from": [0, 0, 0], "to": [300, 0, 0], "radius": 20},
        {"link": 4, "from": [0, 0, 0], "to": [0, 0, 0], "radius": 20},
        {"link": 5, "from": [0, 100, 0], "to": [0, 100, 0], "radius": 5},
        {"link": 6, "from": [0, 200, 0], "to": [0, 200, 0], "radius": 5}],
      "unchecked_pairs": )" +
           unchecked + R"(, "provenance": "the test's own"})";
}

TEST(LinkCapsules, AFoldedElbowPutsTheWristOnTheUpperArm) {
    const RobotArm robot = parse_robot(with_collision(test_capsules("[]")), "r.json");
    EXPECT_TRUE(self_collisions(robot, {0, 0, 0, 0, 0, 0}).empty());
    EXPECT_TRUE(self_collisions(robot, {0, 0, 45, 0, 0, 0}).empty());
    const auto folded = self_collisions(robot, {0, 0, 90, 0, 0, 0});
    ASSERT_EQ(folded.size(), 1u);
    EXPECT_EQ(folded[0].link_a, 2);
    EXPECT_EQ(folded[0].link_b, 4);
    EXPECT_NEAR(folded[0].depth_mm, 40.0, 1e-6);
    // The column's top is 50 mm below the wrist's centre: 10 mm apart, not in contact.
    const RobotArm unchecked = parse_robot(with_collision(test_capsules("[[2, 4]]")), "r.json");
    EXPECT_TRUE(self_collisions(unchecked, {0, 0, 90, 0, 0, 0}).empty());
}

void expect_error(const std::string& collision, const std::string& field, const std::string& what) {
    try {
        parse_robot(with_collision(collision), "r.json");
        ADD_FAILURE() << "accepted: " << collision;
    } catch (const ValidationError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("r.json"), std::string::npos) << message;
        EXPECT_NE(message.find(field), std::string::npos) << message;
        EXPECT_NE(message.find(what), std::string::npos) << message;
    }
}

TEST(LinkCapsules, TheRobotFilesShapesAreChecked) {
    const RobotArm ok = parse_robot(
        with_collision(R"({"capsules": )" + capsules(7) + R"(, "unchecked_pairs": [[3, 1]], "provenance": "by hand"})"),
        "r.json");
    ASSERT_EQ(ok.unchecked_pairs.size(), 1u);
    EXPECT_EQ(ok.unchecked_pairs[0], (std::pair{1, 3}));
    expect_error(R"({"capsules": )" + capsules(6) + R"(, "provenance": "x"})", "collision.capsules", "link 6 has no capsule");
    expect_error(R"({"capsules": )" + capsules(7, "0") + R"(, "provenance": "x"})", "collision.capsules[0].radius", "");
    expect_error(R"({"capsules": )" + capsules(7) + "}", "collision.provenance", "missing");
    expect_error(R"({"capsules": )" + capsules(7) + R"(, "unchecked_pairs": [[2, 3]], "provenance": "x"})",
                 "collision.unchecked_pairs[0]", "adjacent");
    expect_error(R"({"capsules": )" + capsules(7) + R"(, "unchecked_pairs": [[1, 3], [3, 1]], "provenance": "x"})",
                 "collision.unchecked_pairs[1]", "twice");
    expect_error(R"({"capsules": )" + capsules(7) + R"(, "provenance": "x", "meshes": []})", "collision.meshes", "unknown field");
    expect_error(R"({"capsules": [{"link": 7, "from": [0, 0, 0], "to": [0, 0, 1], "radius": 5}], "provenance": "x"})",
                 "collision.capsules[0].link", "");
}

}  // namespace
}  // namespace asmplan
