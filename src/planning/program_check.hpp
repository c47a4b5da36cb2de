// SPDX-License-Identifier: Apache-2.0
// Checking a robot program by its controller's rules (robot/*_reader.hpp): the dialect is the
// file's extension, and an INFORM job set can be checked against a cell's arm as well
// (robot/jbi_arm_check.hpp). The command line's `program --check` and Python's
// check_program() come through here.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace asmplan {

struct ProgramCheckRequest {
    std::string path;      ///< .JBI, .src or .dat (the pair), .script
    std::string workcell;  ///< an INFORM job set's cell: its arm must reach every position as written
};

struct CheckedProgramFile {
    std::string file;
    std::string summary;  ///< what the checker counted: positions, moves, calls
};

struct ProgramCheck {
    std::string dialect;
    std::vector<CheckedProgramFile> files;  ///< the arm check's line first when there is one
};

/// Throws ParseError naming the file, line and rule at the first violation, UsageError for a
/// file of no known dialect or a workcell given with a file that carries its own joints.
ProgramCheck check_program(const ProgramCheckRequest& request);
nlohmann::json to_json(const ProgramCheck& check);

}  // namespace asmplan
