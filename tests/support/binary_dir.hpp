// SPDX-License-Identifier: Apache-2.0
// The build directory the tests run from (its asmplan program and bundled database). A function
// defined in a file CMake writes (tests/support/binary_dir.cpp.in), not a macro on every test
// file, so two builds of one tree compile the same test objects (ccache reuses them).
#pragma once

#include <string>

namespace asmplan::testing {

std::string binary_dir();

}  // namespace asmplan::testing
