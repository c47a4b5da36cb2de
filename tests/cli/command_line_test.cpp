// SPDX-License-Identifier: Apache-2.0
// The command line's rough edges a new user met (issue "A package people can install and
// trust", item 4): exit codes and a JSON error object, -o for output, "did you mean", bundled
// products by name, --db in `db`, Ctrl-C with the best so far.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <functional>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "util/suggest.hpp"
#include "../support/cli_run.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

using nlohmann::json;
using testing::run;

constexpr int exit_interrupted = 130;

// The bundled motor drive with one change.
std::string motor_drive_with(const testing::ScratchDir& dir, const std::string& name, const std::function<void(json&)>& change) {
    json product = json::parse(testing::file_text(testing::product_path("motor_drive")));
    change(product);
    return dir.write(name, product.dump());
}

TEST(CommandLine, AProductThatCannotBeAssembledIsExitOneWithAJsonErrorObject) {
    testing::ScratchDir dir;
    // Part 1 needs part 2 before it and part 2 needs part 1: a cycle.
    const std::string cyclic = motor_drive_with(dir, "cyclic.json", [](json& p) { p["precedence"][0][1] = 1; });
    // Two parts that block each other along their one direction.
    const std::string blocked = dir.write("blocked.json", R"({"name": "blocked", "parts": [
        {"id": 1, "directions": ["+z"]}, {"id": 2, "directions": ["+z"]}],
        "precedence": [[0, 0], [0, 0]], "interference": {"+z": [[0, 1], [1, 0]]}})");
    for (const std::string& product : {cyclic, blocked}) {
        for (const std::string& command : {"check", "solve", "plan"}) {
            const testing::CliResult r = run({command, product, "--json"});
            EXPECT_EQ(r.code, exit_no_plan) << command << " " << product << "\n" << r.err;
            const json j = json::parse(r.out);
            if (j.contains("error")) {
                EXPECT_EQ(j["error"]["exit_code"], exit_no_plan);
                EXPECT_EQ(j["error"]["kind"], "no_plan");
                EXPECT_NE(j["error"]["message"].get<std::string>().find("no feasible sequence"), std::string::npos) << r.out;
                EXPECT_NE(r.err.find("no feasible sequence"), std::string::npos) << r.err;
            } else {
                EXPECT_EQ(command, "check") << r.out;  // check's own report says so
                EXPECT_EQ(j["feasible"], false);
                EXPECT_NE(j["reason"].get<std::string>().find("no feasible sequence"), std::string::npos) << r.out;
            }
            // The same without --json: exit 1 and the reason.
            EXPECT_EQ(run({command, product}).code, exit_no_plan) << command;
        }
    }
    // Bad input is exit 2, with its kind.
    const testing::CliResult missing = run({"solve", dir.path("none.json"), "--json"});
    EXPECT_EQ(missing.code, exit_bad_input);
    const json error = json::parse(missing.out).at("error");
    EXPECT_EQ(error["exit_code"], exit_bad_input);
    EXPECT_EQ(error["kind"], "io");
}

TEST(CommandLine, DashOIsWhereTheResultGoes) {
    testing::ScratchDir dir;
    const std::string file = dir.path("result.json");
    const testing::CliResult r = run({"solve", testing::product_path("motor_drive"), "--algo", "exact", "-o", file});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    EXPECT_NE(r.out.find("wrote " + file), std::string::npos) << r.out;
    const json written = json::parse(testing::file_text(file));
    const json printed = json::parse(run({"solve", testing::product_path("motor_drive"), "--algo", "exact", "--json"}).out);
    EXPECT_EQ(written.at("sequence"), printed.at("sequence"));
    // -o is never the objective, and --objective still is.
    EXPECT_EQ(run({"solve", testing::product_path("motor_drive"), "--objective", "lakshman", "-o", dir.path("l.json")}).code,
              exit_ok);
    EXPECT_EQ(json::parse(testing::file_text(dir.path("l.json"))).at("objective").at("spec"), "lakshman");
    const testing::CliResult compare =
        run({"compare", testing::product_path("motor_drive"), "--algos", "ga", "--runs", "2", "-o", dir.path("c.json")});
    ASSERT_EQ(compare.code, exit_ok) << compare.err;
    EXPECT_TRUE(json::parse(testing::file_text(dir.path("c.json"))).contains("runs"));
    // An input is never an output.
    const std::string product = dir.write("p.json", testing::file_text(testing::product_path("motor_drive")));
    EXPECT_EQ(run({"solve", product, "-o", product}).code, exit_bad_input);
    EXPECT_EQ(testing::file_text(product), testing::file_text(testing::product_path("motor_drive")));
}

TEST(CommandLine, EditDistanceCountsInsertDeleteSubstituteAndSwap) {
    // Values by hand: kitten -> sitting is k/s, e/i, +g; a swap of neighbours is one edit.
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
    EXPECT_EQ(edit_distance("slove", "solve"), 1u);
    EXPECT_EQ(edit_distance("", "abc"), 3u);
    EXPECT_EQ(edit_distance("GA", "ga"), 0u);
    EXPECT_EQ(nearest_name("lakshmann", {"lakshman", "mishra", "murali"}), "lakshman");
    EXPECT_EQ(nearest_name("xyz", {"lakshman", "mishra"}), std::nullopt);
    EXPECT_EQ(nearest_name("--time", {"--time-limit", "--threads"}), "--time-limit");
}

TEST(CommandLine, AMisspeltNameGetsTheNearestKnownOne) {
    const std::string product = testing::product_path("motor_drive");
    const auto says = [](const std::vector<std::string>& args, const std::string& suggestion) {
        const testing::CliResult r = run(args);
        EXPECT_EQ(r.code, exit_bad_input) << args.front();
        EXPECT_NE(r.err.find("did you mean '" + suggestion + "'"), std::string::npos) << r.err;
    };
    says({"slove", product}, "solve");
    says({"solve", product, "--algo", "gaa"}, "ga");
    says({"solve", product, "--objective", "lakshmann"}, "lakshman");
    says({"solve", product, "--tiem-limit", "3"}, "--time-limit");
    says({"program", product, "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10", "--dialect", "krll", "--out", "x"}, "krl");
    says({"check", "punching_machin"}, "punching_machine");
    testing::ScratchDir dir;
    const std::string db = dir.path("plant.db");
    ASSERT_EQ(run({"db", "init", db}).code, exit_ok);
    ASSERT_EQ(run({"db", "import", db, product, "--add-tools"}).code, exit_ok);
    says({"check", "--db", db, "--product", "moter_drive"}, "motor_drive");
}

TEST(CommandLine, ABundledProductIsNamedByItsName) {
    const testing::CliResult check = run({"check", "punching_machine"});
    ASSERT_EQ(check.code, exit_ok) << check.err;
    EXPECT_NE(check.out.find("product 'punching_machine', 16 parts"), std::string::npos) << check.out;
    testing::ScratchDir dir;
    const testing::CliResult plan = run({"plan", "punching_machine", "--algo", "exact", "--out", dir.path("out")});
    ASSERT_EQ(plan.code, exit_ok) << plan.err;
    EXPECT_TRUE(std::filesystem::exists(dir.path("out/PUNCHING.JBI")));
    // A file of that name in the working directory would win; a path is always a path.
    EXPECT_EQ(run({"check", "./punching_machine"}).code, exit_bad_input);
}

TEST(CommandLine, DbSubcommandsTakeTheDatabaseAsDbToo) {
    testing::ScratchDir dir;
    const std::string db = dir.path("plant.db");
    ASSERT_EQ(run({"db", "init", "--db", db}).code, exit_ok);
    ASSERT_EQ(run({"db", "import", "--db", db, testing::product_path("motor_drive"), "--add-tools"}).code, exit_ok);
    const testing::CliResult list = run({"db", "list", "--db=" + db, "--json"});
    ASSERT_EQ(list.code, exit_ok) << list.err;
    EXPECT_EQ(json::parse(list.out).at(0).at("name"), "motor_drive");
    EXPECT_EQ(run({"db", "show", db, "motor_drive"}).out, run({"db", "show", "motor_drive", "--db", db}).out);
}

TEST(CommandLine, TheSameSolveSavedTwiceIsOnePlan) {
    testing::ScratchDir dir;
    const std::string db = dir.path("plant.db");
    ASSERT_EQ(run({"db", "init", db}).code, exit_ok);
    ASSERT_EQ(run({"db", "import", db, testing::product_path("motor_drive"), "--add-tools"}).code, exit_ok);
    for (int k = 0; k < 2; ++k)
        ASSERT_EQ(run({"solve", "--db", db, "--product", "motor_drive", "--save", "--algo", "ga"}).code, exit_ok);
    ASSERT_EQ(run({"solve", "--db", db, "--product", "motor_drive", "--save", "--algo", "ga", "--seed", "2"}).code, exit_ok);
    const json plans = json::parse(run({"db", "plans", db, "motor_drive", "--json"}).out);
    EXPECT_EQ(plans.size(), 2u) << plans.dump();
}

TEST(CommandLine, PlanWithoutOutSaysItWroteNothing) {
    const testing::CliResult r = run({"plan", testing::product_path("punching_machine"), "--algo", "exact"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    EXPECT_NE(r.out.find("not written: give --out DIR"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("wrote "), std::string::npos) << r.out;
}

// Resource selection on every bundled product: a part with attributes gets the rules' choice,
// one without keeps the tools its paper gives, and a warning on stderr counts them.
TEST(CommandLine, SelectToolsWorksOnEveryBundledProduct) {
    testing::ScratchDir dir;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(ASMPLAN_DATA_DIR) + "/products")) {
        if (entry.path().extension() != ".json") continue;
        const json given = json::parse(testing::file_text(entry.path().string()));
        std::size_t undescribed = 0;
        for (const json& part : given.at("parts"))
            if (!part.contains("attributes") || part.at("attributes").empty()) ++undescribed;
        const std::string name = entry.path().stem().string();
        const testing::CliResult plan = run({"plan", entry.path().string(), "--select-tools"});
        EXPECT_EQ(plan.code, exit_ok) << name << "\n" << plan.err;
        const std::string warning = fmt::format("{} of {} parts carry no attributes", undescribed, given.at("parts").size());
        if (undescribed) EXPECT_NE(plan.err.find(warning), std::string::npos) << name << "\n" << plan.err;
        else EXPECT_EQ(plan.err.find("carry no attributes"), std::string::npos) << name << "\n" << plan.err;
        const std::string written = dir.path(name + ".json");
        ASSERT_EQ(run({"select-tools", entry.path().string(), "--write", written}).code, exit_ok) << name;
        const json selected = json::parse(testing::file_text(written));
        for (std::size_t k = 0; k < given.at("parts").size(); ++k) {
            const json& part = given.at("parts").at(k);
            if (part.contains("attributes") && !part.at("attributes").empty()) continue;
            EXPECT_EQ(selected.at("parts").at(k).value("tools", json::array()), part.value("tools", json::array()))
                << name << " part " << k + 1;
        }
    }
}

// Ctrl-C during a long search: the best so far is printed and the exit code is 130.
TEST(CommandLine, CtrlCPrintsTheBestSoFarAndExits130) {
    testing::ScratchDir dir;
    const std::string out_path = dir.path("out.txt");
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const auto started = std::chrono::steady_clock::now();
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::ofstream out(out_path), err(dir.path("err.txt"));
        const char go = 1;
        if (::write(ready[1], &go, 1) != 1) ::_exit(3);
        // Random search ends at its time limit alone, far beyond what the test waits.
        const int code = run_cli({"solve", testing::product_path("rocker_arm"), "--algo", "random", "--param",
                                  "samples=1000000000000", "--time-limit", "120"},
                                 out, err);
        out.flush();
        ::_exit(code);
    }
    char go = 0;
    ASSERT_EQ(::read(ready[0], &go, 1), 1);
    ::close(ready[0]);
    ::close(ready[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ::kill(child, SIGINT);
    int status = 0;
    ::waitpid(child, &status, 0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), exit_interrupted);
    EXPECT_LT(seconds, 60.0) << "the search did not stop at the request";
    const std::string printed = testing::file_text(out_path);
    EXPECT_NE(printed.find("best sequence: "), std::string::npos) << printed;
    EXPECT_NE(testing::file_text(dir.path("err.txt")).find("best found so far"), std::string::npos);
}

}  // namespace
}  // namespace asmplan
