// SPDX-License-Identifier: Apache-2.0
// A robot arm as data (data/robots/*.json): a serial chain of six revolute joints, each an
// origin (a fixed transform from the previous joint's frame, as a URDF writes it) and an axis,
// with its position limits, speed and acceleration; then the flange. Kinematics is computed
// from this alone (kinematics/kinematics.hpp), so a robot is added by writing a file.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace asmplan {

inline constexpr int robot_axes = 6;

struct RobotJoint {
    std::string name;
    std::array<double, 3> origin_xyz{0, 0, 0};  ///< mm
    std::array<double, 3> origin_rpy{0, 0, 0};  ///< degrees, fixed axes x, y, z (URDF's roll, pitch, yaw)
    std::array<double, 3> axis{0, 0, 1};        ///< unit
    double lower_deg = -180, upper_deg = 180;
    double max_speed_deg_s = 180;
    double max_accel_deg_s2 = 360;
};

struct ReferencePose {
    std::array<double, robot_axes> joints_deg{};
    std::array<double, 3> flange_xyz{0, 0, 0};  ///< mm
    std::string from;
};

/// A capsule fitted around one link's collision mesh (scripts/fit-link-capsules.py): the segment
/// from `from` to `to` in the link's frame, mm, swept by a sphere of `radius` mm. Link 0 is the
/// base (the base frame), link k the frame of joint k after its rotation.
struct LinkCapsule {
    int link = 0;
    std::array<double, 3> from{0, 0, 0};
    std::array<double, 3> to{0, 0, 0};
    double radius = 0;
};

struct RobotArm {
    std::string name;
    std::string controller;
    std::vector<std::string> dialects;
    std::array<RobotJoint, robot_axes> joints;
    std::array<double, 3> flange_xyz{0, 0, 0};
    std::array<double, 3> flange_rpy{0, 0, 0};
    std::vector<ReferencePose> reference_poses;
    /// The links' collision shapes (empty: the file gives none, and nothing is checked).
    std::vector<LinkCapsule> collision_capsules;
    /// Pairs of links (lower first) two or more apart that self-collision checks leave out, as
    /// the robot file lists them with its reason; adjacent links are never checked.
    std::vector<std::pair<int, int>> unchecked_pairs;
    nlohmann::json provenance = nlohmann::json::object();
    std::string source;
};

}  // namespace asmplan
