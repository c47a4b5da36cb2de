// SPDX-License-Identifier: Apache-2.0
// The CAD layer's plain data and names, with no CAD kernel behind them: what the report, the
// planning layer and a build without OpenCASCADE (ASMPLAN_WITH_CAD=OFF) share.
#include "cad/cad_import.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

namespace asmplan {

void Box3::add(const Vec3& p) {
    if (empty) {
        min = max = p;
        empty = false;
        return;
    }
    for (int a = 0; a < 3; ++a) {
        min[a] = std::min(min[a], p[a]);
        max[a] = std::max(max[a], p[a]);
    }
}

Box3 TriangleMesh::bounds() const {
    Box3 b;
    for (const Vec3& v : vertices) b.add(v);
    return b;
}

bool is_step_path(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".step" || ext == ".stp";
}

std::string_view to_string(SubassemblyLevel level) {
    switch (level) {
        case SubassemblyLevel::Top: return "top";
        case SubassemblyLevel::Lowest: return "lowest";
        case SubassemblyLevel::None: return "none";
    }
    return "top";
}

std::optional<SubassemblyLevel> parse_subassembly_level(std::string_view text) {
    if (text == "top") return SubassemblyLevel::Top;
    if (text == "lowest") return SubassemblyLevel::Lowest;
    if (text == "none") return SubassemblyLevel::None;
    return std::nullopt;
}

std::string_view to_string(OverlapKind kind) {
    switch (kind) {
        case OverlapKind::Thread: return "thread";
        case OverlapKind::PressFit: return "press fit";
        case OverlapKind::Contact: return "contact";
        case OverlapKind::Defect: return "defect";
    }
    return "defect";
}

std::string describe_decision(const Overlap& o) {
    switch (o.kind) {
        case OverlapKind::Thread:
        case OverlapKind::PressFit:
            return fmt::format("the shaft ({:.2f} mm) narrowed to the hole ({:.2f} mm): it slides along ({:.3g}, {:.3g}, {:.3g})",
                               2 * o.shaft_radius, 2 * o.hole_radius, o.axis[0] + 0.0, o.axis[1] + 0.0, o.axis[2] + 0.0);
        case OverlapKind::Contact: return fmt::format("taken as contact (at most {:.3f} mm thick)", o.depth);
        case OverlapKind::Defect:
            if (o.depth == 0) return "a modelling defect, one part through the other: they block neither way";
            return fmt::format("a modelling defect {:.3f} mm thick: swept with both parts shrunk by it", o.depth);
    }
    return "";
}

std::string describe_length_unit(double millimetres) {
    static const std::vector<std::pair<double, const char*>> named{{1, "millimetre"}, {10, "centimetre"}, {1000, "metre"},
                                                                   {25.4, "inch"},    {304.8, "foot"},    {1e-3, "micrometre"}};
    for (const auto& [size, name] : named) {
        if (std::abs(millimetres - size) > 1e-9 * size) continue;
        return size == 1 ? std::string(name) : fmt::format("{} ({:g} mm)", name, size);
    }
    return fmt::format("{:g} mm", millimetres);
}

const std::vector<std::string_view>& step_codepages() {
    static const std::vector<std::string_view> names{"utf8",      "cp1250",    "cp1251",    "cp1252",    "cp1253",    "cp1254",
                                                     "cp1255",    "cp1256",    "cp1257",    "cp1258",    "iso8859-1", "iso8859-2",
                                                     "iso8859-3", "iso8859-4", "iso8859-5", "iso8859-6", "iso8859-7", "iso8859-8",
                                                     "iso8859-9", "cp850",     "sjis",      "euc",       "gb"};
    return names;
}

std::optional<double> parse_length_unit(std::string_view text) {
    static const std::vector<std::pair<std::string_view, double>> named{{"mm", 1},      {"cm", 10},    {"m", 1000}, {"in", 25.4},
                                                                        {"inch", 25.4}, {"ft", 304.8}, {"um", 1e-3}};
    for (const auto& [name, size] : named)
        if (text == name) return size;
    return std::nullopt;
}

}  // namespace asmplan
