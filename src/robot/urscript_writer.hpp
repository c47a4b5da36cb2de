#pragma once
#include "robot/program_writer.hpp"
namespace asmplan {
// Universal Robots URScript: one .script file with the routines as local functions.
class UrScriptWriter final : public ProgramWriter {
public:
    std::vector<ProgramFile> write(const MotionProgram& program, const Workcell& cell, const std::string& date) const override;
};
}  // namespace asmplan
