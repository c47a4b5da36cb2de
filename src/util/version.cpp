// SPDX-License-Identifier: Apache-2.0
#include "util/version.hpp"

namespace asmplan {

const char* asmplan_version() { return ASMPLAN_VERSION; }

}  // namespace asmplan
