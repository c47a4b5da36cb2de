// SPDX-License-Identifier: Apache-2.0
// The bundled cells with a real arm (the Yaskawa GP7 of data/robots/): every target solved to
// joint angles that reach it, unreachable slots named with their step and part, and joint
// moves timed from the arm's own speeds, checked by hand.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "io/product_json.hpp"
#include "kinematics/kinematics.hpp"
#include "io/robot_json.hpp"
#include "io/workcell_json.hpp"
#include "util/errors.hpp"
#include "objective/metrics.hpp"
#include "solvers/operators.hpp"
#include "taskplan/cycle_time.hpp"
#include "taskplan/joint_targets.hpp"
#include "taskplan/motion.hpp"
#include "taskplan/task_plan.hpp"
#include "../support/frame_math.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

struct ArmCell {
    Product product;
    Problem pb;
    Workcell cell;
    std::vector<int> sequence;
    explicit ArmCell(const std::string& name) : product(read_product_file(testing::product_path(name))) {
        pb = compile_problem(product);
        cell = read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/" + name + ".json");
        cell.arm = bundled_robot("motoman_gp7");
        cell.arm_ref = "motoman_gp7";
        Rng rng(3);
        sequence = ops::random_feasible(pb, rng);
    }
    MotionProgram motions() const {
        const Metrics m = evaluate(pb, sequence, true);
        return build_motions(plan_tasks(pb, sequence, m, cell), cell);
    }
};

std::array<double, 6> as_array(const Pose& p) { return {p.x, p.y, p.z, p.rx, p.ry, p.rz}; }

using testing::times;

TEST(JointTargets, EveryTargetOfABundledCellIsReachedByItsJointAngles) {
    for (const char* name : {"punching_machine", "motor_drive", "wall_rack"}) {
        ArmCell a(name);
        const MotionProgram program = a.motions();
        int moves = 0;
        for (const Motion& m : program.motions) {
            if (m.kind != Motion::Kind::MoveJoint && m.kind != Motion::Kind::MoveLinear) continue;
            ++moves;
            ASSERT_TRUE(m.joints) << name << " motion of task " << m.task_n;
            for (int k = 0; k < robot_axes; ++k) {
                EXPECT_GE((*m.joints)[static_cast<std::size_t>(k)], a.cell.arm->joints[static_cast<std::size_t>(k)].lower_deg);
                EXPECT_LE((*m.joints)[static_cast<std::size_t>(k)], a.cell.arm->joints[static_cast<std::size_t>(k)].upper_deg);
            }
            // The target is the tool's centre point: the flange's pose times the tool's frame.
            const Pose* tcp = a.cell.tool_centre(m.tool);
            const Frame3 tool = m.tool.empty() || !tcp ? Frame3{} : frame_from_xyzrpy(as_array(*tcp));
            const auto [mm, degrees] =
                frame_distance(times(forward_kinematics(*a.cell.arm, *m.joints), tool), frame_from_xyzrpy(as_array(m.target)));
            EXPECT_LE(mm, 0.01) << name;
            EXPECT_LE(degrees, 0.01) << name;
        }
        EXPECT_GT(moves, 50) << name;
    }
}

TEST(JointTargets, AnUnreachableRackSlotIsReportedWithItsStepAndPart) {
    ArmCell a("punching_machine");
    const int part = a.sequence[4] + 1;
    a.cell.rack[part] = Pose{2500, 0, 50, 180, 0, 0};
    try {
        a.motions();
        FAIL() << "a slot 2.5 m away was accepted";
    } catch (const ValidationError& e) {
        const std::string text = e.what();
        EXPECT_NE(text.find("step 5"), std::string::npos) << text;
        EXPECT_NE(text.find(fmt::format("part {}", part)), std::string::npos) << text;
        EXPECT_NE(text.find(fmt::format("rack:{} (the part's rack slot)", part)), std::string::npos) << text;
        // The first move that fails is the one above the slot: approach_mm (80) higher.
        EXPECT_NE(text.find("(2500.0, 0.0, 130.0"), std::string::npos) << text;
        EXPECT_NE(text.find("Yaskawa Motoman GP7"), std::string::npos) << text;
    }
}

// Trapezoidal profiles by hand: S at VJ 50 % runs at 375 * 0.5 = 187.5 deg/s with 1,125 deg/s^2,
// so 90 deg take 90 / 187.5 + 187.5 / 1125 = 0.64667 s (it reaches full speed: 90 >= v^2/a =
// 31.25). U's 30 deg at 205 deg/s and 1,230 deg/s^2 never reach full speed (30 < 34.2):
// 2 sqrt(30 / 1230) = 0.31235 s. Together, the slower one sets the time.
TEST(JointTargets, AJointMoveTakesTheTimeOfItsSlowestAxis) {
    Workcell cell;
    cell.arm = bundled_robot("motoman_gp7");
    MotionProgram p;
    auto move = [&](JointAngles q) {
        Motion m;
        m.kind = Motion::Kind::MoveJoint;
        m.speed = 50;
        m.joints = q;
        p.motions.push_back(m);
    };
    move({0, 0, 0, 0, -30, 0});
    move({90, 0, 0, 0, -30, 0});
    move({90, 0, 30, 0, -30, 0});
    move({0, 0, 0, 0, -30, 0});
    const CycleTime c = estimate_cycle_time(p, cell);
    ASSERT_EQ(c.per_motion.size(), 4u);
    EXPECT_NEAR(c.per_motion[1], 90.0 / 187.5 + 187.5 / 1125.0, 1e-9);
    EXPECT_NEAR(c.per_motion[2], 2 * std::sqrt(30.0 / 1230.0), 1e-9);
    EXPECT_NEAR(c.per_motion[3], 90.0 / 187.5 + 187.5 / 1125.0, 1e-9);
}

// A straight move is followed in 10 mm steps: its joints need at least the time the slowest axis
// takes for its net turn (the steps' turns add up to at least the net one), the time scales
// with the joints' speeds, and a slow arm makes the joints, not the TCP profile, set the time.
TEST(JointTargets, AStraightMoveIsTimedAlongItsPathWithTheJointLimits) {
    for (const double slow_down : {1.0, 1000.0}) {
        Workcell cell;
        cell.source = "cell.json";
        cell.arm = bundled_robot("motoman_gp7");
        for (RobotJoint& j : cell.arm->joints) j.max_speed_deg_s /= slow_down;
        MotionProgram p;
        Motion down;
        down.kind = Motion::Kind::MoveLinear;
        down.speed = 40;
        down.target = cell.safe_point;
        down.target.z -= 150;
        down.target.x += 100;
        p.motions.push_back(down);
        solve_joint_targets(p, TaskPlan{}, cell);
        const Motion& m = p.motions[0];
        ASSERT_TRUE(m.joints);
        const IkSolution start = inverse_kinematics(*cell.arm, frame_from_xyzrpy(as_array(cell.safe_point)), JointAngles{});
        ASSERT_TRUE(start.joints);
        double net = 0;
        for (std::size_t a = 0; a < 6; ++a)
            net = std::max(net, std::abs((*m.joints)[a] - (*start.joints)[a]) / cell.arm->joints[a].max_speed_deg_s);
        EXPECT_GT(net, 0);
        EXPECT_GE(m.path_joint_s, net - 1e-9) << slow_down;
        EXPECT_LT(m.path_joint_s, 2 * net) << "a straight line with no singularity turns its joints little more than net";
        const double tcp = trapezoid_time(std::hypot(100.0, 150.0), 40, cell.robot.tcp_accel_mm_s2);
        const double t = estimate_cycle_time(p, cell).per_motion[0];
        EXPECT_DOUBLE_EQ(t, std::max(tcp, m.path_joint_s));
        if (slow_down > 1) EXPECT_GT(m.path_joint_s, tcp) << "the slowed joints set the time";
        else EXPECT_LT(m.path_joint_s, tcp) << "at the GP7's speeds the TCP profile sets it";
    }
}

// Twice the approach distance: every straight approach, lift and retreat is 80 mm longer, each
// at most 93 mm/s, so the cycle grows by at least 80 / 93 s per such move.
TEST(JointTargets, ALongerApproachTakesLonger) {
    ArmCell near("punching_machine");
    ArmCell far("punching_machine");
    far.cell.approach_mm = 2 * near.cell.approach_mm;
    const MotionProgram near_motions = near.motions();
    const double near_s = estimate_cycle_time(near_motions, near.cell).total;
    const double far_s = estimate_cycle_time(far.motions(), far.cell).total;
    int straight = 0;
    for (const Motion& m : near_motions.motions) straight += m.kind == Motion::Kind::MoveLinear;
    EXPECT_GT(straight, 20);
    // Not every straight move is an approach (the insertion is not): a third of them is a floor.
    EXPECT_GT(far_s, near_s + (straight / 3) * near.cell.approach_mm / 93.0);
}

TEST(JointTargets, AWorkcellNamesItsArm) {
    const std::string text = R"({"robot": {"arm": "ur5e"}})";
    const Workcell c = parse_workcell(text, "cell.json");
    ASSERT_TRUE(c.arm);
    EXPECT_EQ(c.arm->name, "Universal Robots UR5e");
    EXPECT_THROW(parse_workcell(R"({"robot": {"arm": "no_such_robot"}})", "cell.json"), InputError);
}

}  // namespace
}  // namespace asmplan
