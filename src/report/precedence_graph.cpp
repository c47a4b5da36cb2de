// SPDX-License-Identifier: Apache-2.0
#include "report/precedence_graph.hpp"
#include "report/graphviz.hpp"
#include "report/svg_chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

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

std::vector<std::pair<int, int>> precedence_reduction(const Problem& pb) {
    const auto anc = ancestor_sets(pb);
    std::vector<std::pair<int, int>> edges;
    for (int i = 0; i < pb.n; ++i) {
        const PartSet& direct = pb.predecessors[static_cast<std::size_t>(i)];
        // j -> i is implied when j is an ancestor of another direct predecessor of i.
        PartSet implied = pb.empty_set();
        direct.for_each([&](int k) { implied |= anc[static_cast<std::size_t>(k)]; });
        direct.for_each([&](int j) {
            if (!implied.contains(j)) edges.emplace_back(j, i);
        });
    }
    std::sort(edges.begin(), edges.end(), [](const auto& a, const auto& b) {
        return std::tie(a.second, a.first) < std::tie(b.second, b.first);
    });
    return edges;
}

std::vector<int> precedence_layers(const Problem& pb) {
    std::vector<int> layer(static_cast<std::size_t>(pb.n), 0);
    for (int i : topological_order(pb))
        pb.predecessors[static_cast<std::size_t>(i)].for_each([&](int j) {
            layer[static_cast<std::size_t>(i)] = std::max(layer[static_cast<std::size_t>(i)], layer[static_cast<std::size_t>(j)] + 1);
        });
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

namespace {

// A layered drawing (Sugiyama et al.): layers by longest path, an edge that spans several
// layers routed through a dummy point in each layer between, the order in each layer from
// alternating barycentre sweeps (the order with the fewest crossings is kept), and every edge
// entering and leaving its node at a port of its own, so arrowheads never lie on each other.
struct LayeredDrawing {
    struct Point {
        double x = 0, y = 0;
    };
    std::vector<Point> node;                     // per part
    std::vector<double> node_height;             // per part: room for a port per edge
    std::vector<std::vector<Point>> edge_paths;  // per reduced edge: source port, dummies, target port
    double width = 0, height = 0;
};

constexpr double node_width = 118, node_height = 34, layer_gap = 170, row_gap = 48, margin = 30;

int crossings(const std::vector<std::vector<int>>& layers, const std::vector<std::vector<int>>& down, const std::vector<double>& position) {
    int count = 0;
    for (std::size_t l = 0; l + 1 < layers.size(); ++l) {
        std::vector<std::pair<double, double>> segments;
        for (int v : layers[l])
            for (int w : down[static_cast<std::size_t>(v)]) segments.emplace_back(position[static_cast<std::size_t>(v)], position[static_cast<std::size_t>(w)]);
        for (std::size_t a = 0; a < segments.size(); ++a)
            for (std::size_t b = a + 1; b < segments.size(); ++b)
                if ((segments[a].first - segments[b].first) * (segments[a].second - segments[b].second) < 0) ++count;
    }
    return count;
}

LayeredDrawing layered_drawing(const Problem& pb) {
    const int n = pb.n;
    const auto layer_of_part = precedence_layers(pb);
    const auto edges = precedence_reduction(pb);
    // Vertices: the parts, then the dummies; down/up adjacency between consecutive layers.
    std::vector<int> layer(layer_of_part.begin(), layer_of_part.end());
    std::vector<std::vector<int>> down(static_cast<std::size_t>(n)), up(static_cast<std::size_t>(n));
    std::vector<std::vector<int>> chains;  // per edge: its vertices, source first
    auto add_vertex = [&](int l) {
        layer.push_back(l);
        down.emplace_back();
        up.emplace_back();
        return static_cast<int>(layer.size()) - 1;
    };
    for (const auto& [from, to] : edges) {
        std::vector<int> chain{from};
        for (int l = layer[static_cast<std::size_t>(from)] + 1; l < layer[static_cast<std::size_t>(to)]; ++l) chain.push_back(add_vertex(l));
        chain.push_back(to);
        for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
            down[static_cast<std::size_t>(chain[k])].push_back(chain[k + 1]);
            up[static_cast<std::size_t>(chain[k + 1])].push_back(chain[k]);
        }
        chains.push_back(std::move(chain));
    }
    const int layers = layer.empty() ? 0 : *std::max_element(layer.begin(), layer.end()) + 1;
    std::vector<std::vector<int>> members(static_cast<std::size_t>(std::max(layers, 0)));
    for (std::size_t v = 0; v < layer.size(); ++v) members[static_cast<std::size_t>(layer[v])].push_back(static_cast<int>(v));
    std::vector<double> position(layer.size(), 0);
    auto number = [&] {
        for (auto& m : members)
            for (std::size_t k = 0; k < m.size(); ++k) position[static_cast<std::size_t>(m[k])] = static_cast<double>(k);
    };
    number();
    auto best = members;
    int fewest = crossings(members, down, position);
    for (int sweep = 0; sweep < 12 && fewest > 0; ++sweep) {
        const bool downward = sweep % 2 == 0;
        for (int step = 1; step < layers; ++step) {
            const int l = downward ? step : layers - 1 - step;
            auto& m = members[static_cast<std::size_t>(l)];
            std::vector<double> key(layer.size(), 0);
            for (int v : m) {
                const auto& nb = downward ? up[static_cast<std::size_t>(v)] : down[static_cast<std::size_t>(v)];
                double sum = 0;
                for (int w : nb) sum += position[static_cast<std::size_t>(w)];
                key[static_cast<std::size_t>(v)] = nb.empty() ? position[static_cast<std::size_t>(v)] : sum / static_cast<double>(nb.size());
            }
            std::stable_sort(m.begin(), m.end(), [&](int a, int b) { return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)]; });
            for (std::size_t k = 0; k < m.size(); ++k) position[static_cast<std::size_t>(m[k])] = static_cast<double>(k);
        }
        const int c = crossings(members, down, position);
        if (c < fewest) {
            fewest = c;
            best = members;
        }
    }
    members = best;
    number();
    // Coordinates: a column per layer, each column centred; a dummy takes a narrower row.
    LayeredDrawing d;
    d.node.resize(layer.size());
    double tallest = 0;
    std::vector<double> column_height(members.size(), 0);
    // A part with many edges on one side is drawn taller, so its ports stay 7 px apart.
    d.node_height.assign(static_cast<std::size_t>(n), node_height);
    for (int v = 0; v < n; ++v) {
        const double ports = static_cast<double>(std::max(up[static_cast<std::size_t>(v)].size(), down[static_cast<std::size_t>(v)].size()));
        d.node_height[static_cast<std::size_t>(v)] = std::max(node_height, 7 * (ports + 1));
    }
    auto gap_of = [&](int v) { return v < n ? std::max(row_gap, d.node_height[static_cast<std::size_t>(v)] + 14) : row_gap * 0.5; };
    for (std::size_t l = 0; l < members.size(); ++l) {
        for (int v : members[l]) column_height[l] += gap_of(v);
        tallest = std::max(tallest, column_height[l]);
    }
    for (std::size_t l = 0; l < members.size(); ++l) {
        double y = margin + (tallest - column_height[l]) / 2;
        for (int v : members[l]) {
            d.node[static_cast<std::size_t>(v)] = {margin + node_width / 2 + layer_gap * static_cast<double>(l), y + gap_of(v) / 2};
            y += gap_of(v);
        }
    }
    d.width = 2 * margin + node_width + layer_gap * std::max(0, layers - 1);
    d.height = 2 * margin + tallest;
    // Ports: the edges leaving (entering) a part, ordered by where they go (come from), spread
    // over its right (left) side.
    std::vector<std::vector<std::size_t>> out_edges(static_cast<std::size_t>(n)), in_edges(static_cast<std::size_t>(n));
    for (std::size_t e = 0; e < chains.size(); ++e) {
        out_edges[static_cast<std::size_t>(chains[e].front())].push_back(e);
        in_edges[static_cast<std::size_t>(chains[e].back())].push_back(e);
    }
    auto port = [&](std::vector<std::size_t>& list, std::size_t e, bool outgoing, int vertex) {
        auto neighbour_y = [&](std::size_t k) {
            const auto& c = chains[k];
            return d.node[static_cast<std::size_t>(outgoing ? c[1] : c[c.size() - 2])].y;
        };
        std::stable_sort(list.begin(), list.end(), [&](std::size_t a, std::size_t b) { return neighbour_y(a) < neighbour_y(b); });
        const auto at = static_cast<double>(std::find(list.begin(), list.end(), e) - list.begin());
        const double count = static_cast<double>(list.size());
        const double spacing = count > 1 ? std::min(7.0, (d.node_height[static_cast<std::size_t>(vertex)] - 8) / (count - 1)) : 0;
        return (at - (count - 1) / 2) * spacing;
    };
    for (std::size_t e = 0; e < chains.size(); ++e) {
        const auto& c = chains[e];
        std::vector<LayeredDrawing::Point> path;
        const auto& from = d.node[static_cast<std::size_t>(c.front())];
        const auto& to = d.node[static_cast<std::size_t>(c.back())];
        path.push_back({from.x + node_width / 2, from.y + port(out_edges[static_cast<std::size_t>(c.front())], e, true, c.front())});
        // Across a dummy's column straight, so that curves lie only between columns, where no
        // node is.
        for (std::size_t k = 1; k + 1 < c.size(); ++k) {
            const auto& p = d.node[static_cast<std::size_t>(c[k])];
            path.push_back({p.x - node_width / 2, p.y});
            path.push_back({p.x + node_width / 2, p.y});
        }
        path.push_back({to.x - node_width / 2 - 2, to.y + port(in_edges[static_cast<std::size_t>(c.back())], e, false, c.back())});
        d.edge_paths.push_back(std::move(path));
    }
    d.node.resize(static_cast<std::size_t>(n));
    return d;
}

}  // namespace

std::string graph_svg(const Product& product, const Problem& pb, GraphKind kind) {
    if (kind == GraphKind::Precedence) {
        const LayeredDrawing d = layered_drawing(pb);
        std::string out = fmt::format(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"precedence-graph\" class=\"graph precedence\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
            "viewBox=\"0 0 {0:.0f} {1:.0f}\" style=\"max-width:{0:.0f}px\" font-family=\"Helvetica, Arial, sans-serif\">\n"
            "<rect x=\"0\" y=\"0\" width=\"{0:.0f}\" height=\"{1:.0f}\" fill=\"#fff\"/>\n"
            "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"6\" markerHeight=\"6\" "
            "orient=\"auto\"><path d=\"M 0 0 L 10 5 L 0 10 z\" fill=\"#555\"/></marker></defs>\n",
            d.width, d.height);
        for (const auto& path : d.edge_paths) {
            // Horizontal tangents at every point: a smooth curve that leaves and enters sideways.
            std::string dpath = fmt::format("M {:.1f} {:.1f}", path[0].x, path[0].y);
            for (std::size_t k = 1; k < path.size(); ++k) {
                const double mid = (path[k - 1].x + path[k].x) / 2;
                dpath += fmt::format(" C {:.1f} {:.1f} {:.1f} {:.1f} {:.1f} {:.1f}", mid, path[k - 1].y, mid, path[k].y, path[k].x, path[k].y);
            }
            out += fmt::format("<path class=\"edge\" d=\"{}\" fill=\"none\" stroke=\"#555\" stroke-width=\"1.2\" marker-end=\"url(#arrow)\"/>\n", dpath);
        }
        for (const Part& p : product.parts) {
            const auto& c = d.node[static_cast<std::size_t>(p.id - 1)];
            const double h = d.node_height[static_cast<std::size_t>(p.id - 1)];
            out += fmt::format(
                "<g class=\"node\"><title>{}: {}</title><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{}\" height=\"{}\" rx=\"6\" "
                "fill=\"{}\" stroke=\"#333\"/><text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"12\" "
                "font-weight=\"bold\">{}</text><text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" "
                "font-size=\"10\">{}</text></g>\n",
                p.id, xml_escape(p.name), c.x - node_width / 2, c.y - h / 2, node_width, h, p.base ? "#ffd27f" : "#e8f0fe", c.x,
                c.y - 3, p.id, c.x, c.y + 11, xml_escape(part_label(p.name, 19)));
        }
        return out + "</svg>\n";
    }
    std::vector<double> x(static_cast<std::size_t>(pb.n)), y(static_cast<std::size_t>(pb.n));
    double width = 0, height = 0;
    std::vector<std::pair<int, int>> edges;
    {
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
