// SPDX-License-Identifier: Apache-2.0
// Reading a 0/1 matrix from CSV, as the papers' Python code reads precedence_matrix_12.csv.
#pragma once

#include <string>

#include "model/product.hpp"

namespace asmplan {

// Rows of comma-separated integers; blank lines and lines starting with '#' are skipped.
// Throws ParseError naming the file, line and column of a bad cell.
IntMatrix parse_matrix_csv(const std::string& text, const std::string& source);
IntMatrix read_matrix_csv(const std::string& path);

}  // namespace asmplan
