// SPDX-License-Identifier: Apache-2.0
// Tool centre points. Every target of a motion program is a pose of the centre point of the
// tool the robot holds there, in the robot's base frame: a rack slot is where the gripper's tip
// goes, not the flange. A controller reads a Cartesian target the same way, as the pose of its
// active tool (INFORM's ///TOOL n, KRL's $TOOL, URScript's set_tcp), so the program means on the
// controller what it means here. With an arm the joints are solved for the flange through the
// tool (target x tcp^-1): a longer tool moves the flange, never the tip. Changer slots are
// where the flange goes (the changer's plate is on the flange), whatever tool it holds.
#pragma once

#include <string>

#include "kinematics/kinematics.hpp"
#include "model/workcell.hpp"

namespace asmplan {

// The tool's centre point from the flange: the cell's tool_changer.tcp entry (or "*"), the flange
// itself for no tool (""). Throws ValidationError naming the field when a cell with an arm gives
// none: its joint targets would be solved for the wrong point. A cell without an arm (the simple
// timing model) takes the flange, as its programs always did.
Pose tool_centre_point(const Workcell& cell, const std::string& tool);

// The pose of the tool's centre point when the flange is at `flange` (flange x tcp).
Pose tool_pose(const Pose& flange, const Pose& tcp);
// The flange pose that puts the tool's centre point at `target` (target x tcp^-1).
Pose flange_pose(const Pose& target, const Pose& tcp);

// A pose as the kinematics' frame, and back.
Frame3 frame_of(const Pose& pose);
Pose pose_of(const Frame3& frame);

// a x b: frame b given in a's frame, in a's parent frame.
Frame3 compose(const Frame3& a, const Frame3& b);
Frame3 inverse(const Frame3& frame);

}  // namespace asmplan
