// SPDX-License-Identifier: Apache-2.0
// The six assembly directions along the principal axes, as used by every seed paper.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace asmplan {

enum class Direction : std::uint8_t { PlusX = 0, MinusX, PlusY, MinusY, PlusZ, MinusZ };

inline constexpr int direction_count = 6;
inline constexpr std::uint8_t all_directions_mask = 0x3F;

inline constexpr std::array<Direction, direction_count> all_directions{
    Direction::PlusX, Direction::MinusX, Direction::PlusY,
    Direction::MinusY, Direction::PlusZ, Direction::MinusZ};

/// Canonical label: "+x", "-x", "+y", "-y", "+z", "-z".
std::string_view to_string(Direction d);

/// Accepts the canonical labels and the papers' spellings ("X+", "z-"), case-insensitive.
std::optional<Direction> parse_direction(std::string_view text);

inline std::uint8_t direction_bit(Direction d) {
    return static_cast<std::uint8_t>(1u << static_cast<unsigned>(d));
}

/// The axis a direction runs along (0 x, 1 y, 2 z) and its sense (+1 or -1): the enum lists each
/// axis's + before its -.
inline std::size_t direction_axis(Direction d) { return static_cast<std::size_t>(d) / 2; }
inline double direction_sign(Direction d) { return static_cast<unsigned>(d) % 2 == 0 ? 1.0 : -1.0; }

/// Lowest direction in a non-empty mask.
Direction first_direction(std::uint8_t mask);

}  // namespace asmplan
