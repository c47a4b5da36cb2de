// SPDX-License-Identifier: Apache-2.0
// A product drawn and a product made: the precedence or liaison graph (report/graphviz.hpp,
// report/precedence_graph.hpp) and a random product for experiments
// (experiments/product_generator.hpp), with their options checked once for every face.
#pragma once

#include <cstdint>
#include <string>

#include "experiments/product_generator.hpp"
#include "planning/planner.hpp"

namespace asmplan {

struct GraphRequest {
    std::string kind = "precedence";  // precedence or liaison
    std::string format = "svg";       // dot or svg
    std::string layout = "auto";      // svg: auto (Graphviz when installed), graphviz or builtin
};

/// Throws RequestError naming `kind`, `format` or `layout`, ValidationError for a liaison graph
/// of a product without a contact matrix.
std::string product_graph(const CheckedProduct& product, const GraphRequest& request);

struct GenerateRequest {
    GeneratorOptions options;
    std::uint64_t seed = 1;
};

/// A valid product named random-PARTS-SEED whose provenance records the seed and options; the
/// same request gives the same product.
Product generate_random_product(const GenerateRequest& request);

}  // namespace asmplan
