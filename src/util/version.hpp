// SPDX-License-Identifier: Apache-2.0
// The version of this build (CMake's project version), said once for every face: `asmplan
// --version`, the man page, Python's __version__ and the report's footer.
#pragma once

namespace asmplan {

const char* asmplan_version();

}  // namespace asmplan
