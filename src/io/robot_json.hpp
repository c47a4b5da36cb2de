// Robot model files (data/robots/*.json, docs/kinematics.md): read with every field checked.
#pragma once

#include <string>

#include "model/robot_model.hpp"

namespace asmplan {

RobotModel parse_robot(const std::string& text, const std::string& source);
RobotModel read_robot_file(const std::string& path);

// A bundled robot by its file stem ("motoman_gp7", "ur5e"), from data/robots/.
RobotModel bundled_robot(const std::string& stem);

}  // namespace asmplan
