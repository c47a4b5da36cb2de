// SPDX-License-Identifier: Apache-2.0
// The independent audit of a planned program (issue 30): the product planned with every motion
// checked and re-planned around what it hits, then the program as it will be written checked
// again far more densely (1 mm of the tool's centre point, 0.5° of each joint) with the same
// shapes (the part carried and the parts in the fixture included), and every target compared
// with forward kinematics of its joints times the tool frame.
#pragma once

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "collision/motion_check.hpp"
#include "planning/planner.hpp"
#include "taskplan/tool_frames.hpp"

namespace asmplan::testing {

struct AuditedPlan {
    std::size_t moves = 0;
    std::size_t detours = 0;
};

inline AuditedPlan audit_planned_program(const Product& product, const Workcell& cell,
                                         std::shared_ptr<const CadAssembly> geometry = nullptr) {
    PlanRequest request;
    request.program.workcell = cell;
    request.program.geometry = std::move(geometry);
    request.program.date = "2026/01/01 00:00";
    request.program.check_collisions = true;
    const PlanResult plan = asmplan::plan(product, request);
    const Execution& e = plan.execution;
    const MotionCheck audit = check_motions(e.motions, cell, {1.0, 0.5, 0.0}, &e.shapes);
    EXPECT_TRUE(audit.collisions.empty()) << cell.source << ": " << audit.collisions.size() << " collisions, the first "
                                          << (audit.collisions.empty() ? "" : describe(audit.collisions.front()));
    EXPECT_GE(audit.samples, e.collisions->samples);
    for (const Motion& m : e.motions.motions) {
        if (m.kind != Motion::Kind::MoveJoint && m.kind != Motion::Kind::MoveLinear) continue;
        const auto x = xyzrpy_from_frame(forward_kinematics(*cell.arm, *m.joints));
        const Pose tool = tool_pose(Pose{x[0], x[1], x[2], x[3], x[4], x[5]}, tool_centre_point(cell, m.tool));
        const auto [mm, deg] =
            frame_distance(frame_from_xyzrpy({tool.x, tool.y, tool.z, tool.rx, tool.ry, tool.rz}),
                           frame_from_xyzrpy({m.target.x, m.target.y, m.target.z, m.target.rx, m.target.ry, m.target.rz}));
        EXPECT_LT(mm, 0.01) << cell.source << ": step " << m.step << " task " << m.task_n << " '" << m.task << "'";
        EXPECT_LT(deg, 1e-4) << cell.source << ": step " << m.step << " task " << m.task_n << " '" << m.task << "'";
    }
    return {audit.moves, e.detours.size()};
}

}  // namespace asmplan::testing
