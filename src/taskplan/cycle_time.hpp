// SPDX-License-Identifier: Apache-2.0
// Cycle-time estimate of a motion program on a workcell.
//
// Each move follows a trapezoidal speed profile: t = d/v + v/a when it reaches the speed v
// (d >= v^2/a), else t = 2 sqrt(d/a). Linear moves use the TCP distance at the programmed speed
// (capped by the robot's TCP limit); joint moves use the slowest axis of a simple kinematic
// model (base rotation, a two-link arm in the vertical plane, the wrist angles as the pose's
// rx, ry, rz) at VJ% of each axis limit. Calls and timers add the workcell's actuation, tool
// locking and fastening times; the positioner turns both axes at once at its speed.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "taskplan/motion.hpp"

namespace asmplan {

double trapezoid_time(double distance, double speed, double acceleration);

// One speed and acceleration for a joint move at `vj_percent` (deg/s, deg/s^2): the lowest of
// the axes', of the arm when the cell has one. What a controller that takes one pair per move
// (URScript's movej a=, v=) is sent; with the equal limits of the bundled UR5e it gives the
// same time as the per-axis model below.
struct JointMoveLimits {
    double speed_deg_s = 0, accel_deg_s2 = 0;
};
JointMoveLimits joint_move_limits(const Workcell& cell, double vj_percent);

// The time the positioner takes to turn by `angle` degrees at `speed_percent` of its speed: it
// reaches its speed in a quarter of a second.
double positioner_turn_s(const Workcell& cell, double angle, double speed_percent);

// The joint angles (degrees) of the simple kinematic model at a pose.
std::array<double, 6> joint_angles(const RobotModel& robot, const Pose& p);

struct CycleTime {
    double total = 0;
    std::vector<double> per_motion;           // aligned with MotionProgram::motions
    std::map<int, double> per_step;           // step -> seconds (0: set-up)
    std::map<std::string, double> per_kind;   // motion, gripper, fixture, tool change, fastening, reorientation
    std::vector<int> dominant_steps;          // the steps, longest first
};

// What a motion's time counts as in CycleTime::per_kind: its task type's category (motion.hpp).
std::string motion_category(const Motion& m);

CycleTime estimate_cycle_time(const MotionProgram& program, const Workcell& cell);
nlohmann::json cycle_time_to_json(const CycleTime& c);
std::string cycle_time_report(const CycleTime& c, std::size_t top = 3);

}  // namespace asmplan
