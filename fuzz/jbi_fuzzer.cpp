// SPDX-License-Identifier: Apache-2.0
// The INFORM job reader behind `program --check`.
#include "fuzz_input.hpp"
#include "robot/jbi_reader.hpp"

ASMPLAN_FUZZ_TARGET({ asmplan::read_jbi(text, "FUZZ.JBI"); })
