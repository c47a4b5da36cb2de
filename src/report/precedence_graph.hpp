// SPDX-License-Identifier: Apache-2.0
// The precedence graph (a layered drawing of its transitive reduction) and the liaison graph,
// as Graphviz DOT text or as a built-in SVG layout that needs nothing installed.
#pragma once

#include <string>
#include <vector>

#include "constraints/problem.hpp"

namespace asmplan {

enum class GraphKind { Precedence, Liaison };

// Edges j -> i (j before i) that no longer path implies.
std::vector<std::pair<int, int>> precedence_reduction(const Problem& problem);
// Layer of each part: 0 without predecessors, else 1 + the deepest predecessor's.
std::vector<int> precedence_layers(const Problem& problem);

std::string graph_dot(const Product& product, const Problem& problem, GraphKind kind);
std::string graph_svg(const Product& product, const Problem& problem, GraphKind kind);

// Escapes text for HTML and SVG.
std::string xml_escape(const std::string& text);

}  // namespace asmplan
