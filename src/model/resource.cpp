// SPDX-License-Identifier: Apache-2.0
#include "model/resource.hpp"

namespace asmplan {

std::string_view to_string(ResourceKind k) { return k == ResourceKind::Gripper ? "gripper" : "tool"; }

}  // namespace asmplan
