// SPDX-License-Identifier: Apache-2.0
#include "model/direction.hpp"

#include <cctype>

namespace asmplan {

std::string_view to_string(Direction d) {
    static constexpr std::array<std::string_view, direction_count> labels{"+x", "-x", "+y",
                                                                          "-y", "+z", "-z"};
    return labels[static_cast<std::size_t>(d)];
}

std::optional<Direction> parse_direction(std::string_view text) {
    if (text.size() != 2) return std::nullopt;
    char sign = text[0];
    char axis = static_cast<char>(std::tolower(static_cast<unsigned char>(text[1])));
    if (sign != '+' && sign != '-') {
        // The papers also write the sign after the axis: "X+", "z-".
        sign = text[1];
        axis = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
    }
    if (sign != '+' && sign != '-') return std::nullopt;
    int axis_index = 0;
    switch (axis) {
        case 'x': axis_index = 0; break;
        case 'y': axis_index = 1; break;
        case 'z': axis_index = 2; break;
        default: return std::nullopt;
    }
    return static_cast<Direction>(axis_index * 2 + (sign == '-' ? 1 : 0));
}

Direction first_direction(std::uint8_t mask) {
    for (Direction d : all_directions)
        if (mask & direction_bit(d)) return d;
    return Direction::PlusX;
}

}  // namespace asmplan
