// SPDX-License-Identifier: Apache-2.0
#include "robot/kuka_status_turn.hpp"

#include <cmath>

namespace asmplan {

namespace {

std::array<double, 3> minus(const std::array<double, 3>& a, const std::array<double, 3>& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

KukaStatusTurn kuka_status_turn(const RobotArm& arm, const JointAngles& q) {
    KukaStatusTurn st;
    const auto frames = joint_frames(arm, q);
    const auto& wrist = frames[4].p;
    // The A1 coordinate system: the first joint's frame turned with A1; its x is the frame's first column.
    const std::array<double, 3> x_a1{frames[0].r[0], frames[0].r[3], frames[0].r[6]};
    if (dot(minus(wrist, frames[0].p), x_a1) < 0) st.status |= 1;
    // The angle at A3 from the upper arm's line to the wrist point, about A3's axis: it grows with A3.
    const RobotJoint& a3 = arm.joints[2];
    const auto& r3 = frames[2].r;
    const std::array<double, 3> axis3{r3[0] * a3.axis[0] + r3[1] * a3.axis[1] + r3[2] * a3.axis[2],
                                      r3[3] * a3.axis[0] + r3[4] * a3.axis[1] + r3[5] * a3.axis[2],
                                      r3[6] * a3.axis[0] + r3[7] * a3.axis[1] + r3[8] * a3.axis[2]};
    const auto upper_arm = minus(frames[2].p, frames[1].p), forearm = minus(wrist, frames[2].p);
    if (std::atan2(dot(cross(upper_arm, forearm), axis3), dot(upper_arm, forearm)) >= 0) st.status |= 2;
    const double a5 = q[4];
    if ((a5 >= -180 && a5 < 0) || a5 >= 180) st.status |= 4;
    for (int k = 0; k < robot_axes; ++k)
        if (q[static_cast<std::size_t>(k)] < 0) st.turn |= 1 << k;
    return st;
}

}  // namespace asmplan
