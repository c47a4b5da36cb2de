// SPDX-License-Identifier: Apache-2.0
// The command line, in-process: exit codes and messages for users.
#include "cli/cli.hpp"
#include "cli/cli_docs.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../support/paths.hpp"

namespace asmplan {
namespace {

struct CliRun {
    int code;
    std::string out, err;
};

CliRun run(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    const int code = run_cli(args, out, err);
    return {code, out.str(), err.str()};
}

// A temporary directory that cleans itself.
class TempDir {
public:
    TempDir() : path_(std::filesystem::temp_directory_path() / ("asmplan_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++))) {
        std::filesystem::create_directories(path_);
    }
    ~TempDir() { std::filesystem::remove_all(path_); }
    std::string path(const std::string& name) const { return (path_ / name).string(); }
    std::string write(const std::string& name, const std::string& text) const {
        const auto p = path_ / name;
        std::ofstream(p) << text;
        return p.string();
    }

private:
    static inline int counter_ = 0;
    std::filesystem::path path_;
};

TEST(Cli, VersionUnknownSubcommandAndGlobalOptionsAnywhere) {
    const CliRun version = run({"--version"});
    EXPECT_EQ(version.code, exit_ok);
    EXPECT_EQ(version.out.rfind("asmplan 0.1.0\n", 0), 0u) << version.out;
    EXPECT_NE(version.out.find("\nrules: "), std::string::npos);
    const CliRun unknown = run({"frobnicate", "x"});
    EXPECT_EQ(unknown.code, exit_bad_input);
    EXPECT_NE(unknown.err.find("unknown subcommand 'frobnicate'"), std::string::npos) << unknown.err;
    const CliRun none = run({});
    EXPECT_EQ(none.code, exit_bad_input);
    EXPECT_NE(none.err.find("subcommand is required"), std::string::npos) << none.err;
    // --quiet before or after the subcommand.
    const std::string product = testing::product_path("motor_drive");
    EXPECT_EQ(run({"--quiet", "check", product}).code, exit_ok);
    const CliRun after = run({"check", product, "--quiet"});
    EXPECT_EQ(after.code, exit_ok) << after.err;
    EXPECT_EQ(after.out, run({"check", product}).out);
}

// The man page and the completion are written from the CLI definition: every subcommand and
// every option of `solve --help` is in them.
TEST(Cli, ManPageAndCompletionCoverEverySubcommand) {
    const std::string man = man_page(), completion = bash_completion();
    auto roff = [](const std::string& text) {  // roff writes each '-' as "\-"
        std::string out;
        for (char c : text) out += c == '-' ? std::string("\\-") : std::string(1, c);
        return out;
    };
    for (const char* cmd : {"check", "eval", "solve", "compare", "select-tools", "taskplan", "program", "plan", "report", "graph",
                            "subassemblies", "relations", "db", "algorithms", "objectives"}) {
        EXPECT_NE(man.find(".SS " + roff(cmd) + "\n"), std::string::npos) << cmd;
        EXPECT_NE(completion.find(std::string("\"") + cmd + "\") words="), std::string::npos) << cmd;
    }
    EXPECT_NE(man.find(".SS db import\n"), std::string::npos);
    EXPECT_NE(completion.find("\"db import\") words=\""), std::string::npos);
    const std::string help = run({"solve", "--help"}).out;
    for (const char* option : {"--time-limit", "--max-evaluations", "--preset", "--select-tools", "--list"}) {
        ASSERT_NE(help.find(option), std::string::npos) << option;
        EXPECT_NE(man.find(roff(option)), std::string::npos) << option;
        EXPECT_NE(completion.find(option), std::string::npos) << option;
    }
}

TEST(Cli, CheckAcceptsABundledProduct) {
    const CliRun r = run({"check", testing::product_path("motor_drive")});
    EXPECT_EQ(r.code, exit_ok);
    EXPECT_NE(r.out.find("12 parts"), std::string::npos);
    EXPECT_NE(r.out.find("ok: a feasible sequence exists"), std::string::npos);
}

TEST(Cli, EveryBadInputGivesExitCode2AndAMessage) {
    TempDir dir;
    struct Case {
        std::string file, text, fragment;
    };
    const std::vector<Case> cases{
        {"size.json", R"({"parts": [{"id": 1}, {"id": 2}], "precedence": [[0,0]]})", "precedence: has 1 rows"},
        {"dir.json", R"({"parts": [{"id": 1, "directions": ["z"]}], "precedence": [[0]]})", "unknown direction label 'z'"},
        {"dup.json", R"({"parts": [{"id": 1}, {"id": 1}], "precedence": [[0,0],[0,0]]})", "duplicate id 1"},
        {"self.json", R"({"parts": [{"id": 1}], "precedence": [[1]]})", "its own predecessor"},
        {"range.json", R"({"parts": [{"id": 1}, {"id": 2}], "precedence": [[0,0],[3,0]]})", "value 3 out of range"},
        {"syntax.json", "{\"parts\": [\n{\"id\": 1\n]}", "syntax.json:3:1: malformed JSON"},
    };
    for (const auto& c : cases) {
        const std::string path = dir.write(c.file, c.text);
        for (const std::string cmd : {"check", "solve"}) {
            const CliRun r = run({cmd, path});
            EXPECT_EQ(r.code, exit_bad_input) << cmd << " " << c.file;
            const std::string all = r.out + r.err;
            EXPECT_NE(all.find(c.fragment), std::string::npos) << cmd << " " << c.file << ": " << all;
            EXPECT_NE(all.find(c.file), std::string::npos) << all;
        }
    }
}

// No feasible sequence is no bad input: exit code 1 (README), with the parts that block each
// other, from every command.
TEST(Cli, NoFeasibleSequenceIsExitOneWithTheBlockingParts) {
    TempDir dir;
    const std::string path = dir.write("blocked.json", R"({"parts": [{"id": 1, "directions": ["+z"]}, {"id": 2, "directions": ["+z"]}],
        "precedence": [[0,0],[0,0]], "interference": {"+z": [[0,1],[1,0]]}})");
    for (const std::string cmd : {"check", "solve"}) {
        const CliRun r = run({cmd, path});
        EXPECT_EQ(r.code, exit_no_plan) << cmd;
        const std::string all = r.out + r.err;
        EXPECT_NE(all.find("blocked.json"), std::string::npos) << all;
        EXPECT_NE(all.find("no feasible sequence: parts 1, 2 cannot all go in"), std::string::npos) << all;
        EXPECT_NE(all.find("part 1 collides along +z by 2; part 2 collides along +z by 1"), std::string::npos) << all;
    }
}

TEST(Cli, WallRackAsPrintedHasNoFeasibleSequence) {
    const CliRun r = run({"check", std::string(ASMPLAN_DATA_DIR) + "/../tests/data/wall_rack_as_printed.json"});
    EXPECT_EQ(r.code, exit_no_plan);
    EXPECT_NE(r.out.find("no feasible sequence"), std::string::npos);
}

// Each dialect's README example: a bundled cell whose arm reads it, a plan in that dialect by
// default, and its checker; another arm's dialect is refused with exit 2, naming the arm.
TEST(Cli, EveryDialectHasACellAndTheArmsOwnDialectOnly) {
    TempDir dir;
    const std::string product = testing::product_path("punching_machine");
    const std::string cells = std::string(ASMPLAN_DATA_DIR) + "/workcells/";
    const struct {
        const char* cell;
        const char* main_file;
    } cases[] = {{"punching_machine.json", "PUNCHING.JBI"}, {"punching_machine_ur5e.json", "asmplan_punching.script"},
                 {"punching_machine_kr6.json", "punching_machine.src"}};
    for (const auto& c : cases) {
        const std::string out = dir.path(std::string("out_") + c.cell);
        CliRun r = run({"plan", product, "--workcell", cells + c.cell, "--out", out, "--date", "2026/12/17 08:00"});
        ASSERT_EQ(r.code, exit_ok) << c.cell << ": " << r.err;
        EXPECT_NE(r.out.find(std::string("wrote ") + out + "/" + c.main_file), std::string::npos) << r.out;
        r = run({"program", "--check", out + "/" + c.main_file});
        EXPECT_EQ(r.code, exit_ok) << c.cell << ": " << r.err;
        EXPECT_NE(r.out.find(": ok: "), std::string::npos) << r.out;
    }
    // The INFORM job against its cell's arm: every position reachable in the ///RCONF written;
    // the first run's type turned to no-flip, which some of its positions cannot take: refused,
    // naming the first such position.
    const std::string job = dir.path("out_punching_machine.json") + "/PUNCHING.JBI";
    CliRun r = run({"program", "--check", job, "--workcell", cells + "punching_machine.json"});
    EXPECT_EQ(r.code, exit_ok) << r.err;
    EXPECT_NE(r.out.find("robot positions reachable by the Yaskawa Motoman GP7 in the configuration written"), std::string::npos) << r.out;
    {
        std::ifstream in(job, std::ios::binary);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const auto at = text.find("///RCONF 0,");
        ASSERT_NE(at, std::string::npos);
        text.replace(at, 11, "///RCONF 1,");
        std::ofstream(job, std::ios::binary) << text;
    }
    r = run({"program", "--check", job, "--workcell", cells + "punching_machine.json"});
    EXPECT_EQ(r.code, exit_bad_input) << r.out;
    EXPECT_NE(r.err.find(": ///RCONF 1,0,0,0,0,0 is a configuration in which the Yaskawa Motoman GP7 cannot reach it"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("PUNCHING.JBI: C000"), std::string::npos) << r.err;
    r = run({"plan", product, "--dialect", "urscript"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("the cell's arm is the Yaskawa Motoman GP7"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("which reads inform"), std::string::npos) << r.err;
    r = run({"plan", product, "--workcell", cells + "punching_machine_ur5e.json", "--dialect", "krl"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("Universal Robots UR5e"), std::string::npos) << r.err;
    // A KRL module is checked with its data list; without it the check says so.
    const std::string src = dir.path("out_punching_machine_kr6.json") + "/punching_machine.src";
    std::filesystem::remove(dir.path("out_punching_machine_kr6.json") + "/punching_machine.dat");
    r = run({"program", "--check", src});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("its data list"), std::string::npos) << r.err;
}

TEST(Cli, MissingFileAndBadUsage) {
    CliRun r = run({"check", "/nonexistent.json"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("/nonexistent.json: cannot open"), std::string::npos);
    r = run({"frobnicate"});
    EXPECT_EQ(r.code, exit_bad_input);
    r = run({"solve", testing::product_path("motor_drive"), "--algo", "nosuch"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("unknown algorithm 'nosuch' (algorithms: exact"), std::string::npos);
    r = run({"eval", testing::product_path("motor_drive"), "--sequence", "1,2,3"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("sequence has 3 parts; the product has 12"), std::string::npos);
    r = run({"solve", testing::product_path("motor_drive"), "--seed", "-1"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("a seed is an integer in [0, 2^64-1]; got -1"), std::string::npos) << r.err;
    r = run({"solve", testing::product_path("motor_drive"), "--param", "max_states=-4"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("`exact.max_states` must lie in"), std::string::npos);
}

TEST(Cli, EvalPrintsCountsAndObjectives) {
    const CliRun r = run({"eval", testing::product_path("fourteen_component"), "--sequence", "1,2,3,4,5,6,7,8,9,10,11,12,13,14",
                       "--json"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["metrics"]["tool_changes"], 7);
    EXPECT_EQ(j["metrics"]["stability_index"], 9);
    EXPECT_EQ(j["metrics"]["steps"].size(), 14u);
    bool found = false;
    for (const auto& o : j["objectives"])
        if (o["id"] == "mishra-deb") {
            EXPECT_NEAR(o["value"].get<double>(), 1.5269, 5e-5);
            found = true;
        }
    EXPECT_TRUE(found);
}

TEST(Cli, SolveExactJson) {
    const CliRun r = run({"solve", testing::product_path("punching_machine"), "--algo", "exact", "--objective", "lakshman",
                       "--list", "3", "--json"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "optimal");
    EXPECT_EQ(j["exact"]["feasible_sequences"], 870912);
    EXPECT_EQ(j["exact"]["optimal_sequences"], 3072);
    EXPECT_EQ(j["exact"]["optimal_list"].size(), 3u);
    EXPECT_EQ(j["metrics"]["direction_changes"].get<int>() + j["metrics"]["tool_changes"].get<int>(), 9);
}

TEST(Cli, TheBestAndTheFront) {
    CliRun r = run({"solve", testing::product_path("punching_machine"), "--algo", "exact", "--objective", "lakshman", "--best",
                    "3", "--json"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["ranked"].size(), 3u);
    EXPECT_TRUE(j["ranking_proven"].get<bool>());
    EXPECT_EQ(j["ranked"][0]["sequence"], j["sequence"]);
    // lakshman is 0.0005 (n_d + n_t): the optimum has 9 changes, the next values 10 and 11.
    for (int k = 0; k < 3; ++k) {
        const auto& m = j["ranked"][static_cast<std::size_t>(k)]["metrics"];
        EXPECT_EQ(m["direction_changes"].get<int>() + m["tool_changes"].get<int>(), 9 + k);
    }
    r = run({"solve", testing::product_path("fourteen_component"), "--pareto", "direction,tool", "--json"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["exact"].get<bool>());
    EXPECT_TRUE(j["complete"].get<bool>());
    ASSERT_FALSE(j["front"].empty());
    for (const auto& point : j["front"]) {
        EXPECT_EQ(point["values"]["direction"], point["metrics"]["direction_changes"]);
        EXPECT_EQ(point["values"]["tool"], point["metrics"]["tool_changes"]);
    }
    r = run({"solve", testing::product_path("fourteen_component"), "--pareto", "direction,speed"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("unknown criterion 'speed'"), std::string::npos) << r.err;
    r = run({"solve", testing::product_path("fourteen_component"), "--pareto", "direction,tool", "--best", "2"});
    EXPECT_EQ(r.code, exit_bad_input);
    r = run({"compare", testing::product_path("fourteen_component"), "--pareto", "direction,tool", "--runs", "2",
             "--max-evaluations", "2000", "--json"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["runs"].size(), 2u);
    for (const auto& run : j["runs"]) {
        EXPECT_LE(run["ratio"].get<double>(), 1.0 + 1e-12);
        EXPECT_LE(run["exact_points_found"].get<int>(), j["exact_points"].get<int>());
    }
}

TEST(Cli, CompareAndSweep) {
    CliRun r = run({"compare", testing::product_path("motor_drive"), "--algos", "cs,ga", "--runs", "4", "--threads", "2",
                    "--max-evaluations", "300", "--json", "--history"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["global_best_source"], "exact");
    EXPECT_NEAR(j["global_best"].get<double>(), 0.006, 1e-12);
    EXPECT_EQ(j["summaries"].size(), 2u);
    EXPECT_EQ(j["runs"].size(), 8u);
    EXPECT_FALSE(j["runs"][0]["history"].empty());
    r = run({"compare", testing::product_path("motor_drive"), "--algos", "cs", "--runs", "3", "--sweep", "p_w=0.1,0.3"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    EXPECT_NE(r.out.find("Average of the best fitness"), std::string::npos);
    r = run({"compare", testing::product_path("motor_drive"), "--algos", "cs", "--runs", "3", "--sweep", "nosuch=1"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("has no parameter 'nosuch'"), std::string::npos);
    r = run({"compare", testing::product_path("motor_drive"), "--algos", "cs", "--param", "bogus=1"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("none of the algorithms has a parameter 'bogus'"), std::string::npos);
}

TEST(Cli, AlgorithmsListsTheRegistry) {
    const CliRun r = run({"algorithms", "--json"});
    ASSERT_EQ(r.code, exit_ok);
    const auto j = nlohmann::json::parse(r.out);
    std::vector<std::string> ids;
    for (const auto& a : j) ids.push_back(a["id"]);
    EXPECT_EQ(ids, (std::vector<std::string>{"exact", "bnb", "ga", "sa", "gsa", "cs", "ics", "aco", "aco-shell", "pso", "ihs", "random", "ils"}));
}

TEST(Cli, SolveWithAHeuristic) {
    const CliRun r = run({"solve", testing::product_path("punching_machine"), "--algo", "cs", "--seed", "7", "--json"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "feasible");
    EXPECT_EQ(j["seed"], 7);
    EXPECT_TRUE(j["metrics"]["feasible"].get<bool>());
}

TEST(Cli, PlanProgramAndTaskplan) {
    TempDir dir;
    const std::string out_dir = dir.write("x", "") + "_jobs";
    CliRun r = run({"plan", testing::product_path("punching_machine"), "--select-tools", "--out", out_dir, "--json"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "optimal");
    EXPECT_GT(j["cycle_time"]["total_seconds"].get<double>(), 0);
    EXPECT_EQ(j["program_files"][0], "PUNCHING.JBI");
    r = run({"program", "--check", out_dir + "/PUNCHING.JBI"});
    EXPECT_EQ(r.code, exit_ok) << r.err;
    EXPECT_NE(r.out.find("ok: job PUNCHING"), std::string::npos);
    // A plan file from `solve --json` drives `program`.
    const std::string plan = dir.write("plan.json", run({"solve", testing::product_path("punching_machine"), "--json"}).out);
    const std::string ur5e_cell = std::string(ASMPLAN_DATA_DIR) + "/workcells/punching_machine_ur5e.json";
    r = run({"program", testing::product_path("punching_machine"), "--plan", plan, "--workcell", ur5e_cell, "--out", out_dir});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    // The UR5e cell's own dialect, without asking for it.
    EXPECT_NE(r.out.find("asmplan_punching.script"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("cycle time:"), std::string::npos);
    r = run({"taskplan", testing::product_path("motor_drive"), "--sequence", "1,5,3,2,11,7,8,4,9,12,6,10", "--json"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    j = nlohmann::json::parse(r.out);
    int changes = 0;
    for (const auto& t : j["tasks"]) changes += t["type"] == "tool-change";
    EXPECT_EQ(changes, 8);  // the GA sequence of Lakshman and Yatindra 2017 has 8 tool changes
    // Bad input: an infeasible sequence, an unknown dialect, a broken job.
    r = run({"program", testing::product_path("motor_drive"), "--sequence", "12,11,10,9,8,7,6,5,4,3,2,1", "--out", out_dir});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("the sequence is not feasible"), std::string::npos) << r.err;
    r = run({"program", testing::product_path("punching_machine"), "--plan", plan, "--dialect", "rapid", "--out", out_dir});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("unknown dialect 'rapid' (dialects: inform, urscript, krl)"), std::string::npos) << r.err;
    const std::string broken = dir.write("B.JBI", "/JOB\r\n//NAME B\r\n");
    r = run({"program", "--check", broken});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("B.JBI:3: expected '//POS'"), std::string::npos) << r.err;
    std::filesystem::remove_all(out_dir);
}

TEST(Cli, SubassembliesOfTheRockerArm) {
    const std::string rocker = testing::product_path("rocker_arm");
    const CliRun r = run({"subassemblies", rocker});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("foundation part 20 (Shell"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("radial subassemblies: S_r1(8, 9, 10, 11, 12, 14), S_r2(15)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("only in the product: S_a2(2, 4) axial"), std::string::npos) << r.out;
    const CliRun j = run({"subassemblies", rocker, "--json"});
    ASSERT_EQ(j.code, 0);
    const auto doc = nlohmann::json::parse(j.out);
    EXPECT_EQ(doc["foundation"], 20);
    EXPECT_EQ(doc["identified"].size(), 10u);
    EXPECT_EQ(doc["only_given"].size(), 1u);
    // A product without a shell model is a usage error naming the file.
    const CliRun plain = run({"subassemblies", testing::product_path("motor_drive")});
    EXPECT_EQ(plain.code, 2);
    EXPECT_NE(plain.err.find("motor_drive.json: product 'motor_drive' has no shell model"), std::string::npos) << plain.err;
    EXPECT_EQ(run({"relations", testing::product_path("motor_drive")}).code, 2);
}

TEST(Cli, SubassembliesWriteGivesAProductThatPlansWithTheIdentifiedGroups) {
    TempDir dir;
    const std::string written = dir.write("identified.json", "");
    const CliRun r = run({"subassemblies", testing::product_path("rocker_arm"), "--write", written});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote " + written), std::string::npos) << r.out;
    const CliRun again = run({"subassemblies", written});
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_NE(again.out.find("the product's own list is the same"), std::string::npos) << again.out;
    const auto doc = nlohmann::json::parse(std::ifstream(written));
    EXPECT_EQ(doc["subassemblies"].size(), 10u);
    EXPECT_EQ(doc["shell"]["foundation"], 20);
    EXPECT_NE(doc["provenance"]["subassemblies"].get<std::string>().find("identified by `asmplan subassemblies`"),
              std::string::npos);
    // Splitting S_a2(2,4) only removes separations that could be counted, so the optimum of
    // equation 5 cannot rise above the paper list's S = 3.
    const auto solved = nlohmann::json::parse(run({"solve", written, "--algo", "exact", "--json"}).out);
    EXPECT_EQ(solved["status"], "optimal");
    EXPECT_LE(solved["value"].get<double>(), 3.0);
    const CliRun nowhere = run({"subassemblies", testing::product_path("rocker_arm"), "--write", dir.write("x", "") + "/no/such.json"});
    EXPECT_EQ(nowhere.code, 2) << nowhere.err;
}

TEST(Cli, RelationsPrintsFigureFourAndItsDifferencesFromTheModel) {
    const std::string rocker = testing::product_path("rocker_arm");
    const CliRun r = run({"relations", rocker});
    ASSERT_EQ(r.code, 0) << r.err;
    // Row 20 of Figure 4 as the paper prints it.
    EXPECT_NE(r.out.find(" 20\t0 1 0\t0 1 0\t0 1 0\t0 1 0\t0 1-1\t0 1-1\t0 2-1\t1 2-1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("47 cells of the given matrix differ from the model's"), std::string::npos) << r.out;
    const auto built = nlohmann::json::parse(run({"relations", rocker, "--built", "--json"}).out);
    EXPECT_EQ(built["matrix"], "model");
    EXPECT_EQ(built["relation_matrix"][6][7], "1-1 0");  // part 7 axial in the model: Sa-Sr, code 1 = 1
}

TEST(Cli, ShellProductsShowThePapersNotationAndDefaultToEquationFive) {
    const std::string rocker = testing::product_path("rocker_arm");
    // The paper's printed sequence: under the transcribed relations its step 19 is blocked, and
    // eval says so with exit code 1 (docs/shell-products.md).
    const CliRun e = run({"eval", rocker, "--sequence", "20,15,10,9,8,14,11,12,6,5,13,7,4,2,1,3,19,17,16,18"});
    ASSERT_EQ(e.code, exit_no_plan) << e.err;
    EXPECT_NE(e.out.find("infeasible: 1 violation(s); the first 18 of 20 steps are feasible"), std::string::npos) << e.out;
    EXPECT_NE(e.out.find("Basic"), std::string::npos);
    EXPECT_NE(e.out.find("±YRa"), std::string::npos);
    EXPECT_NE(e.out.find("step 19: part 16 +Y closed by 17; -Y closed by 1, 3, 15"), std::string::npos) << e.out;
    const auto solved = nlohmann::json::parse(run({"solve", rocker, "--json"}).out);
    EXPECT_EQ(solved["objective"]["id"], "song");
    EXPECT_EQ(solved["metrics"]["steps"][0]["notation"], "Basic");
    EXPECT_EQ(solved["metrics"]["steps"][1]["role"], "radial");
    TempDir dir;
    const CliRun plan = run({"plan", rocker, "--out", dir.write("x", "") + "_jobs"});
    ASSERT_EQ(plan.code, 0) << plan.err;
    EXPECT_NE(plan.out.find("directions (Song et al. 2014): 20 Basic"), std::string::npos) << plan.out;
    EXPECT_NE(plan.out.find("redirections D 1, subassembly separations G 1"), std::string::npos) << plan.out;
    EXPECT_NE(plan.out.find("1 fixture reorientations"), std::string::npos) << plan.out;
}

TEST(Cli, HelpOnSubcommands) {
    const CliRun r = run({"solve", "--help"});
    EXPECT_EQ(r.code, exit_ok);
    EXPECT_NE(r.out.find("Example:"), std::string::npos);
}

}  // namespace
}  // namespace asmplan
