// SPDX-License-Identifier: Apache-2.0
// The --plan file reader (a sequence from solve or plan --json).
#include "fuzz_input.hpp"
#include "io/result_json.hpp"

ASMPLAN_FUZZ_TARGET({ asmplan::parse_plan_file(text, "fuzz.json"); })
