// SPDX-License-Identifier: Apache-2.0
// The workcell reader.
#include "fuzz_input.hpp"
#include "io/workcell_json.hpp"

ASMPLAN_FUZZ_TARGET({ asmplan::parse_workcell(text, "fuzz.json"); })
