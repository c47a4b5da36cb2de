// SPDX-License-Identifier: Apache-2.0
// The shell relation matrix in the spelling of Song et al. 2014 Figure 4 (a table file, and cells).
#include "constraints/relation_matrix.hpp"
#include "fuzz_input.hpp"

ASMPLAN_FUZZ_TARGET({
    const asmplan::RelationMatrix matrix = asmplan::parse_relation_table(text, "fuzz.txt");
    asmplan::format_relation_table(matrix);
    asmplan::parse_relation_cell(text.substr(0, 64));
})
