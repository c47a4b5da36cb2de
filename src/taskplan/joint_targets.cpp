// SPDX-License-Identifier: Apache-2.0
#include "taskplan/joint_targets.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "util/errors.hpp"
#include "taskplan/tool_frames.hpp"

namespace asmplan {

namespace {

// A straight move is checked every this many mm: a joint that turns more than max_jump_deg
// between two checks means the arm would swing through another configuration on the way.
constexpr double path_step_mm = 10.0;
constexpr double max_jump_deg = 20.0;
// Below this manipulability (positions in metres) the arm is at a singularity: a straight
// move there asks for unbounded joint speeds.
constexpr double singular = 1e-5;

// "step 5, part 9, task 55 'move-above' at rack:9 (the part's rack slot)".
std::string where(const Motion& m, const TaskPlan& plan) {
    std::string part, target;
    for (const Task& t : plan.tasks) {
        if (t.n != m.task_n) continue;
        if (t.part) part = fmt::format(", part {}", t.part);
        if (!t.target.empty()) {
            target = " at " + t.target;
            if (t.target.rfind("rack:", 0) == 0) target += " (the part's rack slot)";
            else if (t.target.rfind("changer:", 0) == 0) target += " (the tool's changer slot)";
        }
    }
    return fmt::format("step {}{}, task {} '{}'{}", m.step, part, m.task_n, m.task, target);
}

std::string point(const Pose& p) { return fmt::format("({:.1f}, {:.1f}, {:.1f}; {:.1f}, {:.1f}, {:.1f})", p.x, p.y, p.z, p.rx, p.ry, p.rz); }

}  // namespace

JointAngles safe_point_joints(const Workcell& cell) {
    const IkSolution home = inverse_kinematics(*cell.arm, frame_of(cell.safe_point), JointAngles{});
    if (!home.joints)
        throw ValidationError(fmt::format("{}: safe_point {} is out of reach of the {}: {}", cell.source, point(cell.safe_point),
                                          cell.arm->name, home.failure));
    return *home.joints;
}

void solve_joint_targets(MotionProgram& program, const TaskPlan& plan, const Workcell& cell) {
    if (!cell.arm) return;
    const RobotArm& arm = *cell.arm;
    // Every program starts at the safe point.
    JointAngles at = safe_point_joints(cell);
    Pose at_pose = cell.safe_point;
    // The time the slowest axis needs for the turn from `from` to `to` at its top speed.
    auto turn_s = [&](const JointAngles& from, const JointAngles& to) {
        double s = 0;
        for (std::size_t a = 0; a < static_cast<std::size_t>(robot_axes); ++a)
            s = std::max(s, std::abs(to[a] - from[a]) / arm.joints[a].max_speed_deg_s);
        return s;
    };
    for (Motion& m : program.motions) {
        if (m.kind != Motion::Kind::MoveJoint && m.kind != Motion::Kind::MoveLinear) continue;
        // The target is the held tool's centre point; the arm is solved for its flange.
        const Pose tcp = tool_centre_point(cell, m.tool);
        auto flange_frame = [&](const Pose& tool_target) { return frame_of(flange_pose(tool_target, tcp)); };
        if (m.kind == Motion::Kind::MoveLinear) {
            if (m.from) at_pose = *m.from;
            // Along the straight line, in small steps, each solved from the last.
            const double length = std::hypot(m.target.x - at_pose.x, m.target.y - at_pose.y, m.target.z - at_pose.z);
            const int steps = std::max(1, static_cast<int>(std::ceil(length / path_step_mm)));
            for (int k = 1; k < steps; ++k) {
                const double f = static_cast<double>(k) / steps;
                Pose p = m.target;
                p.x = at_pose.x + f * (m.target.x - at_pose.x);
                p.y = at_pose.y + f * (m.target.y - at_pose.y);
                p.z = at_pose.z + f * (m.target.z - at_pose.z);
                const IkSolution s = inverse_kinematics(arm, flange_frame(p), at);
                if (!s.joints)
                    throw ValidationError(fmt::format("{}: {}: the straight move to {} leaves the {}'s reach at {}: {}", cell.source,
                                                      where(m, plan), point(m.target), arm.name, point(p), s.failure));
                for (int a = 0; a < robot_axes; ++a) {
                    if (std::abs((*s.joints)[static_cast<std::size_t>(a)] - at[static_cast<std::size_t>(a)]) > max_jump_deg)
                        throw ValidationError(fmt::format(
                            "{}: {}: the straight move to {} needs joint {} to swing {:.0f} deg within {:.0f} mm near {} "
                            "(a singularity or a change of configuration on the way)",
                            cell.source, where(m, plan), point(m.target), arm.joints[static_cast<std::size_t>(a)].name,
                            std::abs((*s.joints)[static_cast<std::size_t>(a)] - at[static_cast<std::size_t>(a)]), path_step_mm, point(p)));
                }
                if (manipulability(arm, *s.joints) < singular)
                    throw ValidationError(fmt::format("{}: {}: the straight move to {} passes a singularity of the {} near {}",
                                                      cell.source, where(m, plan), point(m.target), arm.name, point(p)));
                m.path_joint_s += turn_s(at, *s.joints);
                at = *s.joints;
            }
        }
        const IkSolution s = inverse_kinematics(arm, flange_frame(m.target), at);
        if (!s.joints)
            throw ValidationError(fmt::format("{}: {}: the target {} is out of reach of the {}: {}", cell.source, where(m, plan),
                                              point(m.target), arm.name, s.failure));
        if (m.kind == Motion::Kind::MoveLinear) m.path_joint_s += turn_s(at, *s.joints);
        m.joints = s.joints;
        at = *s.joints;
        at_pose = m.target;
    }
}

}  // namespace asmplan
