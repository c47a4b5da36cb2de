// SPDX-License-Identifier: Apache-2.0
// The precedence matrix CSV reader (the papers' precedence_matrix_12.csv form).
#include "fuzz_input.hpp"
#include "io/csv.hpp"

ASMPLAN_FUZZ_TARGET({ asmplan::parse_matrix_csv(text, "fuzz.csv"); })
