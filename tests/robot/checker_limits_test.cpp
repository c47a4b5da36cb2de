// SPDX-License-Identifier: Apache-2.0
// The program checkers accept exactly what the writers write, read call chains without
// recursion, and do not grow quadratically with the number of routines (issue: hardening, round
// two, item 5). Each defect class of that round has a case here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <fmt/format.h>

#include "util/errors.hpp"
#include "robot/jbi_reader.hpp"
#include "robot/krl_reader.hpp"
#include "robot/krl_writer.hpp"
#include "robot/urscript_reader.hpp"
#include "../support/bundled_program.hpp"
#include "../support/cli_run.hpp"

namespace asmplan {
namespace {

using testing::Program;

std::string refusal(const std::function<void()>& read) {
    try {
        read();
    } catch (const ValidationError& e) {
        return e.what();
    }
    return "";
}

// A routine job of the writer's own frame that calls `called` (none: ""), as CR LF text.
std::string routine_job(const std::string& name, const std::string& called) {
    std::string s = "/JOB\r\n//NAME " + name + "\r\n//POS\r\n///NPOS 0,0,0,0,0,0\r\n//INST\r\n///DATE 2026/12/17 08:00\r\n///ATTR SC,RW\r\n"
                    "///GROUP1 RB1\r\nNOP\r\n";
    if (!called.empty()) s += "CALL JOB:" + called + "\r\n";
    return s + "END\r\n";
}

TEST(CheckerLimits, AThirtyThousandJobCallChainIsReadWithoutRecursion) {
    testing::ScratchDir dir;
    constexpr int chain = 30000;
    auto name = [](int k) { return fmt::format("J{:07d}", k); };
    for (int k = 0; k < chain; ++k) std::ofstream(dir.path(name(k) + ".JBI"), std::ios::binary) << routine_job(name(k), k + 1 < chain ? name(k + 1) : "");
    const std::vector<JbiJob> jobs = read_jbi_job_set(dir.path(name(0) + ".JBI"));
    EXPECT_EQ(jobs.size(), static_cast<std::size_t>(chain));
    // The chain closed into a cycle is refused, naming the call.
    std::ofstream(dir.path(name(chain - 1) + ".JBI"), std::ios::binary) << routine_job(name(chain - 1), name(0));
    const std::string why = refusal([&] { read_jbi_job_set(dir.path(name(0) + ".JBI")); });
    EXPECT_NE(why.find("calls job J0000000, which is still running: a call cycle"), std::string::npos) << why;
}

TEST(CheckerLimits, TheInformCheckerAcceptsOnlyWhatTheWriterWrites) {
    const Program p("punching_machine");
    const std::string good = p.files.front().content;
    const std::string file = p.files.front().name;
    ASSERT_EQ(refusal([&] { read_jbi(good, file); }), "");
    auto refused = [&](const std::string& from, const std::string& to, const std::string& what) {
        std::string t = good;
        const auto at = t.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        t.replace(at, from.size(), to);
        const std::string why = refusal([&] { read_jbi(t, file); });
        EXPECT_NE(why.find(what), std::string::npos) << from << " -> " << to << ": " << why;
    };
    refused("EC00003=", "EC00003=x", "a station position is the positioner's two axes in whole pulses");
    refused("///DATE 2026/12/12 08:00", "///DATE 2026/12/12 08:00 ; DOUT", "is not a date of the form YYYY/MM/DD HH:MM");
    refused("///ATTR SC,RW,RJ", "///ATTR SC,RW,RJ,XX", "asmplan writes SC,RW (a standard job) or SC,RW,RJ");
    refused("///GROUP1 RB1", "///GROUP1 RB1 anything", "expected '///GROUP1 RB1'");
    refused("///GROUP2 ST1", "///GROUP2 ST9", "expected '///GROUP2 ST1'");
}

// A module with `count` routines, each called once from the main program.
std::pair<std::string, std::string> krl_with_routines(int count) {
    std::string src = "&ACCESS RVP\r\n&REL 1\r\nDEF MANY( )\r\n";
    for (const char* l : krl_ini_fold) src += std::string(l) + "\r\n";
    src += "PTP XP1\r\n";
    for (int k = 0; k < count; ++k) src += fmt::format("R{}( )\r\n", k);
    src += "END\r\n";
    for (int k = 0; k < count; ++k) src += fmt::format("\r\nDEF R{}( )\r\nWAIT SEC 0\r\nEND\r\n", k);
    const std::string dat = "&ACCESS RVP\r\n&REL 1\r\nDEFDAT MANY\r\n"
                            "DECL E6AXIS XP1={A1 0.0,A2 -90.0,A3 90.0,A4 0.0,A5 0.0,A6 0.0,E1 0.0,E2 0.0,E3 0.0,E4 0.0,E5 0.0,E6 0.0}\r\n"
                            "DECL FDAT FP1={TOOL_NO 0,BASE_NO 0,IPO_FRAME #BASE}\r\nENDDAT\r\n";
    return {src, dat};
}

TEST(CheckerLimits, TheKrlCheckerReadsManyRoutinesAndRefusesRecursion) {
    // 20,000 routines: each name is looked up once in a set (the count is what matters here; the
    // time is measured by the checker benchmark, not asserted).
    const auto module_and_data = krl_with_routines(20000);
    const std::string& src = module_and_data.first;
    const std::string& dat = module_and_data.second;
    const KrlModule module = read_krl(src, "MANY.src", dat, "MANY.dat");
    EXPECT_EQ(module.subprograms.size(), 20000u);
    // A routine that calls itself, or another: asmplan's routines call nothing.
    std::string recursive = src;
    recursive.replace(recursive.rfind("WAIT SEC 0\r\n"), 12, "WAIT SEC 0\r\nR19999( )\r\n");
    const std::string why = refusal([&] { read_krl(recursive, "MANY.src", dat, "MANY.dat"); });
    EXPECT_NE(why.find("a call of R19999( ) in a subprogram"), std::string::npos) << why;
}

TEST(CheckerLimits, TheUrscriptCheckerReadsManyFunctions) {
    std::string script = "# many functions\ndef asmplan_many():\n";
    for (int k = 0; k < 20000; ++k) script += fmt::format("  def f{}():\n    sleep(0.01)\n  end\n", k);
    for (int k = 0; k < 20000; ++k) script += fmt::format("  f{}()\n", k);
    script += "end\nasmplan_many()\n";
    EXPECT_EQ(read_urscript(script, "asmplan_many.script").functions.size(), 20000u);
}

}  // namespace
}  // namespace asmplan
