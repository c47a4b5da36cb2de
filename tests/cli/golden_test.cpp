// SPDX-License-Identifier: Apache-2.0
// Golden tests: the --help text of every subcommand and the key sets of the --json outputs.
// Regenerate after an intended change with ASMPLAN_UPDATE_GOLDEN=1 and review the diff.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "cli/common.hpp"
#include "util/file.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

std::string golden_dir() { return std::string(ASMPLAN_DATA_DIR) + "/../tests/golden"; }

void compare_golden(const std::string& file, const std::string& actual) {
    const std::string path = golden_dir() + "/" + file;
    if (std::getenv("ASMPLAN_UPDATE_GOLDEN")) {
        write_text_file_atomic(path, actual);
        return;
    }
    ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing; run with ASMPLAN_UPDATE_GOLDEN=1";
    EXPECT_EQ(read_text_file(path), actual) << "differs from " << path;
}

std::string run(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    const int code = run_cli(args, out, err);
    EXPECT_EQ(code, exit_ok) << err.str();
    return out.str();
}

TEST(Golden, HelpOfEverySubcommand) {
    // A build without the server (cmake -DASMPLAN_WITH_SERVER=OFF) lists `serve` as absent.
    if (cli::server_built()) compare_golden("help/asmplan.txt", run({"--help"}));
    std::vector<std::string> commands{"check",     "eval",       "solve",      "compare", "select-tools", "taskplan",
                                      "program",   "plan",       "report",     "graph",   "generate",     "subassemblies",
                                      "relations", "algorithms", "objectives", "db"};
    if (cli::server_built()) commands.push_back("serve");
    for (const std::string& cmd : commands) {
        const std::string help = run({cmd, "--help"});
        EXPECT_NE(help.find("Example: asmplan"), std::string::npos) << cmd << " has no example";
        compare_golden("help/" + cmd + ".txt", help);
    }
    for (const std::string sub : {"init", "import", "import-resources", "import-workcell", "export", "list", "show", "plans"}) {
        const std::string help = run({"db", sub, "--help"});
        EXPECT_NE(help.find("Example: asmplan db"), std::string::npos) << "db " << sub;
        compare_golden("help/db-" + sub + ".txt", help);
    }
}

// The keys of a JSON document, recursively for objects and the first element of arrays.
void keys(const nlohmann::json& j, const std::string& prefix, std::set<std::string>& out) {
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) {
            out.insert(prefix + k);
            keys(v, prefix + k + ".", out);
        }
    } else if (j.is_array() && !j.empty() && (j.front().is_object() || j.front().is_array())) {
        keys(j.front(), prefix + "[].", out);
    }
}

std::string key_list(const std::string& json_text) {
    std::set<std::string> k;
    keys(nlohmann::json::parse(json_text), "", k);
    std::string out;
    for (const auto& s : k) out += s + "\n";
    return out;
}

TEST(Golden, JsonSchemas) {
    const std::string punching = testing::product_path("punching_machine");
    compare_golden("json/check.keys", key_list(run({"check", punching, "--json"})));
    compare_golden("json/eval.keys", key_list(run({"eval", punching, "--sequence", "1,3,4,10,9,6,7,8,5,16,15,2,13,14,12,11", "--json"})));
    compare_golden("json/solve-exact.keys", key_list(run({"solve", punching, "--list", "2", "--json"})));
    compare_golden("json/solve-heuristic.keys", key_list(run({"solve", punching, "--algo", "cs", "--history", "--json"})));
    compare_golden("json/compare.keys",
                   key_list(run({"compare", punching, "--algos", "cs", "--runs", "2", "--max-evaluations", "200", "--history", "--json"})));
    compare_golden("json/select-tools.keys", key_list(run({"select-tools", punching, "--json"})));
    compare_golden("json/taskplan.keys", key_list(run({"taskplan", punching, "--sequence", "1,3,4,10,9,6,7,8,5,16,15,2,13,14,12,11", "--json"})));
    compare_golden("json/plan.keys", key_list(run({"plan", punching, "--json"})));
    const std::string rocker = testing::product_path("rocker_arm");
    compare_golden("json/subassemblies.keys", key_list(run({"subassemblies", rocker, "--json"})));
    compare_golden("json/relations.keys", key_list(run({"relations", rocker, "--json"})));
    compare_golden("json/solve-shell.keys", key_list(run({"solve", rocker, "--json"})));
    compare_golden("json/algorithms.keys", key_list(run({"algorithms", "--json"})));
    compare_golden("json/objectives.keys", key_list(run({"objectives", "--json"})));
}

}  // namespace
}  // namespace asmplan
