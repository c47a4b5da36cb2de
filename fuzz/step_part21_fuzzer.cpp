// SPDX-License-Identifier: Apache-2.0
// The STEP bounds scanner (cad/step_part21.hpp), which sees every STEP file before OpenCASCADE.
#include "fuzz_input.hpp"
#include "cad/step_part21.hpp"

ASMPLAN_FUZZ_TARGET({ asmplan::scan_step_part21(text, "fuzz.stp"); })
