// SPDX-License-Identifier: Apache-2.0
#include "taskplan/tool_frames.hpp"

#include <fmt/format.h>

#include "kinematics/kinematics.hpp"
#include "util/errors.hpp"

namespace asmplan {

Pose tool_centre_point(const Workcell& cell, const std::string& tool) {
    if (tool.empty()) return {0, 0, 0, 0, 0, 0};
    if (const Pose* p = cell.tool_centre(tool)) return *p;
    if (cell.arm)
        throw ValidationError(fmt::format(
            "{}: tool_changer.tcp: no tool centre point for tool '{}' (give it one, or a default \"*\"): with robot.arm every "
            "target is the pose of the held tool's centre point and the {}'s joints are solved for the flange through it",
            cell.source, tool, cell.arm->name));
    return {0, 0, 0, 0, 0, 0};
}

Pose tool_pose(const Pose& flange, const Pose& tcp) { return pose_of(compose(frame_of(flange), frame_of(tcp))); }

Pose flange_pose(const Pose& target, const Pose& tcp) { return pose_of(compose(frame_of(target), inverse(frame_of(tcp)))); }

Frame3 frame_of(const Pose& p) { return frame_from_xyzrpy({p.x, p.y, p.z, p.rx, p.ry, p.rz}); }

Pose pose_of(const Frame3& f) {
    const auto x = xyzrpy_from_frame(f);
    return {x[0], x[1], x[2], x[3], x[4], x[5]};
}

Frame3 compose(const Frame3& a, const Frame3& b) {
    Frame3 out;
    for (std::size_t i = 0; i < 3; ++i) {
        out.p[i] = a.p[i];
        for (std::size_t k = 0; k < 3; ++k) out.p[i] += a.r[3 * i + k] * b.p[k];
        for (std::size_t j = 0; j < 3; ++j) {
            double s = 0;
            for (std::size_t k = 0; k < 3; ++k) s += a.r[3 * i + k] * b.r[3 * k + j];
            out.r[3 * i + j] = s;
        }
    }
    return out;
}

Frame3 inverse(const Frame3& f) {
    Frame3 out;
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) out.r[3 * i + j] = f.r[3 * j + i];
    for (std::size_t i = 0; i < 3; ++i) {
        out.p[i] = 0;
        for (std::size_t k = 0; k < 3; ++k) out.p[i] -= out.r[3 * i + k] * f.p[k];
    }
    return out;
}

}  // namespace asmplan
