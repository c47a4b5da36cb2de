// SPDX-License-Identifier: Apache-2.0
// A counter of sequences that never overflows silently: exact up to 2^128 - 1, then saturated
// and reported as such.
#pragma once

#include <string>

namespace asmplan {

__extension__ typedef unsigned __int128 uint128;

struct Count {
    uint128 value = 0;
    bool saturated = false;

    Count() = default;
    explicit Count(unsigned long long v) : value(v) {}

    Count& operator+=(const Count& other) {
        saturated = saturated || other.saturated;
        const uint128 sum = value + other.value;
        if (sum < value) saturated = true;
        value = saturated ? ~uint128{0} : sum;
        return *this;
    }
    bool fits_u64() const { return !saturated && (value >> 64) == 0; }
    unsigned long long low64() const { return static_cast<unsigned long long>(value); }

    /// Decimal digits, or "more than 340282366920938463463374607431768211455" when saturated.
    std::string to_string() const {
        uint128 v = value;
        std::string digits;
        do {
            digits.insert(digits.begin(), static_cast<char>('0' + static_cast<int>(v % 10)));
            v /= 10;
        } while (v != 0);
        return saturated ? "more than " + digits : digits;
    }
};

}  // namespace asmplan
