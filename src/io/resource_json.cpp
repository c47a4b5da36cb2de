// SPDX-License-Identifier: Apache-2.0
#include "io/resource_json.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <set>

#include "util/file.hpp"
#include "util/json_fields.hpp"
#include "io/product_json.hpp"
#include "util/errors.hpp"

namespace asmplan {

using nlohmann::json;

namespace {

// The optional attributes of a resource, listed once for reading and writing.
struct NumberField {
    const char* key;
    std::optional<double> Resource::*member;
};
struct TextField {
    const char* key;
    std::optional<std::string> Resource::*member;
};
const NumberField number_fields[] = {{"max_opening", &Resource::max_opening},
                                     {"gripping_force", &Resource::gripping_force},
                                     {"size_1", &Resource::size_1},
                                     {"size_2", &Resource::size_2},
                                     {"cup_diameter", &Resource::cup_diameter}};
const TextField text_fields[] = {{"tip_type", &Resource::tip_type},
                                 {"shape", &Resource::shape},
                                 {"actuation", &Resource::actuation},
                                 {"assembly_type", &Resource::assembly_type}};

}  // namespace

ResourceCatalogue parse_catalogue(const std::string& text, const std::string& source) {
    const json doc = parse_json_text(text, source);
    auto fail = [&](const std::string& field, const std::string& message) {
        throw ValidationError(fmt::format("{}: {}: {}", source, field, message));
    };
    if (!doc.is_object()) fail("(top level)", "expected an object");
    for (const auto& [key, v] : doc.items())
        if (key != "format" && key != "version" && key != "resources" && key != "provenance")
            fail(key, "unknown field (expected one of: format, version, resources, provenance)");
    if (doc.contains("format") && doc["format"] != "asmplan-resources") fail("format", "expected 'asmplan-resources'");
    if (doc.contains("version") && doc["version"] != 1) fail("version", fmt::format("version {} is not supported (this build reads 1)", doc["version"].dump()));
    if (!doc.contains("resources") || !doc["resources"].is_array()) fail("resources", "required array is missing");
    ResourceCatalogue c;
    c.source = source;
    if (doc.contains("provenance")) c.provenance = doc["provenance"];
    std::set<std::string> names;
    const json& list = doc["resources"];
    for (std::size_t k = 0; k < list.size(); ++k) {
        const json& v = list[k];
        const std::string path = fmt::format("resources[{}]", k);
        if (!v.is_object()) fail(path, "expected an object");
        static const std::set<std::string> allowed{"name", "kind", "type", "max_opening", "gripping_force", "fingers",
                                                   "tip_type", "shape", "size_1", "size_2", "actuation", "assembly_type",
                                                   "preference", "cup_diameter"};
        for (const auto& [key, x] : v.items())
            if (!allowed.count(key)) fail(path + "." + key, "unknown field");
        Resource r;
        if (!v.contains("name") || !v["name"].is_string() || v["name"].get<std::string>().empty())
            fail(path + ".name", "required non-empty string");
        r.name = v["name"];
        if (!names.insert(r.name).second) fail(path + ".name", fmt::format("duplicate resource name '{}'", r.name));
        const std::string kind = v.contains("kind") ? string_field(v["kind"], source, path + ".kind", 40) : std::string();
        if (kind == "gripper") r.kind = ResourceKind::Gripper;
        else if (kind == "tool") r.kind = ResourceKind::Tool;
        else fail(path + ".kind", fmt::format("'{}' is not gripper or tool", kind));
        if (v.contains("type")) {
            if (!v["type"].is_string()) fail(path + ".type", "expected a string");
            r.type = v["type"].get<std::string>();
        }
        for (const auto& f : number_fields) {
            if (!v.contains(f.key)) continue;
            const json& x = v[f.key];
            r.*f.member = number_field(x, source, path + "." + f.key, 0, 1e9);
        }
        for (const auto& f : text_fields) {
            if (!v.contains(f.key)) continue;
            r.*f.member = string_field(v[f.key], source, path + "." + f.key, 200);
        }
        if (v.contains("fingers")) {
            r.fingers = static_cast<int>(integer_field(v["fingers"], source, path + ".fingers", is_vacuum(r) ? 0 : 1, 10));
        }
        // A gripper is either mechanical (fingers) or vacuum (a cup): an entry that is neither
        // would never be chosen by any rule, so it is refused here.
        if (is_vacuum(r)) {
            if (r.fingers.value_or(0) != 0) fail(path + ".fingers", "a vacuum gripper has no fingers (leave it out, or 0)");
            r.fingers = 0;
            if (!r.cup_diameter || *r.cup_diameter <= 0) fail(path + ".cup_diameter", "a vacuum gripper needs its cup diameter in mm");
            if (r.tip_type != "suction_cup" && r.tip_type != "bellows_cup")
                fail(path + ".tip_type", fmt::format("a vacuum gripper's tip_type is suction_cup (flat faces) or bellows_cup "
                                                     "(spherical parts), got '{}'", r.tip_type.value_or("")));
        } else if (r.kind == ResourceKind::Gripper) {
            if (!r.fingers) fail(path + ".fingers", "a gripper needs its finger count (or \"type\": \"vacuum\" and a cup_diameter)");
            if (r.cup_diameter) fail(path + ".cup_diameter", "only a vacuum gripper (\"type\": \"vacuum\") has a cup diameter");
            if (r.tip_type == "suction_cup" || r.tip_type == "bellows_cup")
                fail(path + ".tip_type", fmt::format("'{}' is a vacuum cup: give the gripper \"type\": \"vacuum\"", *r.tip_type));
        }
        if (v.contains("preference")) {
            r.preference = static_cast<int>(integer_field(v["preference"], source, path + ".preference", -1000000, 1000000));
        }
        c.resources.push_back(std::move(r));
    }
    return c;
}

ResourceCatalogue read_catalogue_file(const std::string& path) { return parse_catalogue(read_text_file(path), path); }

json resource_to_json(const Resource& r) {
    json j;
    j["name"] = r.name;
    j["kind"] = std::string(to_string(r.kind));
    if (!r.type.empty()) j["type"] = r.type;
    for (const auto& f : number_fields)
        if (r.*f.member) j[f.key] = *(r.*f.member);
    for (const auto& f : text_fields)
        if (r.*f.member) j[f.key] = *(r.*f.member);
    if (r.fingers) j["fingers"] = *r.fingers;
    if (r.preference) j["preference"] = *r.preference;
    return j;
}

json catalogue_to_json(const ResourceCatalogue& c) {
    json j;
    j["format"] = "asmplan-resources";
    j["version"] = 1;
    json list = json::array();
    for (const auto& r : c.resources) list.push_back(resource_to_json(r));
    j["resources"] = list;
    if (!c.provenance.empty()) j["provenance"] = c.provenance;
    return j;
}

}  // namespace asmplan
