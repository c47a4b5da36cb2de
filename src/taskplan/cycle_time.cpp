// SPDX-License-Identifier: Apache-2.0
#include "taskplan/cycle_time.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "util/text_table.hpp"

namespace asmplan {

double trapezoid_time(double d, double v, double a) {
    d = std::fabs(d);
    if (d == 0) return 0;
    if (d >= v * v / a) return d / v + v / a;
    return 2 * std::sqrt(d / a);
}

JointMoveLimits joint_move_limits(const Workcell& cell, double vj_percent) {
    JointMoveLimits out{1e300, 1e300};
    for (std::size_t k = 0; k < 6; ++k) {
        const double v = cell.arm ? cell.arm->joints[k].max_speed_deg_s : cell.robot.joint_speed_deg_s[k];
        const double a = cell.arm ? cell.arm->joints[k].max_accel_deg_s2 : cell.robot.joint_accel_deg_s2[k];
        out.speed_deg_s = std::min(out.speed_deg_s, v * vj_percent / 100);
        out.accel_deg_s2 = std::min(out.accel_deg_s2, a);
    }
    return out;
}

double positioner_turn_s(const Workcell& cell, double angle, double speed_percent) {
    const double v = cell.positioner_speed_deg_s * speed_percent / 100;
    return trapezoid_time(angle, v, 4 * v);
}

std::array<double, 6> joint_angles(const RobotModel& robot, const Pose& p) {
    constexpr double deg = 180 / std::numbers::pi;
    const double l1 = robot.upper_arm_mm, l2 = robot.forearm_mm;
    const double r = std::hypot(p.x, p.y);
    const double h = p.z - robot.base_height_mm;
    // Points out of reach are clamped to the nearest reachable distance.
    const double reach = std::clamp(std::hypot(r, h), std::fabs(l1 - l2) + 1e-6, l1 + l2 - 1e-6);
    const double c3 = std::clamp((reach * reach - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0);
    const double q3 = std::acos(c3);
    const double q2 = std::atan2(h, r) + std::atan2(l2 * std::sin(q3), l1 + l2 * std::cos(q3));
    return {std::atan2(p.y, p.x) * deg, q2 * deg, q3 * deg, p.rx, p.ry, p.rz};
}

namespace {

// Into (-180, 180] in constant time: a loop of 360-degree steps never ends at 1e17, where
// subtracting 360 leaves the value unchanged.
double wrap(double a) {
    if (!std::isfinite(a)) return 0;
    a = std::remainder(a, 360.0);
    return a <= -180 ? a + 360 : a;
}

}  // namespace

std::string motion_category(const Motion& m) { return std::string(to_string(m.category)); }

CycleTime estimate_cycle_time(const MotionProgram& program, const Workcell& cell) {
    CycleTime c;
    Pose at = cell.safe_point;
    // With a real arm, where its joints are: the first target's angles stand for the start
    // (the first move leaves the safe point, whose angles the program does not keep).
    std::optional<JointAngles> at_joints;
    double tilt = 0, roll = 0;
    const RobotModel& robot = cell.robot;
    for (const Motion& m : program.motions) {
        double t = 0;
        switch (m.kind) {
            case Motion::Kind::Comment: break;
            case Motion::Kind::MoveLinear: {
                if (m.from) at = *m.from;
                const double d = std::sqrt((m.target.x - at.x) * (m.target.x - at.x) + (m.target.y - at.y) * (m.target.y - at.y) +
                                           (m.target.z - at.z) * (m.target.z - at.z));
                t = trapezoid_time(d, std::min(m.speed, robot.tcp_speed_mm_s), robot.tcp_accel_mm_s2);
                // With a real arm the joints must keep up along the line: a move whose joints
                // turn fast (near a singularity, or a wrist flip) is slowed to their limits.
                t = std::max(t, m.path_joint_s);
                at = m.target;
                break;
            }
            case Motion::Kind::MoveJoint: {
                if (cell.arm && m.joints && at_joints) {
                    // The real arm: every axis turns from the previous target's angles to this
                    // one's under its own speed (scaled by VJ) and acceleration; the slowest
                    // sets the time (a synchronised joint move).
                    for (std::size_t k = 0; k < 6; ++k) {
                        const RobotJoint& j = cell.arm->joints[k];
                        t = std::max(t, trapezoid_time((*m.joints)[k] - (*at_joints)[k], j.max_speed_deg_s * m.speed / 100,
                                                       j.max_accel_deg_s2));
                    }
                } else {
                    const auto from = joint_angles(robot, at), to = joint_angles(robot, m.target);
                    for (std::size_t k = 0; k < 6; ++k)
                        t = std::max(t, trapezoid_time(wrap(to[k] - from[k]), robot.joint_speed_deg_s[k] * m.speed / 100,
                                                       robot.joint_accel_deg_s2[k]));
                }
                at = m.target;
                break;
            }
            case Motion::Kind::Call:
                if (m.text == std::string(routine::open_gripper) || m.text == std::string(routine::close_gripper)) t = cell.gripper_s;
                else if (m.text == std::string(routine::open_fixture) || m.text == std::string(routine::close_fixture)) t = cell.fixture_s;
                else if (m.text == std::string(routine::pick_tool) || m.text == std::string(routine::release_tool)) t = cell.tool_lock_s;
                else if (m.text == std::string(routine::fasten)) t = cell.screw_s;
                else if (m.text == std::string(routine::rivet)) t = cell.rivet_s;
                break;
            case Motion::Kind::Timer: t = m.seconds; break;
            case Motion::Kind::Station: {
                t = positioner_turn_s(cell, std::max(std::fabs(m.tilt - tilt), std::fabs(m.roll - roll)), m.speed);
                tilt = m.tilt;
                roll = m.roll;
                break;
            }
        }
        if (m.joints) at_joints = m.joints;
        c.per_motion.push_back(t);
        c.per_step[m.step] += t;
        c.per_kind[motion_category(m)] += t;
        c.total += t;
    }
    for (const auto& [step, seconds] : c.per_step) c.dominant_steps.push_back(step);
    std::stable_sort(c.dominant_steps.begin(), c.dominant_steps.end(),
                     [&](int a, int b) { return c.per_step.at(a) > c.per_step.at(b); });
    return c;
}

nlohmann::json cycle_time_to_json(const CycleTime& c) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& [step, seconds] : c.per_step) steps.push_back({{"step", step}, {"seconds", seconds}});
    return {{"total_seconds", c.total}, {"per_step", steps}, {"per_kind", c.per_kind}, {"dominant_steps", c.dominant_steps}};
}

std::string cycle_time_report(const CycleTime& c, std::size_t top) {
    TextTable kinds({"time in", "seconds", "share"});
    for (const auto& [kind, seconds] : c.per_kind)
        kinds.add({kind, fmt::format("{:.2f}", seconds), fmt::format("{:.0f}%", c.total > 0 ? 100 * seconds / c.total : 0)});
    std::string out = fmt::format("cycle time: {:.2f} s\n\n", c.total) + kinds.render();
    out += "\nlongest steps:";
    for (std::size_t k = 0; k < std::min(top, c.dominant_steps.size()); ++k) {
        const int s = c.dominant_steps[k];
        out += fmt::format(" {} ({:.2f} s){}", s == 0 ? std::string("set-up") : "step " + std::to_string(s), c.per_step.at(s),
                           k + 1 < std::min(top, c.dominant_steps.size()) ? "," : "");
    }
    return out + "\n";
}

}  // namespace asmplan
