// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "robot/program_writer.hpp"
namespace asmplan {
// Universal Robots URScript: one .script file with the routines as local functions.
class UrScriptWriter final : public ProgramWriter {
public:
    std::vector<ProgramFile> write(const MotionProgram& program, const Workcell& cell, const std::string& date) const override;
};
// set_target_payload on PolyScope 5.10 and later (the cell's robot.controller_version; a cell
// that gives none has a current controller), set_payload before.
std::string payload_function(const Workcell& cell);
}  // namespace asmplan
