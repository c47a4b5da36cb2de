// SPDX-License-Identifier: Apache-2.0
#include "robot/jbi_arm_check.hpp"

#include <fmt/format.h>

#include "kinematics/kinematics.hpp"
#include "util/errors.hpp"
#include "robot/yaskawa_type.hpp"
#include "taskplan/tool_frames.hpp"

namespace asmplan {

namespace {

// The tool centre point of tool file n in the cell.
Pose tool_of_number(const Workcell& cell, int n, const std::string& where) {
    if (n == 0) return {0, 0, 0, 0, 0, 0};
    for (const auto& [tool, number] : cell.tool_numbers)
        if (number == n) return tool_centre_point(cell, tool);
    if (const Pose* any = cell.tool_centre("*")) return *any;
    throw ValidationError(fmt::format("{}: ///TOOL {}: the workcell {} names no tool with that number (tool_changer.numbers) and "
                                      "gives no default tool centre point (tool_changer.tcp \"*\")",
                                      where, n, cell.source));
}

std::string fields(const std::array<int, 6>& t) { return fmt::format("{},{},{},{},{},{}", t[0], t[1], t[2], t[3], t[4], t[5]); }

}  // namespace

int check_jbi_against_arm(const JbiJob& job, const Workcell& cell, const std::string& source) {
    if (!cell.arm) throw ValidationError(fmt::format("{}: names no arm (robot.arm) to check the job's positions against", cell.source));
    const RobotArm& arm = *cell.arm;
    if (job.robot_pulse && !cell.pulses_per_degree)
        throw ValidationError(fmt::format("{}: gives no pulses per degree (robot.pulses_per_degree) to read the job's pulse positions",
                                          cell.source));
    if (!job.robot_pulse && job.robot_positions > 0 && job.frame != "ROBOT" && job.frame != "BASE")
        throw ValidationError(fmt::format("{}: its positions are in frame {}, a frame of the controller's that asmplan cannot check",
                                          source, job.frame));
    JointAngles at{};
    for (std::size_t k = 0; k < job.robot_values.size(); ++k) {
        const std::string where = fmt::format("{}: C{:05d}", source, k);
        const auto& v = job.robot_values[k];
        if (job.robot_pulse) {
            for (std::size_t a = 0; a < 6; ++a) {
                const double angle = v[a] / (*cell.pulses_per_degree)[a];
                const RobotJoint& j = arm.joints[a];
                if (angle < j.lower_deg - 1e-6 || angle > j.upper_deg + 1e-6)
                    throw ValidationError(fmt::format("{}: {} at {:.3f} deg is outside the {}'s limits [{:g}, {:g}]", where, j.name, angle,
                                                      arm.name, j.lower_deg, j.upper_deg));
                at[a] = angle;
            }
            continue;
        }
        const Pose target{v[0], v[1], v[2], v[3], v[4], v[5]};
        const Pose flange = flange_pose(target, tool_of_number(cell, job.robot_tool_numbers[k], where));
        const std::vector<JointAngles> solutions =
            inverse_kinematics_all(arm, frame_from_xyzrpy({flange.x, flange.y, flange.z, flange.rx, flange.ry, flange.rz}), at);
        if (solutions.empty())
            throw ValidationError(fmt::format("{}: the {} cannot reach it with tool {} within its joint limits", where, arm.name,
                                              job.robot_tool_numbers[k]));
        const std::array<int, 6>& written = job.robot_types[k];
        bool found = false;
        std::string types;
        for (const JointAngles& q : solutions) {
            const std::array<int, 6> type = yaskawa_type(arm, q).flags();
            if (type == written) {
                found = true;
                at = q;
                break;
            }
            if (types.size() < 200) types += (types.empty() ? "" : "; ") + fields(type);
        }
        if (!found)
            throw ValidationError(fmt::format("{}: ///RCONF {} is a configuration in which the {} cannot reach it (its solutions have {})",
                                              where, fields(written), arm.name, types));
    }
    return static_cast<int>(job.robot_values.size());
}

}  // namespace asmplan
