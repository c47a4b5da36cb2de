// SPDX-License-Identifier: Apache-2.0
// Task plans and cycle times: the rules put tool changes and reorientations exactly where the
// evaluated sequence changes tool and direction; cycle-time arithmetic checked by hand.
#include "io/workcell_json.hpp"
#include "taskplan/task_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <regex>
#include <set>

#include "io/product_json.hpp"
#include "kbs/resource_selection.hpp"
#include "solvers/operators.hpp"
#include "solvers/registry.hpp"
#include "util/file.hpp"
#include "util/data_paths.hpp"
#include "taskplan/cycle_time.hpp"
#include "taskplan/motion.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

struct Fixture {
    Product product;
    Problem pb;
    Workcell cell;
    explicit Fixture(const std::string& name) : product(read_product_file(testing::product_path(name))) {
        pb = compile_problem(product);
        cell = read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/" + name + ".json");
    }
};

const std::vector<std::string> bundled{"motor_drive",       "punching_machine", "fourteen_component",
                                       "eccentric_milling", "wall_rack",        "rocker_arm"};

// The task types are one table (taskplan/motion.cpp): the rules emit exactly those types.
TEST(TaskPlan, TheRulesEmitExactlyTheTaskTypesOfTheMotionTable) {
    const std::string rules = read_text_file(default_rules_dir() + "/task-planning.clp");
    std::set<std::string> emitted;
    const std::regex emit(R"(\((?:emit|emit-via|emit-item) \S+ ([a-z][a-z-]*) )");
    for (auto it = std::sregex_iterator(rules.begin(), rules.end(), emit); it != std::sregex_iterator(); ++it)
        emitted.insert((*it)[1]);
    const std::vector<std::string> table = task_types();
    const std::set<std::string> known(table.begin(), table.end());
    EXPECT_EQ(known.size(), table.size()) << "a task type is listed twice";
    EXPECT_EQ(emitted, known);
    // Types the pipeline is known to need, named independently of both lists.
    for (const char* type : {"mount-tool", "tool-change", "reorient-fixture", "insert", "fasten", "retreat"})
        EXPECT_TRUE(known.count(type)) << type;
}

TEST(TaskPlan, ToolChangesAndReorientationsExactlyWhereTheSequenceChanges) {
    for (const auto& name : bundled) {
        Fixture f(name);
        Rng rng(11);
        for (int trial = 0; trial < 8; ++trial) {
            const std::vector<int> seq = ops::random_feasible(f.pb, rng);
            const Metrics m = evaluate(f.pb, seq, true);
            for (const bool rotating : {true, false}) {
                Workcell cell = f.cell;
                cell.rotating_fixture = rotating;
                const TaskPlan plan = plan_tasks(f.pb, seq, m, cell);
                std::vector<int> tool_steps, reorient_steps, expected_tool, expected_reorient;
                for (const Task& t : plan.tasks) {
                    if (t.type == "tool-change") tool_steps.push_back(t.step);
                    if (t.type == (rotating ? "reorient-fixture" : "reorient-wrist")) reorient_steps.push_back(t.step);
                }
                for (std::size_t k = 0; k < m.steps.size(); ++k) {
                    if (m.steps[k].tool_change) expected_tool.push_back(static_cast<int>(k + 1));
                    if (m.steps[k].direction_change) expected_reorient.push_back(static_cast<int>(k + 1));
                }
                EXPECT_EQ(tool_steps, expected_tool) << name;
                EXPECT_EQ(reorient_steps, expected_reorient) << name;
                EXPECT_EQ(static_cast<int>(tool_steps.size()), m.tool_changes) << name;
                EXPECT_EQ(static_cast<int>(reorient_steps.size()), m.direction_changes) << name;
                EXPECT_EQ(plan.count("init"), f.pb.n);
                EXPECT_EQ(plan.count("mount-tool"), 1);
            }
        }
    }
}

TEST(TaskPlan, FastenersAreFastenedOncePerItem) {
    Fixture f("fourteen_component");
    const std::vector<int> seq = sequence_from_ids(f.pb, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14});
    const TaskPlan plan = plan_tasks(f.pb, seq, evaluate(f.pb, seq, true), f.cell);
    // Each bolt of a set is picked, inserted and fastened on its own, items 1..count in order.
    std::vector<int> bolt_set_1_items, bolt_set_1_picks;
    for (const Task& t : plan.tasks) {
        if (t.part != 10) continue;
        if (t.type == "fasten") {
            bolt_set_1_items.push_back(t.item);
            EXPECT_EQ(t.repeat, 1);
        }
        if (t.type == "lift") bolt_set_1_picks.push_back(t.item);
    }
    EXPECT_EQ(bolt_set_1_items, (std::vector<int>{1, 2, 3, 4}));  // Fig. 1: bolt set 1 has 4 bolts
    EXPECT_EQ(bolt_set_1_picks, (std::vector<int>{1, 2, 3, 4}));
    EXPECT_EQ(plan.count("fasten"), 3 + 4 + 3);  // screws 1-3 and the bolts of the two sets
    EXPECT_EQ(plan.count("insert"), 13 - 2 + 4 + 3);  // every item but the base's
    EXPECT_EQ(plan.count("press"), 2);   // the bearings
    EXPECT_EQ(plan.count("open-fixture"), 1);  // only the base is clamped
}

// The tasks of one step, in order.
std::vector<std::string> step_tasks(const TaskPlan& plan, int step) {
    std::vector<std::string> types;
    for (const Task& t : plan.tasks)
        if (t.step == step) types.push_back(t.type);
    return types;
}

TEST(TaskPlan, RadialPartsOfAShellComeInThroughTheSideThenAlongTheAxis) {
    Fixture f("rocker_arm");
    // The optimum's order: shell, gear 15, the axial stack 16-18, then the radial gear train.
    const std::vector<int> seq =
        sequence_from_ids(f.pb, {20, 15, 16, 19, 17, 18, 14, 12, 9, 8, 11, 10, 4, 5, 13, 6, 7, 2, 3, 1});
    const Metrics m = evaluate(f.pb, seq, true);
    ASSERT_TRUE(m.feasible);
    const TaskPlan plan = plan_tasks(f.pb, seq, m, f.cell);
    const std::vector<std::string> radial_place{"move-to-side", "enter-radially", "insert", "release", "retreat",
                                                "leave-radially"};
    const std::vector<std::string> axial_place{"move-above-fixture", "insert", "release", "retreat"};
    auto tail = [](std::vector<std::string> v, std::size_t n) { return std::vector<std::string>(v.end() - static_cast<long>(n), v.end()); };
    int radial_steps = 0;
    for (std::size_t k = 1; k < seq.size(); ++k) {
        const int step = static_cast<int>(k + 1);
        auto types = step_tasks(plan, step);
        // A step may open with a reorientation or a tool change and end with a press; the
        // placing tasks are what is checked.
        types.erase(std::remove_if(types.begin(), types.end(), [](const std::string& t) {
                        return t == "press" || t == "fasten" || t == "reorient-fixture" || t == "move-safe";
                    }), types.end());
        if (f.pb.shell_role[static_cast<std::size_t>(seq[k])] == ShellRole::Radial) {
            ++radial_steps;
            EXPECT_EQ(tail(types, radial_place.size()), radial_place) << "step " << step;
        } else {
            EXPECT_EQ(tail(types, axial_place.size()), axial_place) << "step " << step;
        }
    }
    EXPECT_EQ(radial_steps, 7);  // S_r1(8, 9, 10, 11, 12, 14) and S_r2(15)
    for (const Task& t : plan.tasks) {
        if (t.type == "enter-radially") {
            EXPECT_EQ(t.via, "+x");
        }
    }
}

TEST(Motion, ARadialPathIsBesideTheAxisOnAxisThenSeated) {
    Fixture f("rocker_arm");
    const std::vector<int> seq =
        sequence_from_ids(f.pb, {20, 15, 16, 19, 17, 18, 14, 12, 9, 8, 11, 10, 4, 5, 13, 6, 7, 2, 3, 1});
    for (const bool rotating : {true, false}) {
        for (const Direction entry : {Direction::PlusX, Direction::MinusX}) {
            Product product = f.product;
            product.shell->radial_direction = entry;
            const Problem pb = compile_problem(product);
            Workcell cell = f.cell;
            cell.rotating_fixture = rotating;
            const Metrics m = evaluate(pb, seq, true);
            const MotionProgram program = build_motions(plan_tasks(pb, seq, m, cell), cell);
            // Step 2 is gear 15, +YRa: along +y; the positioner presents it from above (-z).
            std::vector<Pose> path;
            for (const Motion& motion : program.motions) {
                const bool moves = motion.kind == Motion::Kind::MoveJoint || motion.kind == Motion::Kind::MoveLinear;
                if (moves && motion.step == 2 &&
                    (motion.task == "move-to-side" || motion.task == "enter-radially" || motion.task == "insert" ||
                     motion.task == "leave-radially"))
                    path.push_back(motion.target);
            }
            ASSERT_EQ(path.size(), 4u);
            const Pose& seat = cell.fixture;
            const double d = cell.approach_mm, sign = entry == Direction::PlusX ? 1 : -1;
            // On the axis, d before the seat: above it on a positioner, at y - d without one.
            const Pose axis{seat.x, rotating ? seat.y : seat.y - d, rotating ? seat.z + d : seat.z, 0, 0, 0};
            EXPECT_DOUBLE_EQ(path[0].x, axis.x - sign * d);  // beside the opening: enters moving along entry
            EXPECT_DOUBLE_EQ(path[0].y, axis.y);
            EXPECT_DOUBLE_EQ(path[0].z, axis.z);
            EXPECT_DOUBLE_EQ(path[1].x, axis.x);
            EXPECT_DOUBLE_EQ(path[1].y, axis.y);
            EXPECT_DOUBLE_EQ(path[1].z, axis.z);
            EXPECT_DOUBLE_EQ(path[2].x, seat.x);
            EXPECT_DOUBLE_EQ(path[2].y, seat.y);
            EXPECT_DOUBLE_EQ(path[2].z, seat.z);
            EXPECT_DOUBLE_EQ(path[3].x, path[0].x);  // out the way it came
            EXPECT_DOUBLE_EQ(path[3].z, path[0].z);
        }
    }
}

TEST(CycleTime, TrapezoidProfilesByHand) {
    // Long move: reaches v. d = 1000 mm, v = 100 mm/s, a = 1000 mm/s^2: 1000/100 + 100/1000.
    EXPECT_NEAR(trapezoid_time(1000, 100, 1000), 10.1, 1e-12);
    // Short move: d = 4 < v^2/a = 10, a triangle: 2 sqrt(4/1000).
    EXPECT_NEAR(trapezoid_time(4, 100, 1000), 2 * std::sqrt(0.004), 1e-12);
    // At the boundary d = v^2/a both formulas agree: 10/100 + 0.1 = 2 sqrt(10/1000) = 0.2.
    EXPECT_NEAR(trapezoid_time(10, 100, 1000), 0.2, 1e-12);
    EXPECT_EQ(trapezoid_time(0, 100, 1000), 0);
}

TEST(CycleTime, JointMovesAreLimitedByTheSlowestAxis) {
    Workcell cell;
    cell.safe_point = {400, 0, 400, 180, 0, 0};
    MotionProgram p;
    Motion m;
    m.kind = Motion::Kind::MoveJoint;
    m.speed = 50;
    m.target = {0, 400, 400, 180, 0, 0};  // the base turns 90 degrees, nothing else moves
    p.motions.push_back(m);
    const CycleTime c = estimate_cycle_time(p, cell);
    // Axis 1 at 50% of 270 deg/s = 135 deg/s, 900 deg/s^2: 90/135 + 135/900.
    EXPECT_NEAR(c.total, 90.0 / 135 + 135.0 / 900, 1e-9);
    const auto a = joint_angles(cell.robot, cell.safe_point), b = joint_angles(cell.robot, m.target);
    EXPECT_NEAR(b[0] - a[0], 90, 1e-9);
    EXPECT_NEAR(b[1], a[1], 1e-9);
    EXPECT_NEAR(b[2], a[2], 1e-9);
}

TEST(CycleTime, LinearMovesActuationAndDwellsAddUp) {
    Workcell cell;
    cell.safe_point = {400, 0, 400, 180, 0, 0};
    cell.gripper_s = 0.3;
    cell.screw_s = 2.5;
    MotionProgram p;
    Motion down;
    down.kind = Motion::Kind::MoveLinear;
    down.speed = 100;
    down.target = {400, 0, 300, 180, 0, 0};  // 100 mm at 100 mm/s, a = 5000: 1 + 0.02
    Motion grip;
    grip.kind = Motion::Kind::Call;
    grip.text = routine::close_gripper;
    Motion screw = grip;
    screw.text = routine::fasten;
    Motion dwell;
    dwell.kind = Motion::Kind::Timer;
    dwell.seconds = 1.25;
    p.motions = {down, grip, screw, dwell};
    const CycleTime c = estimate_cycle_time(p, cell);
    EXPECT_NEAR(c.total, 1.02 + 0.3 + 2.5 + 1.25, 1e-9);
}

TEST(CycleTime, APlansTotalIsTheSumOfItsParts) {
    Fixture f("punching_machine");
    const SolveResult r = run_solver("exact", f.pb, make_objective("lakshman", f.pb), StopCondition{}, SolverOptions{});
    const TaskPlan plan = plan_tasks(f.pb, r.best, evaluate(f.pb, r.best, true), f.cell);
    const MotionProgram motions = build_motions(plan, f.cell);
    const CycleTime c = estimate_cycle_time(motions, f.cell);
    double motions_sum = 0, steps_sum = 0, kinds_sum = 0;
    for (double t : c.per_motion) motions_sum += t;
    for (const auto& [s, t] : c.per_step) steps_sum += t;
    for (const auto& [k, t] : c.per_kind) kinds_sum += t;
    EXPECT_GT(c.total, 0);
    EXPECT_NEAR(motions_sum, c.total, 1e-9);
    EXPECT_NEAR(steps_sum, c.total, 1e-9);
    EXPECT_NEAR(kinds_sum, c.total, 1e-9);
    EXPECT_EQ(c.per_motion.size(), motions.motions.size());
    EXPECT_EQ(c.per_step.size(), static_cast<std::size_t>(f.pb.n + 1));  // the set-up and every step
    EXPECT_GE(c.per_step.at(c.dominant_steps.front()), c.per_step.at(c.dominant_steps.back()));
}

TEST(CycleTime, FewerToolChangesGiveAShorterCycle) {
    Fixture f("punching_machine");
    const SolveResult best = run_solver("exact", f.pb, make_objective("weighted:direction=0,tool=1", f.pb), StopCondition{}, SolverOptions{});
    // The same parts, rivets of the two guns interleaved: more tool changes.
    const std::vector<int> worse = sequence_from_ids(f.pb, {1, 3, 4, 5, 9, 6, 10, 7, 8, 15, 16, 2, 11, 12, 13, 14});
    const Metrics mb = evaluate(f.pb, best.best, true), mw = evaluate(f.pb, worse, true);
    ASSERT_TRUE(mw.feasible);
    ASSERT_GT(mw.tool_changes, mb.tool_changes);
    auto cycle = [&](const std::vector<int>& seq, const Metrics& m) {
        return estimate_cycle_time(build_motions(plan_tasks(f.pb, seq, m, f.cell), f.cell), f.cell).total;
    };
    EXPECT_LT(cycle(best.best, mb), cycle(worse, mw));
}

TEST(Workcell, MissingSlotsAndBadValuesAreNamed) {
    Fixture f("motor_drive");
    Workcell cell = f.cell;
    cell.rack.erase(7);
    const std::vector<int> seq = ops::identity(f.pb.n);
    const TaskPlan plan = plan_tasks(f.pb, seq, evaluate(f.pb, seq, true), cell);
    try {
        build_motions(plan, cell);
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("rack: no storage slot for part 7"), std::string::npos) << e.what();
    }
    EXPECT_THROW(parse_workcell(R"({"speeds": {"vj_percent": 150}})", "w.json"), std::exception);
    try {
        parse_workcell(R"({"safe_point": [1, 2, 3]})", "w.json");
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("w.json: safe_point: expected a pose"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace asmplan
