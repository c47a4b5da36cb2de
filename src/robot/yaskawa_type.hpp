// SPDX-License-Identifier: Apache-2.0
// The manipulator type of a Yaskawa Motoman position (INFORM's ///RCONF): which of the arm's
// inverse-kinematics solutions a Cartesian position means, computed from the joint angles
// asmplan solved, so the controller takes the configuration the program was planned and timed
// with.
//
// Follows the NX100 operator's manual, 3.9 "Manipulator Types" (the same six types as the DX100
// offline-teaching manual's ///RCONF l,m,n,o,p,q,r1..r18 of 4.1, in YRC1000 and DX200 jobs):
//  l  0 flip, 1 no flip: flip when the R axis is within (-90, 90], (270, 360] or (-360, -270];
//  m  0 upper arm, 1 lower arm: the elbow (U axis) above or below the line from the L axis to
//     the wrist centre (B axis), in the arm's vertical plane;
//  n  0 front, 1 rear: the wrist centre ahead of or behind the S axis, along the arm's own x;
//  o, p, q  1 when |R|, |T|, |S| is 180 degrees or more.
// Departures: the manual defines front/rear by the TCP and gives upper/lower arm by a figure;
// the wrist centre is used for both, which the tool cannot move (a spherical wrist's centre is
// where the arm's configuration is decided).
#pragma once

#include <array>
#include <string>

#include "kinematics/kinematics.hpp"

namespace asmplan {

struct YaskawaType {
    int no_flip = 0, lower_arm = 0, rear = 0, r_over_180 = 0, t_over_180 = 0, s_over_180 = 0;
    bool operator==(const YaskawaType&) const = default;
    // l, m, n, o, p, q in ///RCONF's order (JbiJob::robot_types holds them so).
    std::array<int, 6> flags() const { return {no_flip, lower_arm, rear, r_over_180, t_over_180, s_over_180}; }
};

// The type of `joints` of a six-axis arm whose axes are S, L, U, R, B, T in that order.
YaskawaType yaskawa_type(const RobotArm& arm, const JointAngles& joints);

// "l,m,n,o,p,q,0,...": the 24 fields of ///RCONF as YRC1000 and DX200 write them.
std::string rconf_fields(const YaskawaType& type);
inline constexpr int rconf_field_count = 24;

}  // namespace asmplan
