// SPDX-License-Identifier: Apache-2.0
// INFORM jobs: they follow Mishra and Deb 2017 Figure 9 and pass the reader; the reader rejects
// hand-broken jobs; the cell's controller parameters and pulse positions are written. URScript
// and KRL have their own files (urscript_test.cpp, krl_test.cpp).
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

TEST(Inform, TheFirstPartFollowsFigure9) {
    const Program p("fourteen_component");
    const JbiJob job = read_jbi(p.files.front().content, p.files.front().name);
    EXPECT_EQ(job.name, "FOURTEEN");
    const std::vector<std::string> ops = job.operations();
    // The routines are the product's own jobs: 3 letters of its main job, 2 hex digits, a code.
    auto call = [](const char* routine) { return "CALL JOB:" + routine_job_name("FOURTEEN", routine); };
    EXPECT_EQ(call(routine::open_gripper).size(), std::string("CALL JOB:").size() + 8);
    EXPECT_EQ(call(routine::open_gripper).rfind("CALL JOB:FOU", 0), 0u);
    const auto init = std::find(ops.begin(), ops.end(), call(routine::init));
    ASSERT_NE(init, ops.end());
    // Figure 9: init, safe point, above part, open gripper, linear approach, close, lift,
    // above fixture, open fixture, place, close fixture, release, retreat.
    const std::vector<std::string> figure9{call(routine::init), "MOVJ", "MOVJ", call(routine::open_gripper), "MOVL",
                                           call(routine::close_gripper), "MOVL", "MOVJ", call(routine::open_fixture), "MOVL",
                                           call(routine::close_fixture), call(routine::open_gripper), "MOVL"};
    ASSERT_GE(static_cast<std::size_t>(ops.end() - init), figure9.size());
    for (std::size_t k = 0; k < figure9.size(); ++k)
        EXPECT_EQ((init + static_cast<long>(k))->rfind(figure9[k], 0), 0u) << "instruction " << k << ": " << *(init + static_cast<long>(k));
    // Speeds as in Figure 9; the tool mounted before the first part used C00000-C00002.
    // (With the rotating fixture, a second group: the station holds still in the same move.)
    EXPECT_EQ(init[1], "MOVJ C00003 VJ=50.00 +MOVJ EC00003 VJ=50.00");
    EXPECT_NE(init[4].find("V=93.0"), std::string::npos);
    // The comments of Figure 9 are there.
    const std::string& text = p.files.front().content;
    EXPECT_NE(text.find("'initialize model of component 1\r\n"), std::string::npos);
    // Figure 9's longer comments are wrapped to the controller's 32 characters.
    EXPECT_NE(text.find("'Move Robot's TCP to a safe\r\n'intermediate point\r\n"), std::string::npos);
    EXPECT_NE(text.find("'Open assembly fixture\r\n"), std::string::npos);
}

TEST(Inform, TheReaderAcceptsEveryGeneratedJob) {
    for (const std::string name :
         {"motor_drive", "punching_machine", "fourteen_component", "eccentric_milling", "wall_rack", "rocker_arm"})
        for (const bool rotating : {true, false}) {
            const Program p(name, nullptr, rotating);
            std::set<std::string> written;
            for (const auto& f : p.files) {
                const JbiJob job = read_jbi(f.content, f.name);
                EXPECT_EQ(job.name + ".JBI", f.name);
                written.insert(job.name);
            }
            // Every called job is written, and the main job's NPOS matches its moves.
            const JbiJob main = read_jbi(p.files.front().content, "main");
            for (const auto& c : main.calls) EXPECT_TRUE(written.count(c)) << c;
            // As a job set on disk, as `program --check` reads it: every file is one of it.
            const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                              fmt::format("asmplan_jobset_{}_{}_{}", ::getpid(), name, rotating);
            std::filesystem::create_directories(dir);
            for (const auto& f : p.files) std::ofstream(dir / f.name, std::ios::binary) << f.content;
            EXPECT_EQ(read_jbi_job_set((dir / p.files.front().name).string()).size(), p.files.size()) << name;
            std::filesystem::remove_all(dir);
            int moves = 0, stations = 0;
            for (const auto& m : p.motions.motions) {
                moves += m.kind == Motion::Kind::MoveJoint || m.kind == Motion::Kind::MoveLinear;
                stations += m.kind == Motion::Kind::Station;
            }
            // With the positioner as a second group every move moves both: a position of each
            // per robot move and per station move.
            const bool group = rotating && stations > 0;
            EXPECT_EQ(main.station_group, group);
            EXPECT_EQ(main.robot_positions, moves + (group ? stations : 0));
            EXPECT_EQ(main.station_positions, group ? moves + stations : 0);
            // One ///TOOL number per tool the program holds, and 0 for the moves before the first.
            std::set<std::string> tools;
            for (const auto& m : p.motions.motions)
                if (m.kind == Motion::Kind::MoveJoint || m.kind == Motion::Kind::MoveLinear) tools.insert(m.tool);
            EXPECT_EQ(main.tools.size(), tools.size()) << name;
            EXPECT_TRUE(main.tools.count(0)) << name;
        }
}

TEST(Inform, ToolChangesInTheJobMatchTheSequence) {
    const Program p("punching_machine");
    const JbiJob main = read_jbi(p.files.front().content, "main");
    const auto releases = std::count(main.calls.begin(), main.calls.end(), routine_job_name("PUNCHING", routine::release_tool));
    const auto picks = std::count(main.calls.begin(), main.calls.end(), routine_job_name("PUNCHING", routine::pick_tool));
    EXPECT_EQ(releases, 6);  // the optimum's 6 tool changes
    EXPECT_EQ(picks, 7);     // and the first tool
    // Its 3 direction changes are 3 station moves, each pairing with a robot position.
    EXPECT_EQ(main.station_positions, main.robot_positions);
    int reorientations = 0;
    for (const auto& m : p.motions.motions) reorientations += m.kind == Motion::Kind::Station;
    EXPECT_EQ(reorientations, 3);
    // One ///TOOL number per tool the optimum holds, and 0 before the first.
    std::set<std::string> held;
    for (const auto& m : p.motions.motions)
        if (!m.tool.empty()) held.insert(m.tool);
    EXPECT_EQ(main.tools.size(), held.size() + 1);
}

// Breaks one thing in a generated job and expects the reader's message.
void expect_rejected(std::string text, const std::function<void(std::string&)>& edit, const std::string& fragment) {
    edit(text);
    try {
        read_jbi(text, "broken.JBI");
        FAIL() << "accepted a job that should fail with: " << fragment;
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(Inform, TheReaderRejectsHandBrokenJobs) {
    const Program p("motor_drive");
    const std::string good = p.files.front().content;
    ASSERT_NO_THROW(read_jbi(good, "good"));
    expect_rejected(good, [](std::string& t) { t = std::regex_replace(t, std::regex("///NPOS ([0-9]+),"), "///NPOS 999,"); },
                    "///NPOS declares 999 C positions");
    expect_rejected(good, [](std::string& t) {
        const auto at = t.find("MOVJ C0000");
        t.replace(at, 10, "MOVJ C0999");
    }, "is not defined");
    expect_rejected(good, [](std::string& t) {
        const auto at = t.find("C00007=");
        const auto end = t.find("\r\n", at);
        t.erase(at, end - at + 2);
    }, "C00008 where C00007 was expected");
    expect_rejected(good, [](std::string& t) { t = std::regex_replace(t, std::regex("VJ=50.00"), "VJ=150.00", std::regex_constants::format_first_only); },
                    "VJ=150 is out of range [0.01, 100]");
    expect_rejected(good, [](std::string& t) { t.erase(t.rfind("END\r\n")); }, "the job has no END");
    expect_rejected(good, [](std::string& t) { t = std::regex_replace(t, std::regex("\r\n"), "\n"); }, "does not end with CR LF");
    expect_rejected(good, [](std::string& t) { t.replace(t.find("//NAME MOTOR"), 12, "//NAME MOTORDRIVE1"); }, "job name 'MOTORDRIVE1'");
    expect_rejected(good, [](std::string& t) {
        const auto at = t.find("NOP\r\n");
        t.insert(at + 5, "TIMER T=700.00\r\n");
    }, "T=700 is out of range");
    expect_rejected(good, [](std::string& t) {
        const auto at = t.find("NOP\r\n");
        t.insert(at + 5, t.find("///GROUP2") == std::string::npos ? "MOVL C00000 V=93.0 PL=9\r\n"
                                                                  : "MOVL C00000 V=93.0 PL=9 +MOVJ EC00000 VJ=50.00\r\n");
    }, "PL=9 is out of range [0, 8]");
    expect_rejected(good, [](std::string& t) { t = std::regex_replace(t, std::regex("///TOOL 0"), "///TOOL 64"); }, "is not ///TOOL 0..63");
    // ///RCONF as YRC1000 and DX200 write it: 24 fields, each 0 or 1.
    expect_rejected(good, [](std::string& t) { t = std::regex_replace(t, std::regex("///RCONF [^\r]*"), "///RCONF 0,0,0,0,0,0,0,0"); },
                    "///RCONF needs the 24 fields");
    expect_rejected(good, [](std::string& t) { t.replace(t.find("///RCONF 0"), 10, "///RCONF 2"); }, "each 0 or 1");
    // Cartesian positions belong to a relative job that names its frame.
    expect_rejected(good, [](std::string& t) { t.replace(t.find("////FRAME ROBOT\r\n"), 17, ""); }, "names its frame (////FRAME)");
    expect_rejected(good, [](std::string& t) { t.replace(t.find("///ATTR SC,RW,RJ"), 16, "///ATTR SC,RW"); },
                    "////FRAME in a job that is not relative");
    expect_rejected(good, [](std::string& t) {
        t.replace(t.find("///ATTR SC,RW,RJ"), 16, "///ATTR SC,RW");
        t.replace(t.find("////FRAME ROBOT\r\n"), 17, "");
    }, "Cartesian positions in a standard job");
    expect_rejected(good, [](std::string& t) { t.replace(t.find("////FRAME ROBOT"), 15, "////FRAME TABLE"); }, "is not a frame of a relative job");
    expect_rejected(good, [](std::string& t) {
        const auto at = t.find("C00003=");
        t.insert(t.find(',', at), "x");
    }, "a Cartesian position is X,Y,Z");
    // A job of two groups: a bare robot move, or mismatched pairs, are refused.
    const Program rotating("punching_machine", nullptr, true);
    const std::string grouped = rotating.files.front().content;
    ASSERT_NO_THROW(read_jbi(grouped, "grouped"));
    expect_rejected(grouped, [](std::string& t) {
        const auto at = t.find(" +MOVJ EC");
        t.erase(at, t.find("\r\n", at) - at);
    }, "moves both in every move");
    expect_rejected(grouped, [](std::string& t) {
        const auto at = t.find("+MOVJ EC00001");
        t.replace(at, 13, "+MOVJ EC00000");
    }, "is paired with EC00000");
}

// The controller's own settings: the positioner's pulses per degree, the unit of V=, the tool
// file numbers. 93 mm/s is 93 * 60 / 10 = 558 cm/min; a 90-degree tilt at 1,000 pulses per
// degree is EC=90000.
TEST(Inform, ControllerParametersOfTheCellAreWritten) {
    Program p("punching_machine");
    Workcell cell = p.cell;
    cell.v_unit = "cm/min";
    cell.station_pulses_per_degree = 1000;
    std::set<std::string> tools;
    for (const auto& m : p.motions.motions)
        if (!m.tool.empty()) tools.insert(m.tool);
    int n = 10;
    for (const auto& t : tools) cell.tool_numbers[t] = n++;
    const std::string text = make_program_writer("inform")->write(p.motions, cell, "2026/12/12 08:00").front().content;
    const JbiJob job = read_jbi(text, "job");
    EXPECT_NE(text.find(" V=558.0 "), std::string::npos);
    EXPECT_EQ(text.find(" V=93.0 "), std::string::npos);
    EXPECT_TRUE(text.find("=90000,0\r\n") != std::string::npos || text.find("=-90000,0\r\n") != std::string::npos ||
                text.find("=0,90000\r\n") != std::string::npos || text.find("=0,-90000\r\n") != std::string::npos ||
                text.find("=18000") != std::string::npos);
    std::set<int> expected{0};
    for (int k = 10; k < n; ++k) expected.insert(k);
    EXPECT_EQ(job.tools, expected);
}

TEST(JobNames, ProductNamesBecomeValidJobNames) {
    EXPECT_EQ(job_name_for("punching_machine"), "PUNCHING");
    EXPECT_EQ(job_name_for("fourteen_component"), "FOURTEEN");
    EXPECT_EQ(job_name_for("wall_rack"), "WALL");
    // Words are kept until one of 4 or more letters has been taken, then cut to 8.
    EXPECT_EQ(job_name_for("a_b_c_defghijk"), "A_B_C");
    // A job name cannot start with a digit; a name that must be cut ends in a hash of the whole
    // name, so products that differ only after the cut get different jobs.
    const std::string printer = job_name_for("3d printer");
    EXPECT_EQ(printer.substr(0, 4), "J3D_");
    EXPECT_TRUE(valid_job_name(printer));
    EXPECT_NE(printer, job_name_for("3d printers"));
    EXPECT_NE(job_name_for("cnt100000"), job_name_for("cnt1000000"));
    EXPECT_TRUE(valid_job_name(job_name_for("cnt100000")));
    EXPECT_TRUE(valid_job_name("OPENGRP"));
    EXPECT_FALSE(valid_job_name("OPEN_GRIPPER"));  // 12 characters: over the limit
    EXPECT_FALSE(valid_job_name("opengrp"));
}

// ///POSTYPE PULSE: the controller's pulses per degree are a controller parameter no maker
// publishes, so the test gives its own (distinct per axis, one negative, to catch a mix-up).
TEST(Inform, PulsePositionsAreTheSolvedAnglesInPulses) {
    Program p("punching_machine");
    p.cell.arm = bundled_robot("motoman_gp7");
    p.cell.arm_ref = "motoman_gp7";
    const std::array<double, 6> ppd{1100.5, 1200.25, -950, 800, 700, 450};
    p.cell.pulses_per_degree = ppd;
    p.cell.pulse_positions = true;
    const std::vector<int> seq = run_solver("exact", p.pb, make_objective("lakshman", p.pb), StopCondition{}, SolverOptions{}).best;
    const MotionProgram motions = build_motions(plan_tasks(p.pb, seq, evaluate(p.pb, seq, true), p.cell), p.cell);
    const std::string text = make_program_writer("inform")->write(motions, p.cell, "2026/12/16 09:00").front().content;
    const JbiJob job = read_jbi(text, "PUNCHING.JBI");
    EXPECT_TRUE(job.robot_pulse);
    EXPECT_EQ(text.find("///RECTAN"), std::string::npos);
    // C00000 is the first move's angles; every robot move's angles appear in order.
    std::vector<std::string> expected;
    for (const Motion& m : motions.motions) {
        if (m.kind != Motion::Kind::MoveJoint && m.kind != Motion::Kind::MoveLinear) continue;
        ASSERT_TRUE(m.joints);
        std::string values;
        for (std::size_t k = 0; k < 6; ++k)
            values += (k ? "," : "") + std::to_string(static_cast<long>(std::lround((*m.joints)[k] * ppd[k])));
        expected.push_back(values);
    }
    ASSERT_FALSE(expected.empty());
    EXPECT_NE(text.find("\r\nC00000=" + expected.front() + "\r\n"), std::string::npos) << expected.front();
    std::size_t at = 0, found = 0;
    for (const std::string& values : expected) {
        const std::size_t next = text.find("=" + values + "\r\n", at);
        if (next == std::string::npos) break;
        at = next + 1;
        ++found;
    }
    EXPECT_EQ(found, expected.size());
    // A pulse position with a fraction is not one.
    std::string broken = text;
    const std::size_t first = broken.find("C00000=");
    broken.insert(broken.find(',', first), ".5");
    EXPECT_THROW(read_jbi(broken, "PUNCHING.JBI"), ValidationError);
}

}  // namespace
}  // namespace asmplan
