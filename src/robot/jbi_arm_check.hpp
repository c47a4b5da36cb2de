// SPDX-License-Identifier: Apache-2.0
// An INFORM job's robot positions checked against the arm of the cell it is written for: the
// joints the controller will take. A job does not name its arm, so `program --check FILE.JBI
// --workcell CELL` asks for the cell.
#pragma once

#include <string>

#include "model/workcell.hpp"
#include "robot/jbi_reader.hpp"

namespace asmplan {

// A pulse position: its angles (pulses over the cell's pulses per degree) within the arm's joint
// limits. A Cartesian position of a relative job in the robot's frame: with the centre point of
// the tool its ///TOOL n names (the cell's tool_changer.numbers, else its "*" tool; n = 0 is the
// flange), reachable by the arm in the manipulator type its ///RCONF names
// (robot/yaskawa_type.hpp). Throws ValidationError "SOURCE: C00012: ..." at the first that is not.
// Returns how many positions were checked.
int check_jbi_against_arm(const JbiJob& job, const Workcell& cell, const std::string& source);

}  // namespace asmplan
