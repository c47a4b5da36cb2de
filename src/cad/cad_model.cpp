// SPDX-License-Identifier: Apache-2.0
// The CAD layer's plain data and names, with no CAD kernel behind them: what the report, the
// planning layer and a build without OpenCASCADE (ASMPLAN_WITH_CAD=OFF) share.
#include "cad/cad_import.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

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

}  // namespace asmplan
