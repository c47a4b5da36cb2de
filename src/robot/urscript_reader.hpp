// SPDX-License-Identifier: Apache-2.0
// A reader of the URScript programs asmplan writes that validates them as strictly as the INFORM
// and KRL checkers do theirs: used by the tests and by `asmplan program --check FILE.script`.
//
// Checked: LF line ends; printable ASCII; a first comment line; `def NAME():` with NAME the
// file's name (a letter or '_', then letters, digits, '_'); local functions defined before the
// moves, each `def f():` ... `end` at two spaces with its body at four; every line one of the
// statements asmplan writes (movej to six joint angles or to a pose, movel to a pose,
// set_standard_digital_out, sleep, set_tcp, set_target_payload or set_payload,
// write_output_float_register, a call of a defined function, a comment) with its values in
// range: joint angles within +-2 pi rad (the e-Series' +-360 deg), joint speed within (0, pi]
// rad/s and acceleration within (0, 40] rad/s^2, TCP speed within (0, 3] m/s and acceleration
// within (0, 15] m/s^2, digital outputs 0-7 with True or False, output float registers 0-23,
// sleep within (0, 3600] s, TCP offsets within 1 m and rotation vectors within pi, payloads of
// 0-35 kg; the program's END and its one call at the end.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace asmplan {

struct UrScriptProgram {
    std::string name;
    int movej = 0, movel = 0;
    int joint_targets = 0;             // movej to joint angles (not poses)
    std::vector<std::string> functions;  // local defs, in order
    std::set<int> outputs;             // standard digital outputs switched
    int tcp_sets = 0, payload_sets = 0;
};

// Throws ValidationError "SOURCE:LINE: problem" at the first problem found.
UrScriptProgram read_urscript(const std::string& text, const std::string& source);
UrScriptProgram read_urscript_file(const std::string& path);

}  // namespace asmplan
