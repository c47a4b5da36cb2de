// SPDX-License-Identifier: Apache-2.0
// Robot model files (data/robots/*.json, docs/kinematics.md): read with every field checked.
#pragma once

#include <string>

#include "model/robot_arm.hpp"

namespace asmplan {

RobotArm parse_robot(const std::string& text, const std::string& source);
RobotArm read_robot_file(const std::string& path);

// A bundled robot by its file stem ("motoman_gp7", "ur5e"), from data/robots/.
RobotArm bundled_robot(const std::string& stem);

}  // namespace asmplan
