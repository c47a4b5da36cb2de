// SPDX-License-Identifier: Apache-2.0
// KRL modules: the same motions, points and their Status and Turn as KUKA writes them, and a
// checker of the .src and .dat pair that names the line of every problem.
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

TEST(Krl, TheThirdDialectWritesTheSameMotionsAndPassesItsChecker) {
    for (const std::string name :
         {"motor_drive", "punching_machine", "fourteen_component", "eccentric_milling", "wall_rack", "rocker_arm"})
        for (const bool rotating : {true, false}) {
            const Program p(name, nullptr, rotating, "krl");
            ASSERT_EQ(p.files.size(), 2u);
            EXPECT_EQ(p.files[0].name, krl_module_name(p.product.name) + ".src");
            EXPECT_EQ(p.files[1].name, krl_module_name(p.product.name) + ".dat");
            const KrlModule module = read_krl(p.files[0].content, p.files[0].name, p.files[1].content, p.files[1].name);
            int moves = 0, stations = 0;
            std::set<std::string> routines;
            for (const auto& m : p.motions.motions) {
                moves += m.kind == Motion::Kind::MoveJoint || m.kind == Motion::Kind::MoveLinear;
                stations += m.kind == Motion::Kind::Station;
                if (m.kind == Motion::Kind::Call) routines.insert(m.text);
            }
            // A positioner is the external axes of every point; its turns are PTPs of their own.
            const bool station = rotating && stations > 0;
            // E1 (tilt) always moves with a positioner, E2 (roll) when a direction is along y.
            EXPECT_EQ(module.external_axes > 0, station) << name;
            EXPECT_LE(module.external_axes, 2) << name;
            EXPECT_EQ(module.ptp + module.lin, moves + (station ? stations : 0)) << name;
            EXPECT_EQ(module.points.size(), module.motions.size()) << name << ": one point per motion";
            // One axis point, the first; Status and Turn on every other.
            EXPECT_TRUE(module.points.at(module.motions.front()).axis);
            for (std::size_t k = 1; k < module.motions.size(); ++k) EXPECT_FALSE(module.points.at(module.motions[k]).axis);
            // A $TOOL before the first move and one each time the held tool changes.
            std::size_t tool_sets = 1;
            std::string held;
            for (const auto& m : p.motions.motions)
                if ((m.kind == Motion::Kind::MoveJoint || m.kind == Motion::Kind::MoveLinear) && m.tool != held) {
                    held = m.tool;
                    ++tool_sets;
                }
            EXPECT_EQ(module.tools.size(), tool_sets) << name;
            for (const auto& frame : module.tools)
                EXPECT_TRUE(frame == (std::array<double, 6>{0, 0, 0, 0, 0, 0}) || frame == (std::array<double, 6>{0, 0, 150, 0, 0, 0}))
                    << name << ": the bundled cells' tools are 150 mm long";
            EXPECT_EQ(std::set<std::string>(module.subprograms.begin(), module.subprograms.end()), routines) << name;
            const std::set<int> signals{p.cell.gripper_open_signal, p.cell.gripper_close_signal, p.cell.fixture_open_signal,
                                        p.cell.fixture_close_signal, p.cell.tool_lock_signal,    p.cell.fasten_signal,
                                        p.cell.rivet_signal};
            for (int o : module.outputs) EXPECT_TRUE(signals.count(o)) << name << ": $OUT[" << o << "]";
        }
}

// Two moves with joints chosen by hand on the KR 6 R900: the first becomes the axis point of the
// BCO run, the second a Cartesian point whose Status and Turn follow KUKA's definitions: Turn
// bits for the negative axes A2, A4 and A6 (2 + 8 + 32 = 42); Status bit 1 for A3 = 95 deg, past
// the stretched forearm (about +4.8 deg for the 35 mm A3-A4 offset), bit 0 clear (the wrist is
// ahead of A1), bit 2 clear (A5 = 45 deg >= 0): S 2.
TEST(Krl, PointsSpeedsAndRoutinesAsKukaWritesThem) {
    Workcell cell;
    cell.source = "cell.json";
    cell.rotating_fixture = false;
    cell.arm = bundled_robot("kuka_kr6_r900_sixx");
    cell.tool_numbers["socket"] = 7;
    cell.tool_tcp["socket"] = Pose{0, 0, 120, 0, 0, 90};
    cell.tool_payload_kg["socket"] = 0.8;
    MotionProgram program;
    program.name = "bracket";
    program.motions = {
        {.kind = Motion::Kind::MoveJoint,
         .step = 1,
         .task = "move-safe",
         .target = Pose{100, -200, 300.5, 10, 20, 30},
         .speed = 40,
         .task_n = 1,
         .joints = JointAngles{10, -80, 95, 20, 30, 40},
         .tool = "socket"},
        {.kind = Motion::Kind::MoveLinear,
         .step = 1,
         .task = "insert",
         .target = Pose{100, -200, 250, 10, 20, 30},
         .speed = 93,
         .task_n = 2,
         .joints = JointAngles{10, -80, 95, -20, 45, -30},
         .tool = "socket"},
        {.kind = Motion::Kind::Call,
         .step = 1,
         .task = "fasten",
         .category = TaskCategory::Fastening,
         .text = routine::fasten,
         .task_n = 3,
         .tool = "socket"},
        {.kind = Motion::Kind::Timer,
         .step = 1,
         .task = "press",
         .category = TaskCategory::Fastening,
         .seconds = 1.25,
         .task_n = 4,
         .tool = "socket"},
    };
    const std::vector<ProgramFile> files = make_program_writer("krl")->write(program, cell, "2026/12/16 09:00");
    ASSERT_EQ(files.size(), 2u);
    const std::string& text = files[0].content;
    const std::string& dat = files[1].content;
    EXPECT_NE(text.find("\r\nBAS(#VEL_PTP, 40)\r\nPTP XP1\r\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\r\n$VEL.CP = 0.093\r\nLIN XP2\r\n"), std::string::npos);
    EXPECT_NE(dat.find("DECL E6AXIS XP1={A1 10.0000,A2 -80.0000,A3 95.0000,A4 20.0000,A5 30.0000,A6 40.0000,E1 0.0000,E2 0.0000,"), std::string::npos)
        << dat;
    // KUKA's A, B, C turn about Z, Y, X: the workcell's rz, ry, rx.
    EXPECT_NE(dat.find("DECL E6POS XP2={X 100.000,Y -200.000,Z 250.000,A 30.0000,B 20.0000,C 10.0000,S 2,T 42,"), std::string::npos) << dat;
    EXPECT_NE(dat.find("DECL FDAT FP2={TOOL_NO 7,BASE_NO 0,IPO_FRAME #BASE}"), std::string::npos);
    EXPECT_NE(dat.find("DECL PDAT PPDAT1={VEL 40.000,"), std::string::npos);
    EXPECT_NE(dat.find("DECL LDAT LCPDAT1={VEL 0.093,"), std::string::npos);
    // The INI fold as KUKA's template writes it.
    EXPECT_NE(text.find(";FOLD INI\r\n  ;FOLD BASISTECH INI\r\n    GLOBAL INTERRUPT DECL 3 WHEN $STOPMESS==TRUE DO IR_STOPM ( )\r\n"
                        "    INTERRUPT ON 3\r\n    BAS (#INITMOV,0 )\r\n"),
              std::string::npos);
    // The tool is written as the frame the targets are poses of, and its mass.
    EXPECT_NE(text.find("; tool 7: socket\r\n$TOOL = {X 0.000, Y 0.000, Z 120.000, A 90.0000, B 0.0000, C 0.0000}\r\n"
                        "$LOAD.M = 0.800\r\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("\r\nFASTEN( )\r\nWAIT SEC 1.25\r\nEND\r\n"), std::string::npos);
    EXPECT_NE(text.find(fmt::format("\r\nDEF FASTEN( )\r\nWAIT SEC 0\r\n$OUT[{0}] = TRUE\r\nWAIT SEC 2.50\r\n$OUT[{0}] = FALSE\r\nEND\r\n",
                                    cell.fasten_signal)),
              std::string::npos);
    const KrlModule module = read_krl(text, "bracket.src", dat, "bracket.dat");
    // $NULLFRAME before the first move, then the socket's frame.
    EXPECT_EQ(module.tools, (std::vector<std::array<double, 6>>{{0, 0, 0, 0, 0, 0}, {0, 0, 120, 90, 0, 0}}));
    EXPECT_EQ(module.points.at("XP2").status, 2);
    EXPECT_EQ(module.points.at("XP2").turn, 42);
    // Tool numbers beyond the controller's 16 are refused, naming the field.
    cell.tool_numbers["socket"] = 17;
    try {
        make_program_writer("krl")->write(program, cell, "2026/12/16 09:00");
        ADD_FAILURE() << "tool 17 accepted";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("tool_changer.numbers.socket"), std::string::npos) << e.what();
    }
    // Without the arm there are no joints to write: refused, saying why.
    cell.tool_numbers["socket"] = 7;
    cell.arm.reset();
    EXPECT_THROW(make_program_writer("krl")->write(program, cell, "2026/12/16 09:00"), ValidationError);
}

TEST(Krl, TheCheckerNamesTheLineOfEveryProblem) {
    const Program p("motor_drive", nullptr, true, "krl");
    const std::string good = p.files[0].content, good_dat = p.files[1].content;
    const std::string file = p.files[0].name, dat_file = p.files[1].name;
    ASSERT_NO_THROW(read_krl(good, file, good_dat, dat_file));
    auto refused_pair = [&](const std::string& text, const std::string& dat, const std::string& what, const std::string& where,
                            const std::string& source = "") {
        try {
            read_krl(text, source.empty() ? file : source, dat, dat_file);
            ADD_FAILURE() << "accepted: " << what;
        } catch (const ValidationError& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(where + ":"), std::string::npos) << e.what();
        }
    };
    auto refused = [&](const std::string& text, const std::string& what, const std::string& source = "") {
        refused_pair(text, good_dat, what, source.empty() ? file : source, source);
    };
    auto refused_dat = [&](const std::string& dat, const std::string& what) { refused_pair(good, dat, what, dat_file); };
    auto replaced = [](std::string t, const std::string& from, const std::string& to) {
        const auto at = t.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return at == std::string::npos ? t : t.replace(at, from.size(), to);
    };
    refused(good.substr(0, good.rfind("END")), "no END");
    refused(replaced(good, "\r\n", "\n"), "LF without CR");
    refused(replaced(good, "BAS(#VEL_PTP, 50)", "BAS(#VEL_PTP, 150)"), "PTP speed (%) 150");
    refused(replaced(good, "$TOOL = {X 0.000", "$TOOL = {X 9000.000"), "a tool offset (mm) 9000");
    refused(replaced(good, "$TOOL = {X 0.000", "$TOOL = TOOL_DATA[1]"), "not a statement asmplan writes");
    refused(replaced(good, "$LOAD.M = 1.000", "$LOAD.M = 2000.000"), "load mass");
    refused(replaced(good, "DEF OPENGRP( )", "DEF OPENGRIP( )"), "calls OPENGRP( ), which the module does not define");
    refused(replaced(good, "WAIT SEC 0\r\n", "WAIT SEC 0\r\nRUN_ANYTHING = 1\r\n"), "not a statement asmplan writes");
    refused(good, "differs from the file's name", "other.src");
    refused(replaced(good, "    INTERRUPT ON 3\r\n", ""), "the INI fold differs from KUKA's template");
    refused(replaced(good, "PTP XP1\r\n", "LIN XP1\r\n"), "the first motion must be a PTP to an axis point");
    refused(replaced(good, "LIN XP", "LIN XQ"), "not a statement asmplan writes");
    {
        std::string t = good;
        const auto at = t.rfind("\r\nPTP XP") + 6;
        t.replace(at, t.find("\r\n", at) - at, "XP99999");
        refused(t, "XP99999 is not declared");
    }
    refused_dat(replaced(good_dat, "DEFDAT " + krl_module_name(p.product.name), "DEFDAT OTHER"), "a data list has the name of its module");
    refused_dat(std::regex_replace(good_dat, std::regex(",S [0-9]+,"), ",S 8,", std::regex_constants::format_first_only), "Status S 8");
    refused_dat(std::regex_replace(good_dat, std::regex(",T [0-9]+,"), ",T 64,", std::regex_constants::format_first_only), "Turn T 64");
    refused_dat(replaced(good_dat, "A 0.0000,B", "A 200.0000,B"), "angle A, B or C");
    refused_dat(replaced(good_dat, "A1 ", "A1 400"), "A1 (deg)");
    refused_dat(replaced(good_dat, "TOOL_NO 0,", "TOOL_NO 17,"), "TOOL_NO");
    refused_dat(replaced(good_dat, "ENDDAT\r\n", ""), "no ENDDAT");
    refused_dat(replaced(good_dat, "DECL FDAT FP2=", "DECL FDAT FQ2="), "not a declaration asmplan writes");
    {
        // A point no motion goes to.
        std::string dat = good_dat;
        dat.insert(dat.find("ENDDAT"), "DECL E6AXIS XP99999={A1 0.0,A2 -90.0,A3 90.0,A4 0.0,A5 0.0,A6 0.0,E1 0.0,E2 0.0,E3 0.0,E4 0.0,E5 0.0,E6 0.0}\r\n"
                                      "DECL FDAT FP99999={TOOL_NO 0,BASE_NO 0,IPO_FRAME #BASE}\r\n");
        refused_dat(dat, "point XP99999 is declared but no motion");
    }
    {
        // A point without its FDAT.
        std::string dat = good_dat;
        const auto at = dat.find("DECL FDAT FP3=");
        dat.erase(at, dat.find("\r\n", at) + 2 - at);
        refused_dat(dat, "point XP3 has no FDAT FP3");
    }
}

}  // namespace
}  // namespace asmplan
