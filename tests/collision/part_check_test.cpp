// SPDX-License-Identifier: Apache-2.0
// The parts in the collision check (cad/assembly_shapes.hpp, collision/motion_parts.hpp,
// taskplan/approach_distance.hpp): the part carried hangs on the tool and hits what the tool
// alone misses; it may touch its mates only while it goes in, and there only a contact counts;
// it is held as it will stand in the fixture, which the positioner turns; and a part that goes
// in through others starts beyond them.
#include <gtest/gtest.h>

#include <cmath>

#include "collision/cell_world.hpp"
#include "collision/motion_parts.hpp"
#include "constraints/problem.hpp"
#include "io/product_json.hpp"
#include "io/result_json.hpp"
#include "io/workcell_json.hpp"
#include "objective/metrics.hpp"
#include "planning/planner.hpp"
#include "solvers/operators.hpp"
#include "taskplan/approach_distance.hpp"
#include "taskplan/joint_targets.hpp"
#include "taskplan/task_plan.hpp"
#include "taskplan/tool_frames.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

Workcell punching_cell() { return read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/punching_machine.json"); }

const char* const gripper = "2-finger parallel gripper";

// Where the tool's centre point is at the safe point, as a frame.
Frame3 tool_point_at(const Workcell& cell, const JointAngles& q) {
    return compose(forward_kinematics(*cell.arm, q), frame_of(tool_centre_point(cell, gripper)));
}

// Two parts by the names a contact gives them, 1 carried.
AssemblyShapes two_parts(const std::array<double, 3>& first, const char* first_name, const char* second_name) {
    AssemblyShapes shapes;
    shapes.parts.emplace(1, box_shape(first));
    shapes.parts.emplace(2, box_shape({20, 20, 20}));
    shapes.names = {{1, first_name}, {2, second_name}};
    return shapes;
}

MotionParts carrying_part_1() {
    MotionParts parts;
    parts.held = 1;
    parts.held_item = 1;
    return parts;
}

Frame3 moved(Frame3 f, const std::array<double, 3>& by) {
    for (std::size_t a = 0; a < 3; ++a) f.p[a] += by[a];
    return f;
}

TEST(CarriedPart, HangsOnTheToolAndHitsWhatTheToolMisses) {
    const Workcell cell = punching_cell();
    const JointAngles home = safe_point_joints(cell);
    const AssemblyShapes shapes = two_parts({40, 40, 1000}, "long bar", "cube");
    const CellWorld world(cell, 2.5, &shapes);
    ASSERT_TRUE(world.contacts(home, gripper).empty());
    // The bar reaches from the tool's point 1000 mm down its axis: the safe point is 250 mm above
    // the base frame and the floor's top 700 mm below it.
    MotionParts parts = carrying_part_1();
    parts.held_in_tool.p = {0, 0, 500};
    const std::vector<Contact> contacts = world.contacts(home, gripper, {}, "", &parts);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0].body, "part 1 'long bar' (carried)");
    EXPECT_EQ(contacts[0].obstacle, "scene box 'floor' (table)");
    // A cube at the tool's point, 20 mm on a side, hits nothing.
    parts.held = 2;
    parts.held_in_tool = Frame3{};
    EXPECT_TRUE(world.contacts(home, gripper, {}, "", &parts).empty());
}

TEST(CarriedPart, TouchesItsMatesOnlyWhileItGoesInAndPassesTheOthersAsCloseAsTheAssemblyHasThem) {
    const Workcell cell = punching_cell();
    const JointAngles home = safe_point_joints(cell);
    AssemblyShapes shapes = two_parts({20, 20, 20}, "peg", "block");
    const CellWorld world(cell, 2.5, &shapes);
    const Frame3 point = tool_point_at(cell, home);
    MotionParts parts = carrying_part_1();
    // The block 1 mm beside the peg along the base frame's x: inside the 2.5 mm clearance.
    parts.placed = {{2, 1, moved(point, {21, 0, 0})}};
    for (PartContact contact : {PartContact::None, PartContact::LeavesRack}) {
        parts.contact = contact;
        const std::vector<Contact> found = world.contacts(home, gripper, {}, "", &parts);
        ASSERT_EQ(found.size(), 1u);
        EXPECT_EQ(found[0].body, "part 1 'peg' (carried)");
        EXPECT_EQ(found[0].obstacle, "part 2 'block' (in the fixture)");
    }
    parts.contact = PartContact::GoesIn;
    EXPECT_TRUE(world.contacts(home, gripper, {}, "", &parts).empty());
    // Overlapping by 1 mm: a mate may, another part may not.
    parts.placed = {{2, 1, moved(point, {19, 0, 0})}};
    EXPECT_TRUE(world.contacts(home, gripper, {}, "", &parts).empty());
    shapes.mates = {{0, 0}, {0, 0}};
    EXPECT_EQ(world.contacts(home, gripper, {}, "", &parts).size(), 1u);
    shapes.mates = {{0, 1}, {0, 0}};
    EXPECT_TRUE(world.contacts(home, gripper, {}, "", &parts).empty());
}

TEST(MotionParts, APartIsCarriedFromItsLiftUntilItLetsGoAndHeldAsItWillStand) {
    Product product = read_product_file(testing::product_path("punching_machine"));
    for (Part& p : product.parts) p.mounting = {{10.0 * p.id, -5.0 * p.id, 3.0 * p.id}};
    const Workcell cell = punching_cell();
    ASSERT_TRUE(cell.rotating_fixture);
    const Problem pb = compile_problem(product);
    // The GA sequence of Lakshman and Yatindra 2017, feasible (the product's provenance).
    const std::vector<int> seq = sequence_from_ids(pb, {1, 3, 4, 10, 9, 6, 7, 8, 5, 16, 15, 2, 13, 14, 12, 11});
    const Metrics m = evaluate(pb, seq, true);
    ASSERT_TRUE(m.feasible);
    const AssemblyShapes shapes = assembly_shapes(product);
    ASSERT_TRUE(shapes.laid_out);
    const MotionProgram program = build_motions(plan_tasks(pb, seq, m, cell), cell, &shapes);
    const std::vector<MotionParts> parts = motion_parts(program, cell, shapes);
    int inserted = 0;
    for (std::size_t k = 0; k < program.motions.size(); ++k) {
        const Motion& motion = program.motions[k];
        if (motion.kind != Motion::Kind::MoveJoint && motion.kind != Motion::Kind::MoveLinear) continue;
        if (motion.task == "lift" || motion.task == "insert" || motion.task == "place") EXPECT_NE(motion.part, 0) << k;
        if (motion.task == "retreat") EXPECT_EQ(motion.part, 0) << k;
        if (motion.contact != PartContact::GoesIn || !shapes.parts.count(motion.part)) continue;
        ++inserted;
        const Frame3 carried = compose(frame_of(motion.target), parts[k].held_in_tool);
        // Where it stands after it is let go of, in the next move.
        std::size_t next = k + 1;
        while (next < program.motions.size() && program.motions[next].kind != Motion::Kind::MoveLinear) ++next;
        ASSERT_LT(next, program.motions.size());
        const PartInCell* standing = nullptr;
        for (const PartInCell& p : parts[next].placed)
            if (p.part == motion.part) standing = &p;
        ASSERT_NE(standing, nullptr) << "part " << motion.part;
        for (std::size_t a = 0; a < 3; ++a) EXPECT_NEAR(carried.p[a], standing->pose.p[a], 1e-6);
        for (std::size_t a = 0; a < 9; ++a) EXPECT_NEAR(carried.r[a], standing->pose.r[a], 1e-9);
        // The positioner presents +x upwards by turning 90 deg about y: (a, b, c) goes to (c, b, -a).
        if (pb.product->part(motion.part).directions == std::vector<Direction>{Direction::PlusX}) {
            const double id = motion.part;
            EXPECT_NEAR(standing->pose.p[0], cell.fixture.x + 3 * id, 1e-9);
            EXPECT_NEAR(standing->pose.p[1], cell.fixture.y - 5 * id, 1e-9);
            EXPECT_NEAR(standing->pose.p[2], cell.fixture.z - 10 * id, 1e-9);
        }
    }
    // The base, the brackets, the cover and the clips have dimensions; the rivets have none.
    EXPECT_EQ(inserted, 6);
}

AssemblyShapes rod_and_brackets() {
    AssemblyShapes shapes;
    shapes.parts.emplace(1, box_shape({180, 150, 20}));  // plate
    shapes.parts.emplace(2, box_shape({50, 100, 60}));   // bracket
    shapes.parts.emplace(3, box_shape({50, 100, 60}));   // bracket
    shapes.parts.emplace(4, box_shape({200, 10, 10}));   // rod
    shapes.parts.emplace(5, box_shape({15, 15, 37}));    // bolt
    shapes.parts.emplace(6, box_shape({20, 15, 3}));     // nut
    shapes.mounting = {{1, {{0, 0, 0}}},  {2, {{-60, 0, 40}}}, {3, {{60, 0, 40}}},
                       {4, {{0, 0, 50}}}, {5, {{0, 60, 20}}},  {6, {{0, 60, 30}}}};
    shapes.laid_out = true;
    return shapes;
}

TEST(ApproachDistance, ARodThroughTwoBracketsStartsBeyondThem) {
    const AssemblyShapes shapes = rod_and_brackets();
    // Along +x the rod's leading end is at x = 100 and bracket 2's near face at x = -85: the rod
    // starts 185 mm back, and the clearance more.
    EXPECT_DOUBLE_EQ(clear_approach_mm(shapes, 4, 1, Direction::PlusX, {{1, 1}, {2, 1}, {3, 1}}, 5, 80), 190);
    // The plate below it shares no cross-section with it: the cell's approach is enough.
    EXPECT_DOUBLE_EQ(clear_approach_mm(shapes, 4, 1, Direction::PlusX, {{1, 1}}, 5, 80), 80);
    // A nut coming down onto a bolt whose tip (z = 38.5) stands 10 mm above the nut's underside
    // (z = 28.5): it starts above the tip.
    EXPECT_DOUBLE_EQ(clear_approach_mm(shapes, 6, 1, Direction::MinusZ, {{1, 1}, {5, 1}}, 5, 0), 15);
    EXPECT_DOUBLE_EQ(clear_approach_mm(shapes, 6, 1, Direction::MinusZ, {{1, 1}, {5, 1}}, 5, 80), 80);
    // A part with no shape keeps the cell's approach.
    EXPECT_DOUBLE_EQ(clear_approach_mm(shapes, 9, 1, Direction::PlusX, {{1, 1}}, 5, 80), 80);
}

TEST(AssemblyShapes, MatrixPartsAreBoxesOrCylindersOfTheirDimensions) {
    const Product product = read_product_file(testing::product_path("punching_machine"));
    const AssemblyShapes shapes = assembly_shapes(product);
    EXPECT_FALSE(shapes.laid_out);  // the paper gives no mounting
    ASSERT_TRUE(shapes.parts.count(1));
    EXPECT_EQ(shapes.parts.at(1).from, "box");
    double high = -1;
    for (const auto& v : shapes.parts.at(1).vertices) high = std::max(high, v[0]);
    EXPECT_DOUBLE_EQ(high, 100.99 / 2);  // the base's length, Lakshman and Yatindra 2017's CLIPS fact
    ASSERT_TRUE(shapes.parts.count(15));
    EXPECT_EQ(shapes.parts.at(15).from, "cylinder");
    // The prism holds the clip's 25 mm disc: its sides touch the circle.
    double nearest_side = 1e9;
    const PartShape& clip = shapes.parts.at(15);
    for (const auto& t : clip.triangles) {
        const auto& a = clip.vertices[static_cast<std::size_t>(t[0])];
        const auto& b = clip.vertices[static_cast<std::size_t>(t[1])];
        if (std::abs(a[2] - b[2]) > 1e-9 || std::abs(std::hypot(a[0], a[1])) < 1e-9 || std::abs(std::hypot(b[0], b[1])) < 1e-9)
            continue;
        nearest_side = std::min(nearest_side, std::hypot((a[0] + b[0]) / 2, (a[1] + b[1]) / 2));
    }
    EXPECT_NEAR(nearest_side, 12.5, 1e-9);
    EXPECT_EQ(shapes.unshaped.size(), 10u);  // the ten rivets and cutters
}

}  // namespace
}  // namespace asmplan

namespace asmplan {
namespace {

// A base, a peg on it and a bridge over the peg that touches the base only. The relations say
// nothing against putting the bridge in first, and the tools favour it (one tool change, not
// two); the geometry does not allow it: the peg would go in down through the bridge.
Product peg_under_a_bridge() {
    Product p;
    p.name = "peg under a bridge";
    p.source = "peg_under_a_bridge";
    const auto part = [](int id, const char* name, const char* tool, std::array<double, 3> size, std::array<double, 3> at) {
        Part q;
        q.id = id;
        q.name = name;
        q.tools = {tool};
        q.directions = {Direction::MinusZ};
        q.attributes.length = size[0];
        q.attributes.breadth = size[1];
        q.attributes.height = size[2];
        q.mounting = {at};
        return q;
    };
    p.parts = {part(1, "base", "2-finger adaptive gripper", {100, 100, 20}, {0, 0, 0}),
               part(2, "peg", "2-finger parallel gripper", {20, 20, 20}, {0, 0, 20}),
               part(3, "bridge", "2-finger adaptive gripper", {100, 20, 10}, {0, 0, 45})};
    p.parts[0].base = true;
    p.precedence = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}};  // the base first
    p.stability = IntMatrix(3, std::vector<int>(3, 0));
    p.contact = {{0, 1, 1}, {1, 0, 0}, {1, 0, 0}};
    return p;
}

TEST(SequenceAndExecution, APartThatWouldGoInThroughAnotherChangesTheSequenceAndSaysWhy) {
    const Product product = peg_under_a_bridge();
    PlanRequest request;
    request.program.workcell = punching_cell();
    request.program.date = "2026/01/01 00:00";
    const PlanResult unchecked = plan(product, request);
    EXPECT_EQ(ids_from_sequence(unchecked.solve.result.best), (std::vector<int>{1, 3, 2}));
    EXPECT_TRUE(unchecked.rejected.empty());

    request.program.check_collisions = true;
    const PlanResult checked = plan(product, request);
    EXPECT_EQ(ids_from_sequence(checked.solve.result.best), (std::vector<int>{1, 2, 3}));
    ASSERT_EQ(checked.rejected.size(), 1u);
    EXPECT_EQ(ids_from_sequence(checked.rejected[0].sequence), (std::vector<int>{1, 3, 2}));
    EXPECT_NE(checked.rejected[0].reason.find("'insert'"), std::string::npos) << checked.rejected[0].reason;
    EXPECT_NE(checked.rejected[0].reason.find("part 2 'peg' (carried) hits part 3 'bridge' (in the fixture)"), std::string::npos)
        << checked.rejected[0].reason;
    EXPECT_EQ(checked.solve.result.metrics.tool_changes, 2);
}

}  // namespace
}  // namespace asmplan
