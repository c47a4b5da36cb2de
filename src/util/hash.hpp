// SPDX-License-Identifier: Apache-2.0
// FNV-1a, 64 bits (Fowler, Noll and Vo): a stable hash of text for names and ids that must be the
// same on every machine and in every version (a campaign run's id), not for security.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace asmplan {

inline std::uint64_t fnv1a_64(std::string_view text) {
    std::uint64_t h = 14695981039346656037ULL;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return h;
}

/// 16 lower-case hex digits.
inline std::string hex_digest(std::uint64_t h) { return fmt::format("{:016x}", h); }

}  // namespace asmplan
