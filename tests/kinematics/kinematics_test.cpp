// SPDX-License-Identifier: Apache-2.0
// Kinematics of the bundled robots (data/robots/) against figures computed here by hand and by
// an independent implementation: UR's own DH table multiplied out, and the GP7's dimensions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/robot_json.hpp"
#include "kinematics/kinematics.hpp"
#include "util/errors.hpp"

namespace asmplan {
namespace {

constexpr double deg = M_PI / 180.0;

// Standard DH (Rz(theta) Tz(d) Tx(a) Rx(alpha)) with Universal Robots' published UR5e table,
// written out with plain matrices: nothing shared with the data file or KDL.
std::array<double, 3> ur5e_by_dh(const JointAngles& q) {
    const double d[6] = {162.5, 0, 0, 133.3, 99.7, 99.6};
    const double a[6] = {0, -425.0, -392.2, 0, 0, 0};
    const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
    double t[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    for (int i = 0; i < 6; ++i) {
        const double th = q[static_cast<std::size_t>(i)] * deg, ct = std::cos(th), st = std::sin(th);
        const double ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
        const double m[4][4] = {{ct, -st * ca, st * sa, a[i] * ct}, {st, ct * ca, -ct * sa, a[i] * st}, {0, sa, ca, d[i]}, {0, 0, 0, 1}};
        double r[4][4] = {};
        for (int x = 0; x < 4; ++x)
            for (int y = 0; y < 4; ++y)
                for (int k = 0; k < 4; ++k) r[x][y] += t[x][k] * m[k][y];
        std::copy(&r[0][0], &r[0][0] + 16, &t[0][0]);
    }
    return {t[0][3], t[1][3], t[2][3]};
}

TEST(Kinematics, Ur5eMatchesUniversalRobotsDhTable) {
    const RobotArm ur = bundled_robot("ur5e");
    const Frame3 zero = forward_kinematics(ur, {0, 0, 0, 0, 0, 0});
    // At zero the arm lies stretched along -x: x = a2 + a3, y = -(d4 + d6), z = d1 - d5.
    EXPECT_NEAR(zero.p[0], -817.2, 1e-9);
    EXPECT_NEAR(zero.p[1], -232.9, 1e-9);
    EXPECT_NEAR(zero.p[2], 62.8, 1e-9);
    ASSERT_EQ(ur.reference_poses.size(), 1u);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(zero.p[static_cast<std::size_t>(k)], ur.reference_poses[0].flange_xyz[static_cast<std::size_t>(k)], 1e-9);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> angle(-180, 180);
    for (int n = 0; n < 500; ++n) {
        JointAngles q{};
        for (double& v : q) v = angle(rng);
        const auto expected = ur5e_by_dh(q);
        const Frame3 f = forward_kinematics(ur, q);
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(f.p[static_cast<std::size_t>(k)], expected[static_cast<std::size_t>(k)], 1e-6) << n;
    }
}

TEST(Kinematics, Gp7MatchesItsPublishedDimensions) {
    const RobotArm gp7 = bundled_robot("motoman_gp7");
    // Zero: the forearm horizontal, the flange a1 + c3 + c4 = 40 + 440 + 80 mm out and
    // c2 + |a2| = 445 + 40 mm above the L axis, which lies in the base frame's x-y plane.
    const Frame3 zero = forward_kinematics(gp7, {0, 0, 0, 0, 0, 0});
    EXPECT_NEAR(zero.p[0], 560.0, 1e-9);
    EXPECT_NEAR(zero.p[1], 0.0, 1e-9);
    EXPECT_NEAR(zero.p[2], 485.0, 1e-9);
    // L at +90 deg (about +y) lays the upper arm forward: the U axis at x = 40 + 445, the
    // forearm's offsets (440 along, 40 across) turn to 40 forward and 440 down, the flange's
    // 80 mm points down: (40 + 445 + 40, 0, -440 - 80).
    const Frame3 bowed = forward_kinematics(gp7, {0, 90, 0, 0, 0, 0});
    EXPECT_NEAR(bowed.p[0], 525.0, 1e-9);
    EXPECT_NEAR(bowed.p[2], -520.0, 1e-9);
    // S turns the arm about z.
    const Frame3 turned = forward_kinematics(gp7, {90, 0, 0, 0, 0, 0});
    EXPECT_NEAR(turned.p[0], 0.0, 1e-9);
    EXPECT_NEAR(turned.p[1], 560.0, 1e-9);
}

TEST(Kinematics, Kr6R900MatchesItsPublishedDimensions) {
    const RobotArm kr6 = bundled_robot("kuka_kr6_r900_sixx");
    EXPECT_EQ(kr6.dialects, (std::vector<std::string>{"krl"}));
    // Zero (KUKA's axis zero): the upper arm and the forearm horizontal, A2 25 mm out and 400 mm
    // up, the flange 455 + 420 + 80 mm beyond it and 35 mm above, its z (KUKA's tool z) along x.
    const Frame3 zero = forward_kinematics(kr6, {0, 0, 0, 0, 0, 0});
    EXPECT_NEAR(zero.p[0], 980.0, 1e-9);
    EXPECT_NEAR(zero.p[1], 0.0, 1e-9);
    EXPECT_NEAR(zero.p[2], 435.0, 1e-9);
    EXPECT_NEAR(zero.r[2], 1.0, 1e-12);
    // HOME {0, -90, 90, 0, 0, 0}: the upper arm straight up, the forearm forward.
    const Frame3 home = forward_kinematics(kr6, {0, -90, 90, 0, 0, 0});
    EXPECT_NEAR(home.p[0], 525.0, 1e-9);
    EXPECT_NEAR(home.p[2], 890.0, 1e-9);
    // A1 turns clockwise seen from above (its axis is -z, as KUKA counts it): +90 goes to -y.
    const Frame3 turned = forward_kinematics(kr6, {90, 0, 0, 0, 0, 0});
    EXPECT_NEAR(turned.p[0], 0.0, 1e-9);
    EXPECT_NEAR(turned.p[1], -980.0, 1e-9);
    for (const ReferencePose& ref : kr6.reference_poses) {
        const Frame3 f = forward_kinematics(kr6, ref.joints_deg);
        for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(f.p[k], ref.flange_xyz[k], 1e-9) << ref.from;
    }
}

void round_trip(const RobotArm& robot, int count, double spread) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(0, 1), noise(-spread, spread);
    int found = 0;
    double worst_mm = 0, worst_deg = 0;
    for (int n = 0; n < count; ++n) {
        JointAngles q{}, seed{};
        for (int a = 0; a < robot_axes; ++a) {
            const RobotJoint& j = robot.joints[static_cast<std::size_t>(a)];
            const double lo = std::max(j.lower_deg, -180.0) + 1, hi = std::min(j.upper_deg, 180.0) - 1;
            q[static_cast<std::size_t>(a)] = lo + (hi - lo) * unit(rng);
            // Half the targets from a nearby previous position (as along a program), half cold.
            seed[static_cast<std::size_t>(a)] = n % 2 ? std::clamp(q[static_cast<std::size_t>(a)] + noise(rng), lo, hi) : 0.0;
        }
        const Frame3 target = forward_kinematics(robot, q);
        const IkSolution s = inverse_kinematics(robot, target, seed);
        if (!s.joints) continue;
        ++found;
        for (int a = 0; a < robot_axes; ++a) {
            const RobotJoint& j = robot.joints[static_cast<std::size_t>(a)];
            EXPECT_GE((*s.joints)[static_cast<std::size_t>(a)], j.lower_deg);
            EXPECT_LE((*s.joints)[static_cast<std::size_t>(a)], j.upper_deg);
        }
        const auto [mm, degrees] = frame_distance(forward_kinematics(robot, *s.joints), target);
        worst_mm = std::max(worst_mm, mm);
        worst_deg = std::max(worst_deg, degrees);
    }
    EXPECT_EQ(found, count) << robot.name << ": every pose here is reachable (made by forward kinematics)";
    EXPECT_LE(worst_mm, 0.01) << robot.name;
    EXPECT_LE(worst_deg, 0.01) << robot.name;
}

TEST(Kinematics, InverseOfForwardIsThePoseForEveryBundledRobot) {
    round_trip(bundled_robot("ur5e"), 2000, 30);
    round_trip(bundled_robot("motoman_gp7"), 2000, 30);
    round_trip(bundled_robot("kuka_kr6_r900_sixx"), 2000, 30);
}

TEST(Kinematics, ANearbySeedKeepsTheConfiguration) {
    const RobotArm gp7 = bundled_robot("motoman_gp7");
    const JointAngles q{20, 30, 10, 40, -50, 60};
    JointAngles near = q;
    for (double& v : near) v += 3;
    const IkSolution s = inverse_kinematics(gp7, forward_kinematics(gp7, q), near);
    ASSERT_TRUE(s.joints);
    for (int a = 0; a < robot_axes; ++a) EXPECT_NEAR((*s.joints)[static_cast<std::size_t>(a)], q[static_cast<std::size_t>(a)], 1e-4);
}

TEST(Kinematics, UnreachablePosesAndSingularitiesAreNamed) {
    const RobotArm gp7 = bundled_robot("motoman_gp7");
    const IkSolution far = inverse_kinematics(gp7, frame_from_xyzrpy({3000, 0, 400, 180, 0, 0}), {});
    EXPECT_FALSE(far.joints);
    EXPECT_NE(far.failure.find("unreachable"), std::string::npos) << far.failure;
    // B at 0 lines up the R and T axes: a wrist singularity.
    EXPECT_LT(manipulability(gp7, {0, 20, 10, 0, 0, 0}), 1e-9);
    EXPECT_GT(manipulability(gp7, {0, 20, 10, 0, 45, 0}), 1e-4);
}

TEST(Kinematics, ABadRobotFileNamesTheField) {
    const std::string text = R"({"joints": [], "flange": {"origin_xyz": [0, 0, 0]}})";
    try {
        parse_robot(text, "arm.json");
        FAIL();
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("arm.json: joints"), std::string::npos) << e.what();
    }
    EXPECT_THROW(bundled_robot("../etc"), UsageError);
}

}  // namespace
}  // namespace asmplan
