#include "io/resource_json.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <set>

#include "io/file.hpp"
#include "io/product_json.hpp"
#include "model/errors.hpp"

namespace asmplan {

using nlohmann::json;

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
                                                   "preference"};
        for (const auto& [key, x] : v.items())
            if (!allowed.count(key)) fail(path + "." + key, "unknown field");
        Resource r;
        if (!v.contains("name") || !v["name"].is_string() || v["name"].get<std::string>().empty())
            fail(path + ".name", "required non-empty string");
        r.name = v["name"];
        if (!names.insert(r.name).second) fail(path + ".name", fmt::format("duplicate resource name '{}'", r.name));
        const std::string kind = v.value("kind", "");
        if (kind == "gripper") r.kind = ResourceKind::Gripper;
        else if (kind == "tool") r.kind = ResourceKind::Tool;
        else fail(path + ".kind", fmt::format("'{}' is not gripper or tool", kind));
        auto text_field = [&](const char* key, std::optional<std::string>& out) {
            if (!v.contains(key)) return;
            if (!v[key].is_string()) fail(path + "." + key, "expected a string");
            out = v[key].get<std::string>();
        };
        auto number = [&](const char* key, std::optional<double>& out) {
            if (!v.contains(key)) return;
            if (!v[key].is_number() || v[key].get<double>() < 0) fail(path + "." + key, fmt::format("expected a number >= 0, got {}", v[key].dump()));
            out = v[key].get<double>();
        };
        std::optional<std::string> type;
        text_field("type", type);
        r.type = type.value_or("");
        number("max_opening", r.max_opening);
        number("gripping_force", r.gripping_force);
        if (v.contains("fingers")) {
            if (!v["fingers"].is_number_integer() || v["fingers"].get<long long>() < 1 || v["fingers"].get<long long>() > 10)
                fail(path + ".fingers", fmt::format("expected 1 to 10 fingers, got {}", v["fingers"].dump()));
            r.fingers = v["fingers"].get<int>();
        }
        if (v.contains("preference")) {
            if (!v["preference"].is_number_integer() || std::llabs(v["preference"].get<long long>()) > 1000000)
                fail(path + ".preference", fmt::format("expected an integer within +-1000000, got {}", v["preference"].dump()));
            r.preference = v["preference"].get<int>();
        }
        text_field("tip_type", r.tip_type);
        text_field("shape", r.shape);
        number("size_1", r.size_1);
        number("size_2", r.size_2);
        text_field("actuation", r.actuation);
        text_field("assembly_type", r.assembly_type);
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
    auto put = [&](const char* key, const auto& value) {
        if (value) j[key] = *value;
    };
    put("max_opening", r.max_opening);
    put("gripping_force", r.gripping_force);
    put("fingers", r.fingers);
    put("tip_type", r.tip_type);
    put("shape", r.shape);
    put("size_1", r.size_1);
    put("size_2", r.size_2);
    put("actuation", r.actuation);
    put("assembly_type", r.assembly_type);
    put("preference", r.preference);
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
