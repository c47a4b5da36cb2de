// SPDX-License-Identifier: Apache-2.0
// The resource catalogue reader.
#include "fuzz_input.hpp"
#include "io/resource_json.hpp"

ASMPLAN_FUZZ_TARGET({ asmplan::parse_catalogue(text, "fuzz.json"); })
