#include "report/precedence_graph.hpp"
#include "report/graphviz.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace asmplan {

std::string xml_escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

namespace {

std::vector<PartMask> ancestors(const Problem& pb) {
    std::vector<PartMask> anc(static_cast<std::size_t>(pb.n), 0);
    // Precedence is acyclic (validated), so n rounds of propagation reach the closure.
    for (int round = 0; round < pb.n; ++round)
        for (int i = 0; i < pb.n; ++i) {
            PartMask a = pb.predecessors[static_cast<std::size_t>(i)];
            for (int j = 0; j < pb.n; ++j)
                if (pb.predecessors[static_cast<std::size_t>(i)] & bit_of(j)) a |= anc[static_cast<std::size_t>(j)];
            anc[static_cast<std::size_t>(i)] = a;
        }
    return anc;
}

}  // namespace

std::vector<std::pair<int, int>> precedence_reduction(const Problem& pb) {
    const auto anc = ancestors(pb);
    std::vector<std::pair<int, int>> edges;
    for (int i = 0; i < pb.n; ++i)
        for (int j = 0; j < pb.n; ++j) {
            if (!(pb.predecessors[static_cast<std::size_t>(i)] & bit_of(j))) continue;
            bool implied = false;
            for (int k = 0; k < pb.n && !implied; ++k)
                implied = k != j && (pb.predecessors[static_cast<std::size_t>(i)] & bit_of(k)) && (anc[static_cast<std::size_t>(k)] & bit_of(j));
            if (!implied) edges.emplace_back(j, i);
        }
    return edges;
}

std::vector<int> precedence_layers(const Problem& pb) {
    std::vector<int> layer(static_cast<std::size_t>(pb.n), 0);
    for (int round = 0; round < pb.n; ++round)
        for (int i = 0; i < pb.n; ++i)
            for (int j = 0; j < pb.n; ++j)
                if (pb.predecessors[static_cast<std::size_t>(i)] & bit_of(j))
                    layer[static_cast<std::size_t>(i)] = std::max(layer[static_cast<std::size_t>(i)], layer[static_cast<std::size_t>(j)] + 1);
    return layer;
}

std::string graph_dot(const Product& product, const Problem& pb, GraphKind kind) {
    std::string out = kind == GraphKind::Precedence ? "digraph precedence {\n  rankdir=LR;\n" : "graph liaison {\n  layout=circo;\n";
    out += "  node [shape=circle, fontname=\"Helvetica\", fontsize=10];\n";
    for (const Part& p : product.parts)
        out += fmt::format("  \"{}\" [label=\"{}\\n{}\", tooltip=\"{}\"];\n", p.id, p.id, dot_quoted(p.name), dot_quoted(p.name));
    if (kind == GraphKind::Precedence) {
        for (const auto& [j, i] : precedence_reduction(pb)) out += fmt::format("  \"{}\" -> \"{}\";\n", j + 1, i + 1);
    } else {
        for (int i = 0; i < pb.n; ++i)
            for (int j = i + 1; j < pb.n; ++j)
                if (!product.contact.empty() && (product.contact[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] ||
                                                 product.contact[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]))
                    out += fmt::format("  \"{}\" -- \"{}\";\n", i + 1, j + 1);
    }
    return out + "}\n";
}

std::string graph_svg(const Product& product, const Problem& pb, GraphKind kind) {
    std::vector<double> x(static_cast<std::size_t>(pb.n)), y(static_cast<std::size_t>(pb.n));
    double width = 0, height = 0;
    std::vector<std::pair<int, int>> edges;
    if (kind == GraphKind::Precedence) {
        const auto layer = precedence_layers(pb);
        edges = precedence_reduction(pb);
        const int layers = pb.n ? *std::max_element(layer.begin(), layer.end()) + 1 : 0;
        std::vector<std::vector<int>> members(static_cast<std::size_t>(layers));
        for (int i = 0; i < pb.n; ++i) members[static_cast<std::size_t>(layer[static_cast<std::size_t>(i)])].push_back(i);
        std::vector<double> order(static_cast<std::size_t>(pb.n), 0);
        for (int l = 0; l < layers; ++l) {
            auto& m = members[static_cast<std::size_t>(l)];
            // Barycentre of the predecessors' positions keeps edges short and uncrossed.
            std::vector<double> key(static_cast<std::size_t>(pb.n), 0);
            for (int i : m) {
                double sum = 0;
                int count = 0;
                for (const auto& [a, b] : edges)
                    if (b == i) {
                        sum += order[static_cast<std::size_t>(a)];
                        ++count;
                    }
                key[static_cast<std::size_t>(i)] = count ? sum / count : i;
            }
            std::stable_sort(m.begin(), m.end(), [&](int a, int b) { return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)]; });
            for (std::size_t k = 0; k < m.size(); ++k) {
                order[static_cast<std::size_t>(m[k])] = static_cast<double>(k);
                x[static_cast<std::size_t>(m[k])] = 50 + 120.0 * l;
                y[static_cast<std::size_t>(m[k])] = 40 + 64.0 * static_cast<double>(k);
                height = std::max(height, y[static_cast<std::size_t>(m[k])] + 50);
            }
        }
        width = 50 + 120.0 * std::max(1, layers);
    } else {
        const double r = 40 + 14.0 * pb.n;
        for (int i = 0; i < pb.n; ++i) {
            const double a = 2 * std::numbers::pi * i / std::max(1, pb.n);
            x[static_cast<std::size_t>(i)] = r + 50 + r * std::cos(a);
            y[static_cast<std::size_t>(i)] = r + 50 + r * std::sin(a);
        }
        width = height = 2 * r + 100;
        for (int i = 0; i < pb.n; ++i)
            for (int j = i + 1; j < pb.n; ++j)
                if (!product.contact.empty() && (product.contact[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] ||
                                                 product.contact[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]))
                    edges.emplace_back(i, j);
    }
    std::string out = fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"graph {}\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\">\n"
        "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" "
        "orient=\"auto-start-reverse\"><path d=\"M 0 0 L 10 5 L 0 10 z\" fill=\"#555\"/></marker></defs>\n",
        kind == GraphKind::Precedence ? "precedence" : "liaison", width, height, width, height);
    const double radius = 16;
    for (const auto& [a, b] : edges) {
        const double dx = x[static_cast<std::size_t>(b)] - x[static_cast<std::size_t>(a)], dy = y[static_cast<std::size_t>(b)] - y[static_cast<std::size_t>(a)];
        const double len = std::max(1e-9, std::hypot(dx, dy));
        out += fmt::format("<line class=\"edge\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#555\"{}/>\n",
                           x[static_cast<std::size_t>(a)] + dx / len * radius, y[static_cast<std::size_t>(a)] + dy / len * radius,
                           x[static_cast<std::size_t>(b)] - dx / len * radius, y[static_cast<std::size_t>(b)] - dy / len * radius,
                           kind == GraphKind::Precedence ? " marker-end=\"url(#arrow)\"" : "");
    }
    for (const Part& p : product.parts) {
        const auto i = static_cast<std::size_t>(p.id - 1);
        out += fmt::format("<g class=\"node\"><title>{}: {}</title><circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{}\" fill=\"{}\" stroke=\"#333\"/>"
                           "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"11\">{}</text></g>\n",
                           p.id, xml_escape(p.name), x[i], y[i], radius, p.base ? "#ffd27f" : "#e8f0fe", x[i], y[i] + 4, p.id);
    }
    return out + "</svg>\n";
}

}  // namespace asmplan
