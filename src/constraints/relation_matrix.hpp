// SPDX-License-Identifier: Apache-2.0
// The assembly relation matrix of Song et al. 2014 section 3.1: r_ij = (a_ij, l_ij, n_ij).
//
// Cells are written as in the paper's Figure 4: the three numbers one after another, a minus
// sign standing in for the separating space ("0-2 0" is a = 0, l = -2, n = 0; "1 2-1" is
// a = 1, l = 2, n = -1). Spaces between the numbers are optional.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/product.hpp"

namespace asmplan {

// nullopt when `text` is not one cell with a in {0,1}, l in {-2,-1,1,2}, n in {-1,0,1}.
std::optional<RelationCell> parse_relation_cell(std::string_view text);
std::string format_relation_cell(const RelationCell& cell);

// Table 1 of Song et al. 2014: l for a part of style i (row) and a part of style j (column).
int subassembly_style_relation(bool row_radial, bool column_radial);

// The relation matrix built from the model: a from the shell's interference, l from each
// part's style (`radial[i]`), n from the component codes.
RelationMatrix build_relation_matrix(const ShellModel& shell, const std::vector<bool>& radial);

// The matrix in the paper's layout: a header of part ids, then one row per part.
std::string format_relation_table(const RelationMatrix& matrix);

// Reads that layout back (tab- or space-separated cells, each row led by its part id).
// Throws ParseError naming `source`, the row and the cell.
RelationMatrix parse_relation_table(const std::string& text, const std::string& source);

}  // namespace asmplan
