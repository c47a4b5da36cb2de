// SPDX-License-Identifier: Apache-2.0
// Planning joint moves around obstacles (collision/joint_path_planner.hpp, collision/detours.hpp):
// a box put where a joint move's arm passes halfway is gone around, for every bundled arm, and a
// dense audit independent of the planner's own sampling (plain joint-space steps of 0.5°) finds
// every pose of the path clear; the same seed gives the same path; a start that collides and a
// budget that runs out are failures that say why. At the program's level, the bundled cell with a
// pillar between the rack and the fixture: its straight joint moves hit the pillar, the planned
// program clears it at 0.5° and 1 mm, every via point is where its joints put the tool, and the
// written program carries the via points.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "collision/detours.hpp"
#include "collision/joint_path_planner.hpp"
#include "io/product_json.hpp"
#include "io/workcell_json.hpp"
#include "planning/planner.hpp"
#include "planning/sources.hpp"
#include "taskplan/tool_frames.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

Workcell bundled_cell(const std::string& name) {
    return read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/" + name + ".json");
}

JointAngles home_of(const Workcell& cell) {
    const Pose& s = cell.safe_point;
    return *inverse_kinematics(*cell.arm, frame_from_xyzrpy({s.x, s.y, s.z, s.rx, s.ry, s.rz}), JointAngles{}).joints;
}

// Every pose on the joint-space line from a to b at steps of at most 0.5° of any joint.
std::vector<JointAngles> dense_line(const JointAngles& a, const JointAngles& b) {
    double widest = 0;
    for (std::size_t k = 0; k < a.size(); ++k) widest = std::max(widest, std::abs(b[k] - a[k]));
    const int steps = std::max(1, static_cast<int>(std::ceil(widest / 0.5)));
    std::vector<JointAngles> out;
    for (int i = 0; i <= steps; ++i) {
        JointAngles q{};
        for (std::size_t k = 0; k < q.size(); ++k) q[k] = a[k] + (b[k] - a[k]) * i / steps;
        out.push_back(q);
    }
    return out;
}

// The first contact on the path from `from` through `via` to `to`, or "" when it is clear.
std::string first_contact(const CellWorld& world, const JointAngles& from, const std::vector<JointAngles>& via,
                          const JointAngles& to, const std::string& tool) {
    std::vector<JointAngles> corners{from};
    corners.insert(corners.end(), via.begin(), via.end());
    corners.push_back(to);
    for (std::size_t k = 1; k < corners.size(); ++k)
        for (const JointAngles& q : dense_line(corners[k - 1], corners[k]))
            if (const auto c = world.contacts(q, tool); !c.empty()) return c.front().body + " hits " + c.front().obstacle;
    return "";
}

// The cell with a cube of `side` mm where the flange is at the arm's home, and a move through
// it: joint 1 turned 50° either way from home, so the ends are clear and the middle is not.
struct BlockedMove {
    Workcell cell;
    JointAngles from{}, to{};
};

BlockedMove blocked_move(const std::string& name, double side = 80) {
    BlockedMove b{bundled_cell(name), {}, {}};
    const JointAngles home = home_of(b.cell);
    const auto flange = forward_kinematics(*b.cell.arm, home).p;
    b.cell.scene.push_back({"block", "obstacle", Pose{flange[0], flange[1], flange[2], 0, 0, 0}, {side, side, side}});
    b.from = home;
    b.to = home;
    b.from[0] += 50;
    b.to[0] -= 50;
    return b;
}

TEST(JointPathPlanner, GoesAroundABoxOnTheStraightJointMoveForEveryArm) {
    for (const char* name : {"punching_machine", "punching_machine_kr6", "punching_machine_ur5e"}) {
        SCOPED_TRACE(name);
        const BlockedMove b = blocked_move(name);
        const CellWorld world(b.cell);
        ASSERT_EQ(first_contact(world, b.from, {}, b.from, ""), "");
        ASSERT_EQ(first_contact(world, b.to, {}, b.to, ""), "");
        const std::string straight = first_contact(world, b.from, {}, b.to, "");
        ASSERT_NE(straight.find("scene box 'block' (obstacle)"), std::string::npos) << straight;
        const JointPath path = plan_joint_path(world, *b.cell.arm, b.from, b.to, Pose{}, "");
        ASSERT_TRUE(path.found) << path.failure;
        EXPECT_FALSE(path.via.empty());
        EXPECT_EQ(first_contact(world, b.from, path.via, b.to, ""), "");
        for (const JointAngles& q : path.via)
            for (std::size_t k = 0; k < q.size(); ++k) {
                EXPECT_GE(q[k], b.cell.arm->joints[k].lower_deg);
                EXPECT_LE(q[k], b.cell.arm->joints[k].upper_deg);
            }
    }
}

TEST(JointPathPlanner, TheSameSeedGivesTheSamePath) {
    const BlockedMove b = blocked_move("punching_machine");
    const CellWorld world(b.cell);
    JointPathOptions options;
    options.seed = 7;
    const JointPath first = plan_joint_path(world, *b.cell.arm, b.from, b.to, Pose{}, "", options);
    const JointPath again = plan_joint_path(world, *b.cell.arm, b.from, b.to, Pose{}, "", options);
    ASSERT_TRUE(first.found) << first.failure;
    EXPECT_EQ(first.via, again.via);
    EXPECT_EQ(first.iterations, again.iterations);
    EXPECT_EQ(first.poses_checked, again.poses_checked);
}

TEST(JointPathPlanner, AStartThatCollidesOrABudgetThatRunsOutIsAFailureThatSaysWhy) {
    const BlockedMove b = blocked_move("punching_machine");
    const CellWorld world(b.cell);
    const JointAngles home = home_of(b.cell);
    const JointPath inside = plan_joint_path(world, *b.cell.arm, home, b.to, Pose{}, "");
    EXPECT_FALSE(inside.found);
    EXPECT_NE(inside.failure.find("start itself collides"), std::string::npos) << inside.failure;
    EXPECT_EQ(inside.blocking.obstacle, "scene box 'block' (obstacle)");
    JointPathOptions options;
    options.max_iterations = 0;
    const JointPath hurried = plan_joint_path(world, *b.cell.arm, b.from, b.to, Pose{}, "", options);
    EXPECT_FALSE(hurried.found);
    EXPECT_NE(hurried.failure.find("within 0 iterations"), std::string::npos) << hurried.failure;
}

struct ObstacleCellPlan {
    Problem problem;
    std::vector<int> sequence;
    ProgramRequest request;
};

ObstacleCellPlan obstacle_cell_plan() {
    const Product product = read_product_file(testing::product_path("punching_machine"));
    PlanRequest plan_request;
    plan_request.program.workcell = bundled_cell("punching_machine_obstacle");
    plan_request.program.date = "2026/01/01 00:00";
    const PlanResult p = asmplan::plan(product, plan_request);
    return {p.problem, p.solve.result.best, plan_request.program};
}

TEST(Detours, TheObstacleCellsStraightMovesHitThePillarAndThePlannedProgramClearsIt) {
    ObstacleCellPlan o = obstacle_cell_plan();
    const Workcell& cell = o.request.workcell;
    const Execution unchecked = execute_sequence(o.problem, o.sequence, o.request);
    const MotionCheck before = check_motions(unchecked.motions, cell);
    ASSERT_TRUE(std::any_of(before.collisions.begin(), before.collisions.end(),
                            [](const MotionCollision& c) { return c.contact.obstacle == "scene box 'pillar' (obstacle)"; }));

    o.request.check_collisions = true;
    const Execution e = execute_sequence(o.problem, o.sequence, o.request);
    ASSERT_FALSE(e.detours.empty());
    EXPECT_TRUE(std::any_of(e.detours.begin(), e.detours.end(),
                            [](const Detour& d) { return d.avoided.obstacle == "scene box 'pillar' (obstacle)"; }));
    // The audit: the program as it will be written, at 1 mm of the tool and 0.5° of the joints.
    const MotionCheck audit = check_motions(e.motions, cell, {1.0, 0.5, 0.0});
    EXPECT_TRUE(audit.collisions.empty()) << (audit.collisions.empty() ? "" : describe(audit.collisions.front()));

    std::size_t via = 0, planned_via = 0;
    for (const Detour& d : e.detours) planned_via += d.via_points;
    for (const Motion& m : e.motions.motions) {
        if (!m.via) continue;
        ++via;
        // Forward kinematics of the via point's joints times the tool frame is its target.
        const Pose tcp = tool_centre_point(cell, m.tool);
        const auto x = xyzrpy_from_frame(forward_kinematics(*cell.arm, *m.joints));
        const Pose tool = tool_pose(Pose{x[0], x[1], x[2], x[3], x[4], x[5]}, tcp);
        EXPECT_NEAR(std::hypot(tool.x - m.target.x, tool.y - m.target.y, tool.z - m.target.z), 0, 0.01);
    }
    EXPECT_EQ(via, planned_via);
    EXPECT_EQ(e.motions.motions.size(), unchecked.motions.motions.size() + via);

    // The written program stops at every via point: one MOVJ more for each.
    auto movj = [](const Execution& x) {
        std::size_t n = 0;
        for (const ProgramFile& f : x.files)
            for (std::size_t at = f.content.find("\nMOVJ "); at != std::string::npos; at = f.content.find("\nMOVJ ", at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(movj(e), movj(unchecked) + via);
    EXPECT_GT(e.cycle.total, unchecked.cycle.total);
}

}  // namespace
}  // namespace asmplan
