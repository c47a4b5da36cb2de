// SPDX-License-Identifier: Apache-2.0
#include "taskplan/approach_distance.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>

namespace asmplan {

namespace {

struct Box {
    std::array<double, 3> low{}, high{};
};

// The part's bounding box where item `item` stands in the assembly frame.
std::optional<Box> placed_box(const AssemblyShapes& shapes, int part, int item) {
    const auto shape = shapes.parts.find(part);
    const auto mounting = shapes.mounting.find(part);
    if (shape == shapes.parts.end() || mounting == shapes.mounting.end() || item < 1 ||
        item > static_cast<int>(mounting->second.size()) || shape->second.vertices.empty())
        return std::nullopt;
    const auto& at = mounting->second[static_cast<std::size_t>(item - 1)];
    Box b;
    b.low.fill(std::numeric_limits<double>::infinity());
    b.high.fill(-std::numeric_limits<double>::infinity());
    for (const auto& v : shape->second.vertices)
        for (std::size_t a = 0; a < 3; ++a) {
            b.low[a] = std::min(b.low[a], at[a] + v[a]);
            b.high[a] = std::max(b.high[a], at[a] + v[a]);
        }
    return b;
}

}  // namespace

double clear_approach_mm(const AssemblyShapes& shapes, int part, int item, Direction direction,
                         const std::vector<std::pair<int, int>>& placed, double clearance, double at_least) {
    const std::optional<Box> moving = placed_box(shapes, part, item);
    if (!moving) return at_least;
    const std::size_t axis = direction_axis(direction);
    const double sign = direction_sign(direction);
    // Along the direction of travel: s = sign * x[axis]; the part comes from lower s.
    const auto along = [&](const Box& b) {
        return sign > 0 ? std::pair{b.low[axis], b.high[axis]} : std::pair{-b.high[axis], -b.low[axis]};
    };
    const double leading = along(*moving).second;
    double distance = at_least;
    for (const auto& [other, other_item] : placed) {
        if (other == part && other_item == item) continue;
        const std::optional<Box> box = placed_box(shapes, other, other_item);
        if (!box) continue;
        bool shares = true;
        for (std::size_t a = 0; a < 3 && shares; ++a)
            if (a != axis) shares = box->low[a] < moving->high[a] + clearance && moving->low[a] < box->high[a] + clearance;
        if (!shares) continue;
        const double behind = along(*box).first;  // where it starts, coming from lower s
        distance = std::max(distance, leading - behind + clearance);
    }
    return distance;
}

}  // namespace asmplan
