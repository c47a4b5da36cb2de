// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "robot/program_writer.hpp"
namespace asmplan {
// KUKA Robot Language (KRL, KR C4 / KSS 8): a .src module with the routines as local
// subprograms, and its .dat with every point.
class KrlWriter final : public ProgramWriter {
public:
    std::vector<ProgramFile> write(const MotionProgram& program, const Workcell& cell, const std::string& date) const override;
};

// The module name for a product: letters, digits and '_', starting with a letter, at most 24
// characters (a cut name ends in 4 hex digits of a hash of the whole name).
std::string krl_module_name(const std::string& product);

// The INI fold as KUKA's module template (vorgabe.src) writes it, line for line.
inline constexpr const char* krl_ini_fold[] = {
    ";FOLD INI",
    "  ;FOLD BASISTECH INI",
    "    GLOBAL INTERRUPT DECL 3 WHEN $STOPMESS==TRUE DO IR_STOPM ( )",
    "    INTERRUPT ON 3",
    "    BAS (#INITMOV,0 )",
    "  ;ENDFOLD (BASISTECH INI)",
    "  ;FOLD USER INI",
    "    ;Make your modifications here",
    "  ;ENDFOLD (USER INI)",
    ";ENDFOLD (INI)",
};
}  // namespace asmplan
