// SPDX-License-Identifier: Apache-2.0
// What a new user met on the README tour and an 8-part product written from the docs (issue
// "What an engineer reads and types"): each fixed message and exit code has a test here.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>

#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "io/references_json.hpp"
#include "robot/program_writer.hpp"
#include "../support/cli_run.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

using nlohmann::json;
using testing::run;

json bundled_cell(const std::string& name) {
    return json::parse(testing::file_text(std::string(ASMPLAN_DATA_DIR) + "/workcells/" + name + ".json"));
}

TEST(Usability, UsageLinesNameTheCommandOnce) {
    for (const std::vector<std::string>& cmd : std::vector<std::vector<std::string>>{
             {"select-tools"}, {"plan"}, {"db", "import"}, {"eval"}}) {
        std::vector<std::string> args = cmd;
        args.push_back("--help");
        const testing::CliResult r = run(args);
        EXPECT_EQ(r.code, exit_ok);
        std::string name = "asmplan";
        for (const auto& c : cmd) name += " " + c;
        EXPECT_NE(r.out.find("Usage: " + name + " [OPTIONS]"), std::string::npos) << r.out;
        EXPECT_EQ(r.out.back(), '\n');
    }
    const testing::CliResult top = run({"--help"});
    EXPECT_NE(top.out.find("Usage: asmplan [OPTIONS] SUBCOMMAND"), std::string::npos) << top.out;
}

TEST(Usability, UnknownSubcommandsVersionAndQuietAnywhere) {
    testing::CliResult r = run({"foo"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_EQ(r.err, "asmplan: unknown subcommand 'foo'\nRun 'asmplan --help' for usage.\n");
    r = run({"--version"});
    EXPECT_EQ(r.code, exit_ok);
    EXPECT_EQ(r.out.rfind("asmplan ", 0), 0u);
    EXPECT_NE(r.out.find("rules: "), std::string::npos);
    r = run({"check", testing::product_path("motor_drive"), "--quiet"});
    EXPECT_EQ(r.code, exit_ok) << r.err;
}

TEST(Usability, EvalOfAnInfeasibleSequenceExitsOne) {
    // Part 1 of the motor drive is the base; starting with part 12 breaks its precedence.
    const testing::CliResult bad = run({"eval", testing::product_path("motor_drive"), "--sequence", "12,1,2,3,5,7,8,11,4,9,6,10"});
    EXPECT_EQ(bad.code, exit_no_plan);
    EXPECT_NE(bad.out.find("infeasible: "), std::string::npos) << bad.out;
    const testing::CliResult good = run({"eval", testing::product_path("motor_drive"), "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10"});
    EXPECT_EQ(good.code, exit_ok) << good.out;
    EXPECT_EQ(good.out.find("infeasible: "), std::string::npos);
    // --json keeps the same exit code: a script sees the verdict without parsing.
    EXPECT_EQ(run({"eval", testing::product_path("motor_drive"), "--sequence", "12,1,2,3,5,7,8,11,4,9,6,10", "--json"}).code,
              exit_no_plan);
}

TEST(Usability, PlanListsEveryFileItWrites) {
    testing::ScratchDir dir;
    const std::string out = dir.path("jobs");
    testing::CliResult r = run({"plan", testing::product_path("motor_drive"), "--out", out});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    EXPECT_NE(r.out.find("wrote " + out + "/taskplan.json"), std::string::npos) << r.out;
    r = run({"plan", testing::product_path("motor_drive"), "--out", dir.path("jobs2"), "--json"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    const json j = json::parse(r.out);
    std::vector<std::string> written = j["written"];
    EXPECT_NE(std::find(written.begin(), written.end(), dir.path("jobs2") + "/taskplan.json"), written.end());
    EXPECT_NE(std::find(written.begin(), written.end(), dir.path("jobs2") + "/MOTOR.JBI"), written.end());
    EXPECT_EQ(written.size(), j["program_files"].size() + 1);
}

TEST(Usability, AWorkcellMaySayOneSlotForAll) {
    testing::ScratchDir dir;
    json cell = bundled_cell("motor_drive");
    cell["rack"] = {{"*", {300, 350, 50, 180, 0, 0}}};
    cell["tool_changer"]["slots"] = {{"*", {-250, -450, 100, 180, 0, 0}}};
    const std::string path = dir.write("cell.json", cell.dump());
    testing::CliResult r = run({"plan", testing::product_path("motor_drive"), "--workcell", path, "--json"});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    // Every part is fetched from the one feeder: the task plan still grips each part once.
    const json j = json::parse(r.out);
    int grips = 0;
    for (const auto& t : j["tasks"]) grips += t["type"] == "close-gripper";
    EXPECT_EQ(grips, 12);
    // Without the default, a missing slot names the part, the field and the way out.
    cell = bundled_cell("motor_drive");
    cell["rack"].erase("7");
    r = run({"plan", testing::product_path("motor_drive"), "--workcell", dir.write("cell2.json", cell.dump())});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("rack: no storage slot for part 7 (give it one, or a default slot \"*\")"), std::string::npos) << r.err;
}

TEST(Usability, AProductWithoutToolsNeedsAGripperSlotAndSaysSo) {
    testing::ScratchDir dir;
    json product = json::parse(testing::file_text(testing::product_path("motor_drive")));
    for (auto& p : product["parts"]) p.erase("tools");
    const std::string path = dir.write("p.json", product.dump());
    const testing::CliResult r = run({"plan", path, "--workcell", std::string(ASMPLAN_DATA_DIR) + "/workcells/motor_drive.json"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("no slot for tool 'gripper', the gripper of the parts the product names no tool for"), std::string::npos)
        << r.err;
}

TEST(Usability, ProcessSignalsAreFieldsAndNeverShared) {
    testing::ScratchDir dir;
    json cell = bundled_cell("punching_machine");
    cell["process"]["rivet_signal"] = 12;
    const std::string path = dir.write("cell.json", cell.dump());
    testing::CliResult r = run({"plan", testing::product_path("punching_machine"), "--workcell", path, "--out", dir.path("jobs")});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    const std::string rivet_job = routine_job_name("PUNCHING", routine::rivet) + ".JBI";
    EXPECT_NE(testing::file_text(dir.path("jobs/" + rivet_job)).find("DOUT OT#(12) ON"), std::string::npos);
    // Left out, they follow the tool lock as before (lock 5: fasten 6, rivet 7).
    r = run({"plan", testing::product_path("punching_machine"), "--out", dir.path("jobs2")});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    EXPECT_NE(testing::file_text(dir.path("jobs2/" + rivet_job)).find("DOUT OT#(7) ON"), std::string::npos);
    cell["process"]["rivet_signal"] = 1;
    const std::string clash = dir.write("clash.json", cell.dump());
    r = run({"plan", testing::product_path("punching_machine"), "--workcell", clash});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find(clash + ": process.rivet_signal: output 1 is already gripper.open_signal"), std::string::npos) << r.err;
}

TEST(Usability, CheckNamesTheAllowedValuesOfAnAttribute) {
    testing::ScratchDir dir;
    json product = json::parse(testing::file_text(testing::product_path("punching_machine")));
    product["parts"][1]["attributes"]["shape"] = "sphere";
    const std::string path = dir.write("p.json", product.dump());
    testing::CliResult r = run({"check", path});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.out.find(path + ": error: parts[1].attributes.shape: 'sphere' is not one of the values the rules know: "
                                "cuboidal, cylindrical, spherical, disc_shaped, flat, others"),
              std::string::npos)
        << r.out;
    r = run({"select-tools", path});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("parts[1].attributes.shape: 'sphere' is not one of"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("CLIPS"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace asmplan

namespace asmplan {
namespace {

// The project's own text a user reads: docs, help and messages (src), rules and data.
std::vector<std::string> user_facing_files() {
    namespace fs = std::filesystem;
    const fs::path root = fs::path(ASMPLAN_DATA_DIR).parent_path();
    std::vector<std::string> out{(root / "README.md").string()};
    for (const char* dir : {"src", "docs", "rules", "data"})
        for (const auto& e : fs::recursive_directory_iterator(root / dir))
            if (e.is_regular_file() && e.path().extension() != ".db") out.push_back(e.path().string());
    return out;
}

TEST(References, EveryCitationIsInTheBibliographyAndNoCopyOfAPaperIsNamed) {
    const std::vector<Reference> refs = bundled_references();
    ASSERT_GE(refs.size(), 5u);
    const std::string page = testing::file_text(std::string(ASMPLAN_DATA_DIR) + "/../docs/references.md");
    std::set<std::string> keys;
    for (const auto& r : refs) {
        keys.insert(r.key);
        EXPECT_NE(page.find("**[" + r.key + "]** " + r.authors + ". *" + r.title + "*."), std::string::npos) << r.key;
    }
    // "Song et al. 2014", "Mishra and Deb 2017": every such citation names a listed paper.
    const std::regex citation(R"(\b([A-Z][a-z]+ (and [A-Z][a-z]+|et al\.)) ((19|20)[0-9][0-9])\b)");
    std::size_t citations = 0;
    for (const auto& file : user_facing_files()) {
        const std::string text = testing::file_text(file);
        EXPECT_EQ(text.find("seeds/0"), std::string::npos) << file << " names a paper by our copy's file name";
        for (auto it = std::sregex_iterator(text.begin(), text.end(), citation); it != std::sregex_iterator(); ++it) {
            ++citations;
            EXPECT_TRUE(keys.count(it->str())) << file << ": '" << it->str() << "' is not in data/references/papers.json";
        }
    }
    EXPECT_GT(citations, 100u);
    // `algorithms` prints the papers it cites in full.
    const testing::CliResult r = run({"algorithms"});
    ASSERT_EQ(r.code, exit_ok);
    for (const char* key : {"Mishra and Deb 2017", "Murali et al. 2018", "Song et al. 2014", "Lakshman and Yatindra 2017", "Shan et al. 2006"}) {
        const auto at = std::find_if(refs.begin(), refs.end(), [&](const Reference& x) { return x.key == key; });
        ASSERT_NE(at, refs.end()) << key;
        EXPECT_NE(r.out.find("[" + at->key + "] " + format_reference(*at)), std::string::npos) << key;
    }
}

}  // namespace
}  // namespace asmplan
