// SPDX-License-Identifier: Apache-2.0
// The URScript reader behind `program --check FILE.script`.
#include "fuzz_input.hpp"
#include "robot/urscript_reader.hpp"

ASMPLAN_FUZZ_TARGET({ asmplan::read_urscript(text, "asmplan_fuzz.script"); })
