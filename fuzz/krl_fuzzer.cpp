// SPDX-License-Identifier: Apache-2.0
// The KRL reader behind `program --check FILE.src`: a module and its data list, read as a pair.
// The input is the .src, a NUL byte, then the .dat (no NUL: an empty data list).
#include "fuzz_input.hpp"
#include "robot/krl_reader.hpp"

ASMPLAN_FUZZ_TARGET({
    const std::size_t split = text.find('\0');
    const std::string src = text.substr(0, split), dat = split == std::string::npos ? std::string() : text.substr(split + 1);
    asmplan::read_krl(src, "FUZZ.src", dat, "FUZZ.dat");
})
