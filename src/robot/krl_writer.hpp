#pragma once
#include "robot/program_writer.hpp"
namespace asmplan {
// KUKA Robot Language (KRL, KR C4 / KSS 8): one .src module with the routines as local
// subprograms.
class KrlWriter final : public ProgramWriter {
public:
    std::vector<ProgramFile> write(const MotionProgram& program, const Workcell& cell, const std::string& date) const override;
};

// The module name for a product: letters, digits and '_', starting with a letter, at most 24
// characters (a cut name ends in 4 hex digits of a hash of the whole name).
std::string krl_module_name(const std::string& product);
}  // namespace asmplan
