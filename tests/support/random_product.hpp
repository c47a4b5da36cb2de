// Random small products for property tests: random precedence (a DAG), directions, tools,
// operations, stability, optional interference and subassemblies.
#pragma once

#include <random>

#include "model/product.hpp"

namespace asmplan::testing {

struct RandomProductOptions {
    int parts = 6;
    bool interference = false;
    bool transition = false;
    bool subassemblies = false;
    double precedence_density = 0.25;
};

inline Product random_product(std::uint64_t seed, const RandomProductOptions& o) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    const int n = o.parts;
    Product p;
    p.name = "random";
    p.source = "random";
    // A random DAG: edges only from a random topological order's earlier to later parts.
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    std::shuffle(order.begin(), order.end(), rng);
    p.precedence.assign(static_cast<std::size_t>(n), std::vector<int>(static_cast<std::size_t>(n), 0));
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b)
            if (unit(rng) < o.precedence_density)
                p.precedence[static_cast<std::size_t>(order[static_cast<std::size_t>(b)])]
                            [static_cast<std::size_t>(order[static_cast<std::size_t>(a)])] = 1;
    const std::vector<std::string> tools{"A", "B", "C"};
    for (int i = 0; i < n; ++i) {
        Part part;
        part.id = i + 1;
        part.name = "p" + std::to_string(i + 1);
        const int ndir = 1 + static_cast<int>(rng() % 3);
        std::vector<Direction> dirs(all_directions.begin(), all_directions.end());
        std::shuffle(dirs.begin(), dirs.end(), rng);
        part.directions.assign(dirs.begin(), dirs.begin() + ndir);
        const int ntool = 1 + static_cast<int>(rng() % 2);
        std::vector<std::string> ts = tools;
        std::shuffle(ts.begin(), ts.end(), rng);
        part.tools.assign(ts.begin(), ts.begin() + ntool);
        part.operation = rng() % 2 ? "insert" : "screw";
        part.base = i == 0;
        p.parts.push_back(part);
    }
    p.stability.assign(static_cast<std::size_t>(n), std::vector<int>(static_cast<std::size_t>(n), 0));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            if (i != j) p.stability[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = static_cast<int>(rng() % 3);
    if (o.interference) {
        for (Direction d : all_directions) {
            IntMatrix m(static_cast<std::size_t>(n), std::vector<int>(static_cast<std::size_t>(n), 0));
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    if (i != j && unit(rng) < 0.2) m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = 1;
            p.interference[d] = m;
        }
    }
    if (o.transition) {
        RealMatrix t(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n), 0));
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

}  // namespace asmplan::testing
