// SPDX-License-Identifier: Apache-2.0
#include "planning/product_views.hpp"

#include <fmt/format.h>

#include "model/validation.hpp"
#include "report/graphviz.hpp"
#include "report/precedence_graph.hpp"
#include "util/errors.hpp"

namespace asmplan {

std::string product_graph(const CheckedProduct& loaded, const GraphRequest& request) {
    GraphKind kind;
    if (request.kind == "precedence") kind = GraphKind::Precedence;
    else if (request.kind == "liaison") kind = GraphKind::Liaison;
    else throw RequestError("kind", fmt::format("'{}' must be precedence or liaison", request.kind));
    if (kind == GraphKind::Liaison && loaded.product.contact.empty())
        throw ValidationError(fmt::format("{}: contact: the product has no contact (liaison) matrix", loaded.product.source));
    if (request.format == "dot") return graph_dot(loaded.product, loaded.problem, kind);
    if (request.format != "svg") throw RequestError("format", fmt::format("'{}' must be dot or svg", request.format));
    if (request.layout != "auto" && request.layout != "graphviz" && request.layout != "builtin")
        throw RequestError("layout", fmt::format("'{}' must be auto, graphviz or builtin", request.layout));
    const bool installed = find_graphviz().has_value();
    if (request.layout == "graphviz" && !installed)
        throw RequestError(FieldMessage({FieldName{"layout"}, " graphviz: `dot` is not installed (Debian package graphviz)"}));
    const bool use_dot = request.layout == "graphviz" || (request.layout == "auto" && installed);
    return use_dot ? run_graphviz(graph_dot(loaded.product, loaded.problem, kind)) : graph_svg(loaded.product, loaded.problem, kind);
}

Product generate_random_product(const GenerateRequest& request) {
    const GeneratorOptions& o = request.options;
    Product product = generate_product(request.seed, o);
    product.name = fmt::format("random-{}-{}", o.parts, request.seed);
    product.description = fmt::format("A random product of {} parts made by asmplan generate", o.parts);
    product.provenance = {{"generated_by", "asmplan generate"},
                          {"seed", request.seed},
                          {"parts", o.parts},
                          {"precedence_density", o.precedence_density},
                          {"interference", o.interference},
                          {"interference_density", o.interference_density},
                          {"keep_feasible", o.keep_feasible},
                          {"transition", o.transition},
                          {"tools", o.tools},
                          {"stability_density", o.stability_density}};
    require_valid(product);
    return product;
}

}  // namespace asmplan
