// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

namespace asmplan::testing {

inline std::string product_path(const std::string& name) {
    return std::string(ASMPLAN_DATA_DIR) + "/products/" + name + ".json";
}

}  // namespace asmplan::testing
