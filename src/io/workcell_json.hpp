// SPDX-License-Identifier: Apache-2.0
// The workcell file (docs/workcell.md): reading with a message naming the file and the field,
// and writing it back as JSON.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "model/workcell.hpp"

namespace asmplan {

Workcell parse_workcell(const std::string& text, const std::string& source);
Workcell read_workcell_file(const std::string& path);
nlohmann::json workcell_to_json(const Workcell& cell);

}  // namespace asmplan
