// SPDX-License-Identifier: Apache-2.0
#include "collision/detours.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "taskplan/tool_frames.hpp"
#include "util/hash.hpp"

namespace asmplan {

namespace {

std::string where(const Motion& m) {
    return fmt::format("step {}, task {} '{}'{}", m.step, m.task_n, m.task,
                       m.tool.empty() ? std::string() : " with '" + m.tool + "'");
}

}  // namespace

DetourOutcome plan_detours(MotionProgram& program, const Workcell& cell, const MotionCheck& check,
                           const JointPathOptions& options, const AssemblyShapes* shapes) {
    DetourOutcome out;
    if (check.collisions.empty()) return out;
    const CellWorld world(cell, options.steps.clearance_mm, shapes);
    const std::vector<MotionParts> parts = shapes ? motion_parts(program, cell, *shapes) : std::vector<MotionParts>{};
    const RobotArm& arm = *cell.arm;
    std::map<std::size_t, const MotionCollision*> first_contact;
    for (const MotionCollision& c : check.collisions) first_contact.emplace(c.motion, &c);
    // Back to front, so that inserting via points leaves the earlier indices as they were.
    for (auto it = first_contact.rbegin(); it != first_contact.rend(); ++it) {
        const std::size_t index = it->first;
        const Motion m = program.motions[index];
        const Contact& contact = it->second->contact;
        if (m.kind != Motion::Kind::MoveJoint) {
            out.failures.push_back(fmt::format("{}: {} hits {} on a straight move, which is not re-routed (its line is the task)",
                                               where(m), contact.body, contact.obstacle));
            continue;
        }
        JointPathOptions move_options = options;
        move_options.seed = fnv1a_64(fmt::format("{}:{}", options.seed, index));
        const Pose tcp = tool_centre_point(cell, m.tool);
        const JointPath path = plan_joint_path(world, arm, it->second->from, *m.joints, tcp, m.tool, move_options,
                                               parts.empty() ? nullptr : &parts[index]);
        out.poses_checked += path.poses_checked;
        if (!path.found) {
            out.failures.push_back(fmt::format("{}: {} hits {}; {}", where(m), contact.body, contact.obstacle, path.failure));
            continue;
        }
        std::vector<Motion> via;
        for (const JointAngles& q : path.via) {
            Motion v = m;
            v.via = true;
            v.joints = q;
            v.target = tool_pose(pose_of(forward_kinematics(arm, q)), tcp);
            v.from.reset();
            via.push_back(std::move(v));
        }
        program.motions.insert(program.motions.begin() + static_cast<std::ptrdiff_t>(index), via.begin(), via.end());
        out.detours.push_back({m.step, m.task_n, m.task, m.tool, contact, path.via.size(), path.iterations});
    }
    std::reverse(out.detours.begin(), out.detours.end());
    std::reverse(out.failures.begin(), out.failures.end());
    return out;
}

std::string describe(const Detour& d) {
    return fmt::format("step {}, task {} '{}'{}: around {} ({} hit it), {} via point{}", d.step, d.task_n, d.task,
                       d.tool.empty() ? std::string() : fmt::format(" with '{}'", d.tool), d.avoided.obstacle, d.avoided.body,
                       d.via_points, d.via_points == 1 ? "" : "s");
}

}  // namespace asmplan
