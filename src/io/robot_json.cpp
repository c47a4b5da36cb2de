// SPDX-License-Identifier: Apache-2.0
#include "io/robot_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "util/file.hpp"
#include "util/json_fields.hpp"
#include "io/product_json.hpp"
#include "util/errors.hpp"
#include "util/data_paths.hpp"

namespace asmplan {

using nlohmann::json;

namespace {

std::array<double, 3> triple(const json& obj, const std::string& key, const std::string& source, const std::string& path,
                             double low, double high) {
    if (!obj.contains(key)) field_error(source, path + key, "missing");
    const json& v = obj[key];
    if (!v.is_array() || v.size() != 3) field_error(source, path + key, fmt::format("expected three numbers, got {}", excerpt(v)));
    std::array<double, 3> out{};
    for (std::size_t k = 0; k < 3; ++k) out[k] = number_field(v[k], source, fmt::format("{}{}[{}]", path, key, k), low, high);
    return out;
}

void only(const json& obj, const std::vector<std::string>& allowed, const std::string& source, const std::string& path) {
    for (const auto& [key, value] : obj.items()) {
        (void)value;
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) field_error(source, path + key, "unknown field");
    }
}

// The links' capsules: at most a few per link, each with a positive radius; the pairs a
// self-collision check leaves out, each two links apart or more and listed once.
void parse_collision(const json& c, const std::string& source, RobotArm& r) {
    if (!c.is_object()) field_error(source, "collision", "expected {capsules, unchecked_pairs, provenance}");
    only(c, {"capsules", "unchecked_pairs", "provenance"}, source, "collision.");
    if (!c.contains("provenance") || !c["provenance"].is_string() || c["provenance"].get<std::string>().empty())
        field_error(source, "collision.provenance", "missing: say what the shapes were fitted to");
    if (!c.contains("capsules") || !c["capsules"].is_array() || c["capsules"].empty())
        field_error(source, "collision.capsules", "expected an array of {link, from, to, radius}");
    std::array<bool, robot_axes + 1> has{};
    for (std::size_t k = 0; k < c["capsules"].size(); ++k) {
        const json& e = c["capsules"][k];
        const std::string path = fmt::format("collision.capsules[{}].", k);
        if (!e.is_object()) field_error(source, fmt::format("collision.capsules[{}]", k), "expected an object");
        only(e, {"link", "from", "to", "radius"}, source, path);
        if (!e.contains("link")) field_error(source, path + "link", "missing");
        LinkCapsule capsule;
        capsule.link = static_cast<int>(integer_field(e["link"], source, path + "link", 0, robot_axes));
        capsule.from = triple(e, "from", source, path, -1e4, 1e4);
        capsule.to = triple(e, "to", source, path, -1e4, 1e4);
        if (!e.contains("radius")) field_error(source, path + "radius", "missing");
        capsule.radius = number_field(e["radius"], source, path + "radius", 0.1, 5e3);
        has[static_cast<std::size_t>(capsule.link)] = true;
        r.collision_capsules.push_back(capsule);
    }
    for (int link = 0; link <= robot_axes; ++link)
        if (!has[static_cast<std::size_t>(link)])
            field_error(source, "collision.capsules",
                        fmt::format("link {} has no capsule (every link 0..{} needs one)", link, robot_axes));
    if (!c.contains("unchecked_pairs")) return;
    if (!c["unchecked_pairs"].is_array()) field_error(source, "collision.unchecked_pairs", "expected an array of [link, link]");
    for (std::size_t k = 0; k < c["unchecked_pairs"].size(); ++k) {
        const json& e = c["unchecked_pairs"][k];
        const std::string path = fmt::format("collision.unchecked_pairs[{}]", k);
        if (!e.is_array() || e.size() != 2) field_error(source, path, "expected [link, link]");
        int a = static_cast<int>(integer_field(e[0], source, path + "[0]", 0, robot_axes));
        int b = static_cast<int>(integer_field(e[1], source, path + "[1]", 0, robot_axes));
        if (a > b) std::swap(a, b);
        if (b - a < 2) field_error(source, path, "adjacent links (or a link with itself) are never checked: leave the pair out");
        if (std::find(r.unchecked_pairs.begin(), r.unchecked_pairs.end(), std::pair{a, b}) != r.unchecked_pairs.end())
            field_error(source, path, "listed twice");
        r.unchecked_pairs.emplace_back(a, b);
    }
}

}  // namespace

RobotArm parse_robot(const std::string& text, const std::string& source) {
    const json doc = parse_json_text(text, source);
    if (!doc.is_object()) field_error(source, "(top level)", "expected an object");
    only(doc,
         {"format", "version", "name", "controller", "dialects", "units", "base_frame", "joints", "flange", "reference_poses",
          "collision", "provenance"},
         source, "");
    if (doc.contains("format") && doc["format"] != "asmplan-robot") field_error(source, "format", "expected 'asmplan-robot'");
    if (doc.contains("version") && integer_field(doc["version"], source, "version", 1, 1) != 1) field_error(source, "version", "expected 1");
    RobotArm r;
    r.source = source;
    r.name = doc.contains("name") ? string_field(doc["name"], source, "name", 200) : std::string("robot");
    if (doc.contains("controller")) r.controller = string_field(doc["controller"], source, "controller", 200);
    if (doc.contains("dialects")) {
        if (!doc["dialects"].is_array()) field_error(source, "dialects", "expected an array of names");
        for (std::size_t k = 0; k < doc["dialects"].size(); ++k)
            r.dialects.push_back(string_field(doc["dialects"][k], source, fmt::format("dialects[{}]", k), 40));
    }
    if (!doc.contains("joints") || !doc["joints"].is_array() || doc["joints"].size() != robot_axes)
        field_error(source, "joints", fmt::format("expected an array of {} joints", robot_axes));
    for (std::size_t k = 0; k < static_cast<std::size_t>(robot_axes); ++k) {
        const json& j = doc["joints"][k];
        const std::string path = fmt::format("joints[{}].", k);
        if (!j.is_object()) field_error(source, fmt::format("joints[{}]", k), "expected an object");
        only(j, {"name", "origin_xyz", "origin_rpy", "axis", "limits_deg", "max_speed_deg_s", "max_accel_deg_s2"}, source, path);
        RobotJoint& joint = r.joints[k];
        joint.name = j.contains("name") ? string_field(j["name"], source, path + "name", 40) : fmt::format("J{}", k + 1);
        joint.origin_xyz = triple(j, "origin_xyz", source, path, -1e4, 1e4);
        joint.origin_rpy = j.contains("origin_rpy") ? triple(j, "origin_rpy", source, path, -360, 360) : std::array<double, 3>{0, 0, 0};
        joint.axis = triple(j, "axis", source, path, -1, 1);
        const double norm = std::hypot(joint.axis[0], joint.axis[1], joint.axis[2]);
        if (std::abs(norm - 1) > 1e-6) field_error(source, path + "axis", fmt::format("must be a unit vector (its length is {:.6g})", norm));
        if (!j.contains("limits_deg") || !j["limits_deg"].is_array() || j["limits_deg"].size() != 2)
            field_error(source, path + "limits_deg", "expected [lower, upper]");
        joint.lower_deg = number_field(j["limits_deg"][0], source, path + "limits_deg[0]", -720, 720);
        joint.upper_deg = number_field(j["limits_deg"][1], source, path + "limits_deg[1]", -720, 720);
        if (!(joint.lower_deg < joint.upper_deg)) field_error(source, path + "limits_deg", "the lower limit must be below the upper");
        if (!j.contains("max_speed_deg_s")) field_error(source, path + "max_speed_deg_s", "missing");
        joint.max_speed_deg_s = number_field(j["max_speed_deg_s"], source, path + "max_speed_deg_s", 1e-3, 1e5);
        if (!j.contains("max_accel_deg_s2")) field_error(source, path + "max_accel_deg_s2", "missing");
        joint.max_accel_deg_s2 = number_field(j["max_accel_deg_s2"], source, path + "max_accel_deg_s2", 1e-3, 1e6);
    }
    if (!doc.contains("flange") || !doc["flange"].is_object()) field_error(source, "flange", "expected {origin_xyz, origin_rpy}");
    only(doc["flange"], {"origin_xyz", "origin_rpy"}, source, "flange.");
    r.flange_xyz = triple(doc["flange"], "origin_xyz", source, "flange.", -1e4, 1e4);
    r.flange_rpy = doc["flange"].contains("origin_rpy") ? triple(doc["flange"], "origin_rpy", source, "flange.", -360, 360)
                                                          : std::array<double, 3>{0, 0, 0};
    if (doc.contains("reference_poses")) {
        if (!doc["reference_poses"].is_array()) field_error(source, "reference_poses", "expected an array");
        for (std::size_t k = 0; k < doc["reference_poses"].size(); ++k) {
            const json& p = doc["reference_poses"][k];
            const std::string path = fmt::format("reference_poses[{}].", k);
            if (!p.is_object()) field_error(source, fmt::format("reference_poses[{}]", k), "expected an object");
            only(p, {"joints_deg", "flange_xyz", "from"}, source, path);
            ReferencePose ref;
            if (!p.contains("joints_deg") || !p["joints_deg"].is_array() || p["joints_deg"].size() != robot_axes)
                field_error(source, path + "joints_deg", fmt::format("expected {} angles", robot_axes));
            for (std::size_t a = 0; a < static_cast<std::size_t>(robot_axes); ++a)
                ref.joints_deg[a] = number_field(p["joints_deg"][a], source, fmt::format("{}joints_deg[{}]", path, a), -720, 720);
            ref.flange_xyz = triple(p, "flange_xyz", source, path, -1e5, 1e5);
            if (p.contains("from")) ref.from = string_field(p["from"], source, path + "from");
            r.reference_poses.push_back(ref);
        }
    }
    if (doc.contains("collision")) parse_collision(doc["collision"], source, r);
    if (doc.contains("provenance")) r.provenance = doc["provenance"];
    return r;
}

RobotArm read_robot_file(const std::string& path) { return parse_robot(read_text_file(path), path); }

RobotArm bundled_robot(const std::string& stem) {
    const bool plain = !stem.empty() && std::all_of(stem.begin(), stem.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    });
    if (!plain) throw UsageError(fmt::format("robot '{}': a bundled robot's name is lowercase letters, digits and _", stem));
    return read_robot_file(default_data_dir() + "/robots/" + stem + ".json");
}

}  // namespace asmplan
