// SPDX-License-Identifier: Apache-2.0
// A reader of INFORM jobs that validates their structure: used by the tests and by
// `asmplan program --check FILE`.
//
// Checked: CR LF line ends; section order /JOB, //NAME, //POS, ///NPOS, [///TOOL, ///POSTYPE,
// ///RECTAN, ///RCONF, positions (runs headed by ///TOOL or ///RCONF), ///POSTYPE PULSE, ///PULSE,
// station positions], //INST, ///DATE, ///ATTR [, ////FRAME], ///GROUP1 [, ///GROUP2], NOP,
// instructions, END; ///RCONF of 24 fields of 0 or 1; Cartesian positions only in a relative
// job (RJ) with its frame (BASE, ROBOT, USER n), pulses only in a standard one; the job name (A-Z, 0-9,
// _, at most 8); NPOS counts against the positions present; position numbers from 00000
// without gaps; every referenced position defined; value ranges VJ 0.01-100.00,
// V 0.1-9999.9, PL 0-8, TIMER T 0.01-655.35; CALL JOB: names valid.
#pragma once

#include <array>
#include <set>
#include <string>
#include <vector>

namespace asmplan {

struct JbiInstruction {
    int line = 0;
    std::string text;
    std::string op;  // MOVJ, MOVL, CALL, TIMER, DOUT, ', NOP, END, ...
};

struct JbiJob {
    std::string name;
    int robot_positions = 0;    // C
    int station_positions = 0;  // EC
    bool station_group = false;  // ///GROUP2
    bool robot_pulse = false;    // robot positions in joint pulses (///POSTYPE PULSE)
    std::set<int> tools;         // the ///TOOL numbers of its positions
    // Per Cartesian robot position, the ///RCONF l..q it is taught under.
    std::vector<std::array<int, 6>> robot_types;
    // Per robot position: its six values (X, Y, Z mm, Rx, Ry, Rz deg; or S..T pulses) and the
    // ///TOOL number it is taught with.
    std::vector<std::array<double, 6>> robot_values;
    std::vector<int> robot_tool_numbers;
    bool relative = false;       // ///ATTR ... RJ
    std::string frame;           // ////FRAME of a relative job: BASE, ROBOT, USER n
    std::vector<JbiInstruction> instructions;  // NOP .. END
    std::vector<std::string> calls;            // CALL JOB: targets, in order

    // The instructions without comments, for structure checks.
    std::vector<std::string> operations() const;
};

// Throws ValidationError "SOURCE:LINE: problem" at the first problem found.
JbiJob read_jbi(const std::string& text, const std::string& source);
JbiJob read_jbi_file(const std::string& path);

// A job and every job it calls, read from the files beside it (NAME.JBI): each must exist and
// be valid, be named as its file, and be loaded once even when called from several jobs; a
// call cycle is refused. Throws ValidationError naming the file.
std::vector<JbiJob> read_jbi_job_set(const std::string& path);

}  // namespace asmplan
