// SPDX-License-Identifier: Apache-2.0
// The TSPLIB SOP reader (io/sop.hpp): both the header form and the bare matrix.
#include "fuzz_input.hpp"
#include "io/sop.hpp"

ASMPLAN_FUZZ_TARGET({ asmplan::parse_sop(text, "fuzz.sop"); })
