// SPDX-License-Identifier: Apache-2.0
// The workcell's grippers and tools: what resource selection matches parts against.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace asmplan {

enum class ResourceKind { Gripper, Tool };

std::string_view to_string(ResourceKind k);

struct Resource {
    std::string name;
    ResourceKind kind = ResourceKind::Tool;
    std::string type;  ///< gripper: parallel, adaptive, concentric, v_grooved, vacuum, ...; tool: open_end_wrench,
                       /// socket_wrench, adjustable_wrench, slotted_screw_driver, rivet_gun, ...
    std::optional<double> max_opening;         ///< mm (grippers)
    std::optional<double> gripping_force;      ///< N (grippers)
    std::optional<int> fingers;                ///< 2 or 3 (grippers); 0 for a vacuum gripper
    std::optional<std::string> tip_type;       ///< flat, v_groove, soft, ...; suction_cup, bellows_cup (vacuum)
    std::optional<double> cup_diameter;        ///< mm (vacuum grippers)
    std::optional<std::string> shape;          ///< the part shape it is made for (grippers)
    std::optional<double> size_1, size_2;      ///< mm: jaw or bit size, min/max of a range (tools)
    std::optional<std::string> actuation;      ///< mechanical, pneumatic, electric
    std::optional<std::string> assembly_type;  ///< robotic, manual
    std::optional<int> preference;             ///< smaller is preferred when several fit
};

/// A vacuum gripper holds by suction cups, with no fingers (type "vacuum").
inline bool is_vacuum(const Resource& r) { return r.kind == ResourceKind::Gripper && r.type == "vacuum"; }

struct ResourceCatalogue {
    std::vector<Resource> resources;
    nlohmann::json provenance = nlohmann::json::object();
    std::string source;
    const Resource* find(const std::string& name) const {
        for (const auto& r : resources)
            if (r.name == name) return &r;
        return nullptr;
    }
};

}  // namespace asmplan
