// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "robot/program_writer.hpp"
namespace asmplan {
// Yaskawa Motoman INFORM jobs (.JBI): a main job and the sub-jobs it calls.
class InformWriter final : public ProgramWriter {
public:
    std::vector<ProgramFile> write(const MotionProgram& program, const Workcell& cell, const std::string& date) const override;
};
}  // namespace asmplan
