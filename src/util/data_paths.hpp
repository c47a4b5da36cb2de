// SPDX-License-Identifier: Apache-2.0
// Where the knowledge (rules/*.clp) and the bundled data (data/) are found at run time, so an
// installed or copied tree works with no environment variables.
//
// Order: ASMPLAN_RULES_DIR / ASMPLAN_DATA_DIR from the environment; then the directory a
// program linking the library named with set_share_dir (its CMake package says where it is:
// asmplan_SHARE_DIR); then share/asmplan/ beside the code that is running (the prefix of an
// installed or copied `bin/asmplan`, or of the Python module under lib/python3/dist-packages/);
// then the source tree the build was made from.
#pragma once

#include <string>

namespace asmplan {

/// A program that links the library says where share/asmplan is (holding rules/ and data/).
void set_share_dir(const std::string& share_dir);

std::string default_rules_dir();
std::string default_data_dir();

/// Where the running code was loaded from (the executable or the shared module holding it).
std::string running_module_path();

}  // namespace asmplan
