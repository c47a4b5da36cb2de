// SPDX-License-Identifier: Apache-2.0
#include "experiments/product_generator.hpp"

#include <algorithm>
#include <random>
#include <string>

namespace asmplan {

namespace {

std::string tool_name(int k) {
    static const char* first[] = {"A", "B", "C"};
    return k < 3 ? first[k] : "T" + std::to_string(k + 1);
}

}  // namespace

Product generate_product(std::uint64_t seed, const GeneratorOptions& o) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    const int n = o.parts;
    const auto un = static_cast<std::size_t>(n);
    Product p;
    p.name = "random";
    p.source = "random";
    // A random DAG: edges only from a random topological order's earlier to later parts.
    std::vector<int> order(un);
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    std::shuffle(order.begin(), order.end(), rng);
    p.precedence.assign(un, std::vector<int>(un, 0));
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b)
            if (unit(rng) < o.precedence_density)
                p.precedence[static_cast<std::size_t>(order[static_cast<std::size_t>(b)])]
                            [static_cast<std::size_t>(order[static_cast<std::size_t>(a)])] = 1;
    std::vector<std::string> tools;
    for (int k = 0; k < std::max(1, o.tools); ++k) tools.push_back(tool_name(k));
    for (int i = 0; i < n; ++i) {
        Part part;
        part.id = i + 1;
        part.name = "p" + std::to_string(i + 1);
        const int ndir = 1 + static_cast<int>(rng() % 3);
        std::vector<Direction> dirs(all_directions.begin(), all_directions.end());
        std::shuffle(dirs.begin(), dirs.end(), rng);
        part.directions.assign(dirs.begin(), dirs.begin() + ndir);
        const int ntool = std::min(static_cast<int>(tools.size()), 1 + static_cast<int>(rng() % 2));
        std::vector<std::string> ts = tools;
        std::shuffle(ts.begin(), ts.end(), rng);
        part.tools.assign(ts.begin(), ts.begin() + ntool);
        part.operation = rng() % 2 ? "insert" : "screw";
        part.base = i == 0;
        p.parts.push_back(part);
    }
    p.stability.assign(un, std::vector<int>(un, 0));
    for (std::size_t i = 0; i < un; ++i)
        for (std::size_t j = 0; j < un; ++j)
            if (i != j && (o.stability_density >= 1 || unit(rng) < o.stability_density))
                p.stability[i][j] = static_cast<int>(rng() % 3);
    if (o.interference) {
        std::vector<int> position(un);
        for (std::size_t k = 0; k < un; ++k) position[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
        // The direction each part keeps free of the parts before it in the hidden order.
        std::vector<Direction> kept(un);
        if (o.keep_feasible)
            for (std::size_t i = 0; i < un; ++i) {
                const auto& dirs = p.parts[i].directions;
                kept[i] = dirs[static_cast<std::size_t>(rng() % dirs.size())];
            }
        for (Direction d : all_directions) {
            IntMatrix m(un, std::vector<int>(un, 0));
            for (std::size_t i = 0; i < un; ++i)
                for (std::size_t j = 0; j < un; ++j) {
                    if (i == j || !(unit(rng) < o.interference_density)) continue;
                    if (o.keep_feasible && d == kept[i] && position[j] < position[i]) continue;
                    m[i][j] = 1;
                }
            p.interference[d] = m;
        }
    }
    if (o.transition) {
        RealMatrix t(un, std::vector<double>(un, 0));
        for (auto& row : t)
            for (auto& v : row) v = static_cast<double>(rng() % 10);
        p.transition_cost = t;
    }
    if (o.subassemblies && n >= 4) {
        p.subassemblies.push_back({"S1", {1, 2}});
        p.subassemblies.push_back({"S2", {3, 4}});
    }
    return p;
}

}  // namespace asmplan
