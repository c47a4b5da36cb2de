// SPDX-License-Identifier: Apache-2.0
// The robot's links as capsules in the base frame at given joint angles (the robot file's
// "collision" capsules, model/robot_arm.hpp, carried by forward kinematics), and the robot's
// self-collisions among them: each pair of links two or more apart, except the pairs the file
// leaves out, whose capsules overlap. A capsule against a capsule is exact: the least distance of
// their segments (Ericson, Real-Time Collision Detection, 2005, section 5.1.9) below the sum of
// the radii. The cell and the parts are checked by the collision world (FCL), which takes these
// capsules as they are posed here.
#pragma once

#include <array>
#include <vector>

#include "kinematics/kinematics.hpp"

namespace asmplan {

struct PosedCapsule {
    int link = 0;
    std::array<double, 3> from{0, 0, 0};  // mm, base frame
    std::array<double, 3> to{0, 0, 0};
    double radius = 0;
};

// Every capsule of the robot file, posed at `joints`; empty when the file gives none.
std::vector<PosedCapsule> posed_link_capsules(const RobotArm& robot, const JointAngles& joints);

// The least distance between the segments pq and rs (mm).
double segment_distance(const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r,
                        const std::array<double, 3>& s);

struct SelfCollision {
    int link_a = 0, link_b = 0;  // link_a < link_b
    double depth_mm = 0;         // how far the capsules overlap (with the clearance asked for)
};

// The checked pairs of links whose capsules overlap at `joints`, or come closer than
// `clearance_mm`, deepest first; empty when none does (or the robot file gives no shapes).
std::vector<SelfCollision> self_collisions(const RobotArm& robot, const JointAngles& joints, double clearance_mm = 0);

}  // namespace asmplan
