// SPDX-License-Identifier: Apache-2.0
// Status and Turn of a KUKA Cartesian position (E6POS S and T): which of the arm's
// inverse-kinematics solutions the position means, computed from the joint angles asmplan
// solved, so the controller moves to the configuration the program was planned and timed with.
//
// Follows KUKA System Software 8 ("Operating and Programming Instructions for System
// Integrators", Status and Turn):
//  S bit 0  0 when the wrist root point (where A4, A5 and A6 meet) lies at x >= 0 of the A1
//           coordinate system (the robot root turned with A1), 1 in the overhead area behind;
//  S bit 1  1 when A3 is at or past the angle where the forearm is in line with the upper arm
//           (0 degrees for arms whose A3 and A4 meet; for an offset between them it moves by
//           that offset), 0 below it;
//  S bit 2  1 when A5 is in [-180, 0) or at or above 180, 0 otherwise;
//  T bit n  1 when axis A(n+1) is below 0 degrees.
// The angle of bit 1 is not a table value here: it is measured on the arm's own geometry (the
// signed angle at A3 between the upper arm, A2 to A3, and the line from A3 to the wrist point),
// so an arm added as a robot file gets it from its joint origins.
#pragma once

#include "kinematics/kinematics.hpp"

namespace asmplan {

struct KukaStatusTurn {
    int status = 0;  // bits 0-2
    int turn = 0;    // bits 0-5
    bool operator==(const KukaStatusTurn&) const = default;
};

// For a six-axis arm whose axes are A1 to A6 in KUKA's own directions (data/robots/, as the
// controller counts them).
KukaStatusTurn kuka_status_turn(const RobotArm& arm, const JointAngles& joints);

}  // namespace asmplan
