// SPDX-License-Identifier: Apache-2.0
// URScript programs: the same motions as INFORM, the controller's outputs, TCP and payload at
// every tool change, joint targets, and a checker as strict as the other two.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

#include "io/robot_json.hpp"
#include "io/workcell_json.hpp"
#include "util/errors.hpp"
#include "taskplan/motion.hpp"
#include "io/product_json.hpp"
#include "robot/jbi_reader.hpp"
#include "robot/krl_reader.hpp"
#include "robot/krl_writer.hpp"
#include "robot/program_writer.hpp"
#include "robot/urscript_reader.hpp"
#include "solvers/operators.hpp"
#include "solvers/registry.hpp"
#include "taskplan/cycle_time.hpp"
#include "taskplan/task_plan.hpp"
#include "../support/bundled_program.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

using testing::Program;

TEST(UrScript, TheSecondDialectWritesTheSameMotions) {
    const Program p("punching_machine", nullptr, true, "urscript");
    ASSERT_EQ(p.files.size(), 1u);
    const std::string& s = p.files.front().content;
    EXPECT_EQ(s.rfind("# punching_machine", 0), 0u);
    std::size_t movej = 0, movel = 0, turns = 0;
    for (std::size_t at = s.find("  movej("); at != std::string::npos; at = s.find("  movej(", at + 1)) ++movej;
    for (std::size_t at = s.find("  movel("); at != std::string::npos; at = s.find("  movel(", at + 1)) ++movel;
    for (std::size_t at = s.find("  turn_fixture("); at != std::string::npos; at = s.find("  turn_fixture(", at + 1)) ++turns;
    std::size_t joints = 0, lines = 0, stations = 0;
    for (const auto& m : p.motions.motions) {
        joints += m.kind == Motion::Kind::MoveJoint;
        lines += m.kind == Motion::Kind::MoveLinear;
        stations += m.kind == Motion::Kind::Station;
    }
    EXPECT_EQ(movej, joints);
    EXPECT_EQ(movel, lines);
    EXPECT_EQ(turns, stations);
    // def ... end balance, and the program calls itself at the end.
    std::size_t defs = 0, ends = 0;
    std::istringstream in(s);
    for (std::string line; std::getline(in, line);) {
        const auto text = line.substr(line.find_first_not_of(' ') == std::string::npos ? 0 : line.find_first_not_of(' '));
        defs += text.rfind("def ", 0) == 0;
        ends += text == "end";
    }
    EXPECT_EQ(defs, ends);
    EXPECT_NE(s.find("\nasmplan_punching()\n"), std::string::npos);
    // A pose down the z axis (rx = 180) is the rotation vector (pi, 0, 0).
    EXPECT_NE(s.find("3.141593, 0.000000, 0.000000]"), std::string::npos);
    EXPECT_THROW(make_program_writer("rapid"), std::exception);
}

// The controller's standard digital outputs are 0-7: the workcell's signal n is output n - 1,
// and a signal beyond 8 is refused naming its field.
TEST(UrScript, SignalsAreTheControllersOutputs) {
    Program p("punching_machine", nullptr, true, "urscript");
    const std::string& s = p.files.front().content;
    EXPECT_NE(s.find(fmt::format("set_standard_digital_out({}, True)", p.cell.gripper_open_signal - 1)), std::string::npos);
    for (std::size_t at = s.find("set_standard_digital_out("); at != std::string::npos; at = s.find("set_standard_digital_out(", at + 1)) {
        const int out = std::stoi(s.substr(at + 25));
        EXPECT_GE(out, 0);
        EXPECT_LE(out, 7);
    }
    Workcell cell = p.cell;
    cell.rivet_signal = 9;
    try {
        make_program_writer("urscript")->write(p.motions, cell, "2026/12/12 08:00");
        FAIL();
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("process.rivet_signal is signal 9"), std::string::npos) << e.what();
    }
}

// Each tool pick sets that tool's TCP and payload, each release resets them.
TEST(UrScript, EveryToolChangeSetsTheTcpAndPayload) {
    Program p("punching_machine", nullptr, true, "urscript");
    Workcell cell = p.cell;
    std::vector<std::string> held;  // the tools in the order they are picked
    std::string last;
    for (const auto& m : p.motions.motions) {
        if (m.tool != last && !m.tool.empty()) held.push_back(m.tool);
        if (m.kind == Motion::Kind::MoveJoint || m.kind == Motion::Kind::MoveLinear) last = m.tool;
    }
    ASSERT_GE(held.size(), 2u);
    cell.tool_tcp[held[0]] = Pose{0, 0, 150, 0, 0, 0};
    cell.tool_payload_kg[held[0]] = 1.25;
    cell.tool_tcp.erase("*");
    cell.tool_payload_kg.erase("*");
    const std::string s = make_program_writer("urscript")->write(p.motions, cell, "2026/12/12 08:00").front().content;
    std::size_t sets = 0;
    for (std::size_t at = s.find("  set_tcp("); at != std::string::npos; at = s.find("  set_tcp(", at + 1)) ++sets;
    std::size_t payloads = 0;
    for (std::size_t at = s.find("  set_target_payload("); at != std::string::npos; at = s.find("  set_target_payload(", at + 1)) ++payloads;
    // A pick and a release per tool change, and the first pick.
    const auto picks = static_cast<std::size_t>(std::count_if(p.motions.motions.begin(), p.motions.motions.end(), [](const Motion& m) {
        return m.kind == Motion::Kind::Call && m.text == std::string(routine::pick_tool);
    }));
    const auto releases = static_cast<std::size_t>(std::count_if(p.motions.motions.begin(), p.motions.motions.end(), [](const Motion& m) {
        return m.kind == Motion::Kind::Call && m.text == std::string(routine::release_tool);
    }));
    EXPECT_EQ(sets, picks + releases);
    EXPECT_EQ(payloads, sets);
    EXPECT_NE(s.find("set_tcp(p[0.000000, 0.000000, 0.150000, 0.000000, 0.000000, 0.000000])\n  set_target_payload(1.250, [0.0, 0.0, 0.0])"),
              std::string::npos);
    // A tool the cell gives nothing for is the flange and 0 kg, and the script says so.
    EXPECT_NE(s.find("# the workcell gives no TCP or payload for " + held[1] + ": the flange and 0 kg"), std::string::npos) << s;
    // Before PolyScope 5.10 there is no set_target_payload.
    cell.controller_version = "5.9";
    const std::string old_script = make_program_writer("urscript")->write(p.motions, cell, "2026/12/12 08:00").front().content;
    EXPECT_EQ(old_script.find("set_target_payload("), std::string::npos);
    EXPECT_NE(old_script.find("  set_payload(1.250, [0.0, 0.0, 0.0])"), std::string::npos);
}

// The URScript checker takes every program asmplan writes and refuses one mutation per rule,
// naming the line.
TEST(UrScript, TheCheckerAcceptsEveryProgramAndNamesTheLineOfEveryProblem) {
    for (const std::string name : {"motor_drive", "punching_machine", "fourteen_component", "eccentric_milling", "wall_rack", "rocker_arm"})
        for (const bool rotating : {true, false}) {
            const Program p(name, nullptr, rotating, "urscript");
            EXPECT_NO_THROW(read_urscript(p.files[0].content, p.files[0].name)) << name;
        }
    // The UR5e cell, with joint targets.
    const Product product = read_product_file(testing::product_path("punching_machine"));
    const Problem pb = compile_problem(product);
    const Workcell cell = read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/punching_machine_ur5e.json");
    const std::vector<int> seq = run_solver("exact", pb, make_objective("lakshman", pb), StopCondition{}, SolverOptions{}).best;
    const MotionProgram motions = build_motions(plan_tasks(pb, seq, evaluate(pb, seq, true), cell), cell);
    const ProgramFile file = make_program_writer("urscript")->write(motions, cell, "2026/12/17 08:00").front();
    const UrScriptProgram program = read_urscript(file.content, file.name);
    EXPECT_GT(program.joint_targets, 20);
    EXPECT_EQ(program.joint_targets, program.movej);
    const std::string& good = file.content;
    auto refused = [&](const std::string& text, const std::string& what, const std::string& source = "") {
        try {
            read_urscript(text, source.empty() ? file.name : source);
            ADD_FAILURE() << "accepted: " << what;
        } catch (const ValidationError& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find((source.empty() ? file.name : source) + ":"), std::string::npos) << e.what();
        }
    };
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string t = good;
        const auto at = t.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return at == std::string::npos ? t : t.replace(at, from.size(), to);
    };
    refused(replaced("\n", "\r\n"), "URScript lines end in LF");
    refused(good.substr(0, good.rfind("end\n")), "no end");
    refused(good.substr(0, good.size() - (file.name.size() - 7 + 3)), "is not called after its end");
    refused(good, "differs from the file's name", "other.script");
    refused(replaced("set_standard_digital_out(0,", "set_standard_digital_out(8,"), "standard digital output 8");
    refused(replaced("set_standard_digital_out(0, True)", "set_standard_digital_out(0, 1)"), "is not a statement asmplan writes in function");
    refused(replaced("  def opengrp():", "  def opengrp():\n    popup(\"x\")"), "is not a statement asmplan writes in function opengrp");
    refused(replaced("  opengrp()", "  openclaw()"), "calls openclaw(), which the program does not define");
    refused(replaced("a=3.141593, v=1.570796", "a=3.141593, v=4.000000"), "joint speed v (rad/s) 4");
    refused(replaced("a=3.141593, v=1.570796", "a=50.000000, v=1.570796"), "joint acceleration a (rad/s^2) 50");
    refused(replaced("movej([", "movej([7.5, "), "is not a statement asmplan writes");
    {
        std::string t = good;
        const auto at = t.find("movej([") + 7;
        t.replace(at, t.find(',', at) - at, "7.000000");
        refused(t, "a joint angle (rad) 7");
    }
    refused(replaced("a=1.200000, v=", "a=20.000000, v="), "tool acceleration a (m/s^2) 20");
    refused(replaced("set_tcp(p[0.000000, 0.000000, 0.150000", "set_tcp(p[0.000000, 0.000000, 1.500000"), "a TCP offset (m) 1.5");
    refused(replaced("set_target_payload(1.000", "set_target_payload(99.000"), "a payload (kg) 99");
    refused(replaced("    sleep(0.30)", "    sleep(0)"), "sleep (s) 0");
    refused(replaced("  movel(", "  movel_anything("), "is not a statement asmplan writes");
    {
        // A function defined after the program has moved.
        std::string t = good;
        const auto after_move = t.find("\n", t.find("  movej([")) + 1;
        t.insert(after_move, "  def later():\n    sleep(1.00)\n  end\n");
        refused(t, "functions are defined before the program moves");
    }
    refused(replaced("  def opengrp():", "  def turn_fixture():"), "function turn_fixture is defined twice");
}

// In a cell with the UR5e, movej goes to the solved joint angles, in radians.
TEST(UrScript, MovejTakesTheSolvedJointAngles) {
    Program p("punching_machine", nullptr, true, "urscript");
    Workcell cell = p.cell;
    cell.arm = bundled_robot("ur5e");
    const std::vector<int> seq = run_solver("exact", p.pb, make_objective("lakshman", p.pb), StopCondition{}, SolverOptions{}).best;
    const Metrics m = evaluate(p.pb, seq, true);
    const MotionProgram motions = build_motions(plan_tasks(p.pb, seq, m, cell), cell);
    const std::string s = make_program_writer("urscript")->write(motions, cell, "2026/12/12 08:00").front().content;
    const Motion* first = nullptr;
    for (const auto& mo : motions.motions)
        if (mo.kind == Motion::Kind::MoveJoint && !first) first = &mo;
    ASSERT_TRUE(first && first->joints);
    const JointAngles& q = *first->joints;
    EXPECT_NE(s.find(fmt::format("  movej([{:.6f}, {:.6f}", q[0] * M_PI / 180, q[1] * M_PI / 180)), std::string::npos);
    EXPECT_EQ(s.find("  movej(p["), std::string::npos) << "no movej leaves the branch to the controller";
}

}  // namespace
}  // namespace asmplan
