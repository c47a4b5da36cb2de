// SPDX-License-Identifier: Apache-2.0
#include "model/workcell.hpp"

#include <algorithm>
#include <cctype>

namespace asmplan {

const Pose* Workcell::rack_slot(int part) const {
    const auto it = rack.find(part);
    if (it != rack.end()) return &it->second;
    return rack_default ? &*rack_default : nullptr;
}

const Pose* Workcell::tool_slot(const std::string& tool) const {
    const auto it = tool_slots.find(tool);
    if (it != tool_slots.end()) return &it->second;
    return tool_slot_default ? &*tool_slot_default : nullptr;
}

const Pose* Workcell::tool_centre(const std::string& tool) const {
    auto it = tool_tcp.find(tool);
    if (it == tool_tcp.end()) it = tool_tcp.find("*");
    return it == tool_tcp.end() ? nullptr : &it->second;
}

const std::vector<CellBox>* Workcell::tool_shape(const std::string& tool) const {
    auto it = tool_shapes.find(tool);
    if (it == tool_shapes.end()) it = tool_shapes.find("*");
    return it == tool_shapes.end() ? nullptr : &it->second;
}

const double* Workcell::tool_payload(const std::string& tool) const {
    auto it = tool_payload_kg.find(tool);
    if (it == tool_payload_kg.end()) it = tool_payload_kg.find("*");
    return it == tool_payload_kg.end() ? nullptr : &it->second;
}

bool Workcell::is_gripper(const std::string& tool) const {
    const auto it = tool_is_gripper.find(tool);
    if (it != tool_is_gripper.end()) return it->second;
    std::string lower(tool);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower.find("gripper") != std::string::npos) return true;
    for (const char* word : {"wrench", "spanner", "driver", "runner", "socket", "gun", "setter"})
        if (lower.find(word) != std::string::npos) return false;
    return true;
}

}  // namespace asmplan
