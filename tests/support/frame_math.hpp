// SPDX-License-Identifier: Apache-2.0
// Frame products written out for the tests, rather than taken from the planner's own code.
#pragma once

#include "kinematics/kinematics.hpp"

namespace asmplan::testing {

// a x b.
inline Frame3 times(const Frame3& a, const Frame3& b) {
    Frame3 out;
    for (std::size_t i = 0; i < 3; ++i) {
        out.p[i] = a.p[i] + a.r[3 * i] * b.p[0] + a.r[3 * i + 1] * b.p[1] + a.r[3 * i + 2] * b.p[2];
        for (std::size_t j = 0; j < 3; ++j) out.r[3 * i + j] = a.r[3 * i] * b.r[j] + a.r[3 * i + 1] * b.r[3 + j] + a.r[3 * i + 2] * b.r[6 + j];
    }
    return out;
}

}  // namespace asmplan::testing
