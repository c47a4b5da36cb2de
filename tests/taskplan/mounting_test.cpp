// SPDX-License-Identifier: Apache-2.0
// Real positions and held tools: each item of a part goes to its own mounting position, the
// gripper routines run only while a gripper is held, and a gripper goes back to the changer open.
#include "taskplan/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "util/file.hpp"
#include "io/product_json.hpp"
#include "io/product_store.hpp"
#include "io/workcell_json.hpp"
#include "util/errors.hpp"
#include "objective/metrics.hpp"
#include "solvers/operators.hpp"
#include "taskplan/task_plan.hpp"
#include "../support/paths.hpp"
#include "../support/cli_run.hpp"

namespace asmplan {
namespace {

Workcell bundled_cell(const std::string& name) {
    return read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/" + name + ".json");
}

// Bolt set 1 (part 10, 4 bolts) and bolt set 2 (part 14, 3 bolts) of the 14-component product
// at positions of a bolt circle, as a designer would give them.
Product fourteen_with_bolt_positions() {
    Product p = read_product_file(testing::product_path("fourteen_component"));
    p.parts[9].mounting = {{40, 0, 12}, {0, 40, 12}, {-40, 0, 12}, {0, -40, 12}};
    p.parts[13].mounting = {{25, 5, -30}, {-25, 5, -30}, {0, 30, -30}};
    return p;
}

struct Planned {
    Metrics metrics;
    MotionProgram program;
};

Planned plan(const Product& product, const Workcell& cell, const std::vector<int>& ids) {
    const Problem pb = compile_problem(product);
    const std::vector<int> seq = sequence_from_ids(pb, ids);
    Planned out;
    out.metrics = evaluate(pb, seq, true);
    out.program = build_motions(plan_tasks(pb, seq, out.metrics, cell), cell);
    return out;
}

std::vector<Pose> insert_targets(const MotionProgram& program, int step) {
    std::vector<Pose> targets;
    for (const Motion& m : program.motions)
        if (m.step == step && m.task == "insert" && m.kind == Motion::Kind::MoveLinear) targets.push_back(m.target);
    return targets;
}

std::array<double, 3> unit(Direction d) {
    switch (d) {
        case Direction::PlusX: return {1, 0, 0};
        case Direction::MinusX: return {-1, 0, 0};
        case Direction::PlusY: return {0, 1, 0};
        case Direction::MinusY: return {0, -1, 0};
        case Direction::PlusZ: return {0, 0, 1};
        case Direction::MinusZ: return {0, 0, -1};
    }
    return {0, 0, 0};
}

const std::vector<int> in_order{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14};

TEST(Mounting, EachBoltOfASetIsInsertedAtItsOwnPosition) {
    const Product product = fourteen_with_bolt_positions();
    Workcell still = bundled_cell("fourteen_component");
    still.rotating_fixture = false;
    const Planned fixed = plan(product, still, in_order);
    for (const int part : {10, 14}) {
        const auto& positions = product.part(part).mounting;
        const std::vector<Pose> targets = insert_targets(fixed.program, part);  // step k places part k
        ASSERT_EQ(targets.size(), positions.size()) << part;
        for (std::size_t k = 0; k < targets.size(); ++k) {
            EXPECT_DOUBLE_EQ(targets[k].x, still.fixture.x + positions[k][0]) << part << " item " << k + 1;
            EXPECT_DOUBLE_EQ(targets[k].y, still.fixture.y + positions[k][1]);
            EXPECT_DOUBLE_EQ(targets[k].z, still.fixture.z + positions[k][2]);
        }
    }
    // On a positioner the assembly is turned so that the part's direction d points down: a
    // rotation, so each offset keeps its length, and its height below the fixture point is
    // its component along d.
    const Workcell turning = bundled_cell("fourteen_component");
    ASSERT_TRUE(turning.rotating_fixture);
    const Planned rotated = plan(product, turning, in_order);
    for (const int part : {10, 14}) {
        const auto& positions = product.part(part).mounting;
        const std::vector<Pose> targets = insert_targets(rotated.program, part);
        ASSERT_EQ(targets.size(), positions.size());
        const auto d = unit(rotated.metrics.steps[static_cast<std::size_t>(part - 1)].direction);
        for (std::size_t k = 0; k < targets.size(); ++k) {
            const double dx = targets[k].x - turning.fixture.x, dy = targets[k].y - turning.fixture.y,
                         dz = targets[k].z - turning.fixture.z;
            const auto& o = positions[k];
            EXPECT_NEAR(std::hypot(dx, dy, dz), std::hypot(o[0], o[1], o[2]), 1e-9) << part << " item " << k + 1;
            EXPECT_NEAR(-dz, o[0] * d[0] + o[1] * d[1] + o[2] * d[2], 1e-9) << part << " item " << k + 1;
        }
    }
    // Without positions every item goes to the fixture point (the papers give no geometry).
    const Planned plain = plan(read_product_file(testing::product_path("fourteen_component")), still, in_order);
    for (const Pose& t : insert_targets(plain.program, 10)) {
        EXPECT_DOUBLE_EQ(t.x, still.fixture.x);
        EXPECT_DOUBLE_EQ(t.z, still.fixture.z);
    }
}

TEST(Mounting, PositionsAreCheckedAndKeptInEveryStore) {
    const Product product = fourteen_with_bolt_positions();
    nlohmann::json doc = product_to_json(product);
    EXPECT_EQ(doc["parts"][9]["mounting"].size(), 4u);
    const Product back = parse_product(doc.dump(), "p.json");
    EXPECT_EQ(back.part(10).mounting, product.part(10).mounting);
    EXPECT_TRUE(back.part(1).mounting.empty());

    testing::ScratchDir dir;
    const std::string db = dir.path("plant.db");
    ProductStore::init(db);
    {
        ProductStore store(db, true);
        ImportOptions options;
        options.add_tools = true;
        store.import_product(product, options);
    }
    ProductStore store(db, false);
    const Product stored = store.load_product(product.name);
    EXPECT_EQ(stored.part(10).mounting, product.part(10).mounting);
    EXPECT_EQ(stored.part(14).mounting, product.part(14).mounting);

    auto refused = [&](const nlohmann::json& bad, const std::string& field, const std::string& what) {
        try {
            parse_product(bad.dump(), "p.json");
            ADD_FAILURE() << "accepted " << field;
        } catch (const ValidationError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("p.json"), std::string::npos) << m;
            EXPECT_NE(m.find(field), std::string::npos) << m;
            EXPECT_NE(m.find(what), std::string::npos) << m;
        }
    };
    nlohmann::json bad = doc;
    bad["parts"][9]["mounting"].erase(3);
    refused(bad, "parts[9].mounting", "3 positions for a part of count 4");
    bad = doc;
    bad["parts"][9]["mounting"][1][2] = "up";
    refused(bad, "parts[9].mounting[1][2]", "expected a number");
    bad = doc;
    bad["parts"][9]["mounting"][0] = {1, 2};
    refused(bad, "parts[9].mounting[0]", "expected [x, y, z]");
    bad = doc;
    bad["parts"][9]["mounting"][0][0] = 1e9;
    refused(bad, "parts[9].mounting[0][0]", "outside");
}

// Walks a motion program as the controller would: which tool is on the flange, and whether
// the gripper's jaws are closed.
void expect_gripper_calls_only_with_a_gripper(const MotionProgram& program, const Workcell& cell, const std::string& label) {
    bool closed = false;
    for (const Motion& m : program.motions) {
        if (m.kind != Motion::Kind::Call) continue;
        if (m.text == routine::open_gripper || m.text == routine::close_gripper) {
            EXPECT_TRUE(!m.tool.empty() && cell.is_gripper(m.tool)) << label << ": " << m.text << " holding '" << m.tool << "'";
            closed = m.text == routine::close_gripper;
        }
        if (m.text == routine::release_tool) {
            EXPECT_FALSE(closed) << label << ": a gripper goes back to the changer closed";
        }
    }
    EXPECT_FALSE(closed) << label << ": the program ends holding the gripper closed";
}

TEST(Mounting, GripperRoutinesRunOnlyWhileAGripperIsHeld) {
    for (const std::string name : {"punching_machine", "fourteen_component", "motor_drive", "wall_rack"}) {
        const Product product = read_product_file(testing::product_path(name));
        const Workcell cell = bundled_cell(name);
        std::vector<int> ids;
        for (const Part& p : product.parts) ids.push_back(p.id);
        const Problem pb = compile_problem(product);
        // A feasible order: the bundled products list their parts in one.
        if (!evaluate(pb, sequence_from_ids(pb, ids), true).feasible) continue;
        expect_gripper_calls_only_with_a_gripper(plan(product, cell, ids).program, cell, name);
    }
    // The punching machine's rivet guns hold their rivets: their steps call no gripper.
    const Product punching = read_product_file(testing::product_path("punching_machine"));
    const Workcell cell = bundled_cell("punching_machine");
    EXPECT_FALSE(cell.is_gripper("rivet gun 1"));
    EXPECT_TRUE(cell.is_gripper("2-finger parallel gripper"));
    // A cell may say what a tool is: with the bolts' tool-mounted gripper declared a tool
    // (a magnetic socket), the bolt steps of the 14-component product call no gripper routine,
    // and the gripper used before them is put back open.
    const Product fourteen = read_product_file(testing::product_path("fourteen_component"));
    Workcell sockets = bundled_cell("fourteen_component");
    sockets.tool_is_gripper["tool 6 (tool_mounted_gripper)"] = false;
    const Planned planned = plan(fourteen, sockets, in_order);
    expect_gripper_calls_only_with_a_gripper(planned.program, sockets, "fourteen_component with a socket");
    int bolt_gripper_calls = 0, bolt_inserts = 0;
    for (const Motion& m : planned.program.motions) {
        if (m.step != 10 && m.step != 14) continue;
        bolt_gripper_calls += m.kind == Motion::Kind::Call && (m.text == routine::open_gripper || m.text == routine::close_gripper);
        bolt_inserts += m.task == "insert" && m.kind == Motion::Kind::MoveLinear;
    }
    EXPECT_EQ(bolt_gripper_calls, 0);
    EXPECT_EQ(bolt_inserts, 4 + 3);
}

TEST(Mounting, PulsePositionsNeedAnArmAndItsPulses) {
    testing::ScratchDir dir;
    nlohmann::json cell = nlohmann::json::parse(read_text_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/punching_machine.json"));
    cell["robot"].erase("arm");
    cell["robot"]["positions"] = "pulse";
    auto refused = [&](const std::string& what) {
        try {
            read_workcell_file(dir.write("cell.json", cell.dump()));
            ADD_FAILURE() << "accepted: " << what;
        } catch (const ValidationError& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    refused("robot.positions: pulse positions are solved joint angles: name the arm (robot.arm)");
    cell["robot"]["arm"] = "motoman_gp7";
    refused("robot.positions: pulse positions need the controller's pulses per degree");
    cell["robot"]["pulses_per_degree"] = {1, 2, 3};
    refused("robot.pulses_per_degree: expected six numbers");
    cell["robot"]["pulses_per_degree"] = {1, 2, 3, 4, 0, 6};
    refused("robot.pulses_per_degree[4]: must not be zero");
    cell["robot"]["pulses_per_degree"] = {1, 2, 3, 4, 5, 6};
    cell["robot"]["positions"] = "joint";
    refused("robot.positions: expected 'pulse' or 'relative'");
    cell["robot"]["positions"] = "pulse";
    const Workcell read = read_workcell_file(dir.write("good.json", cell.dump()));
    EXPECT_TRUE(read.pulse_positions);
    EXPECT_EQ((*read.pulses_per_degree)[5], 6);
    // Pulses are the default where the cell gives them (a standard job loads on any controller);
    // a relative job of Cartesian positions when asked for, or without the pulses.
    cell["robot"].erase("positions");
    EXPECT_TRUE(read_workcell_file(dir.write("default.json", cell.dump())).pulse_positions);
    cell["robot"]["positions"] = "relative";
    EXPECT_FALSE(read_workcell_file(dir.write("relative.json", cell.dump())).pulse_positions);
    cell["robot"].erase("positions");
    cell["robot"].erase("pulses_per_degree");
    EXPECT_FALSE(read_workcell_file(dir.write("no_pulses.json", cell.dump())).pulse_positions);
}

TEST(Mounting, AWorkcellSaysWhichToolsAreGrippers) {
    testing::ScratchDir dir;
    nlohmann::json cell = nlohmann::json::parse(read_text_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/motor_drive.json"));
    cell["tool_changer"]["kinds"] = {{"A", "tool"}, {"B", "gripper"}};
    const Workcell read = read_workcell_file(dir.write("cell.json", cell.dump()));
    EXPECT_FALSE(read.is_gripper("A"));
    EXPECT_TRUE(read.is_gripper("B"));
    EXPECT_TRUE(read.is_gripper("C"));  // no tool word in its name
    cell["tool_changer"]["kinds"] = {{"A", "magnet"}};
    try {
        read_workcell_file(dir.write("bad.json", cell.dump()));
        ADD_FAILURE() << "accepted kind 'magnet'";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("tool_changer.kinds.A"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace asmplan
