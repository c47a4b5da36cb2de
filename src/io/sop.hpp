// SPDX-License-Identifier: Apache-2.0
// TSPLIB sequential ordering problem (SOP) files as products (docs/sop.md).
//
// The SOP (Escudero 1988; TSPLIB, Reinelt 1991) is the general form of sequencing under
// precedence with a cost between consecutive items: node 1 starts every path, node n ends it,
// entry (i, j) of the matrix is the cost of going from i to j, or -1 when j must come before i.
// A product read from it has one part per node ("node 1" ... "node n"), the precedence of the
// -1 entries plus "node 1 first, node n last", and the costs as its transition matrix, so that
// the product's travel over a sequence equals the TSPLIB path cost. Its objective is the travel
// alone (`sop_objective`), which `auto` picks for such a product.
#pragma once

#include <string>
#include <vector>

#include "model/product.hpp"

namespace asmplan {

// The value of the product's "format" provenance field that marks a product read from SOP.
inline constexpr const char* sop_format = "tsplib-sop";
// The objective that is the TSPLIB path cost.
inline constexpr const char* sop_objective = "weighted:direction=0,tool=0,transition=1";

// Reads both forms: the full TSPLIB file (NAME, TYPE: SOP, DIMENSION, EDGE_WEIGHT_TYPE:
// EXPLICIT, EDGE_WEIGHT_FORMAT: FULL_MATRIX, EDGE_WEIGHT_SECTION, whose first number repeats the
// dimension, EOF) and the bare matrix of n lines of n integers. Throws ValidationError naming the
// file, the line and what is wrong.
Product parse_sop(const std::string& text, const std::string& source);
Product read_sop_file(const std::string& path);

bool is_sop_product(const Product& product);
// The TSPLIB path cost of a sequence of 1-based part ids: the sum of c(s_k, s_k+1).
long long sop_path_cost(const Product& product, const std::vector<int>& ids);

}  // namespace asmplan
