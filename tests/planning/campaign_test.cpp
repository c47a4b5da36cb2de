// SPDX-License-Identifier: Apache-2.0
// Campaigns (planning/campaign.hpp): stable run ids, resumption after a killed process, and a
// merge that is `compare` number for number. (The Slurm job array and kill -9 at random moments
// are exercised against the real programs by scripts/test-campaigns.sh.)
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "cli/cli.hpp"
#include "planning/campaign.hpp"
#include "planning/campaign_executors.hpp"
#include "util/errors.hpp"
#include "../support/cli_run.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

using nlohmann::json;
using testing::CliResult;
using testing::file_text;
using testing::run;
using testing::ScratchDir;

std::string manifest_text(const std::vector<std::string>& algorithms, int runs, std::uint64_t seed = 1) {
    json m = {{"name", "test campaign"},
              {"products", {testing::product_path("motor_drive"), testing::product_path("fourteen_component")}},
              {"algorithms", algorithms},
              {"runs", runs},
              {"seed", seed},
              {"max_evaluations", 1500}};
    return m.dump(2);
}

std::map<std::string, std::string> ids_by_run(const Campaign& c) {
    std::map<std::string, std::string> out;
    for (const auto& r : c.runs)
        out[fmt::format("{}|{}|{}|{}|{}", c.products[static_cast<std::size_t>(r.product)].name, r.objective, r.algorithm, r.run,
                        r.reference)] = r.id;
    return out;
}

TEST(Campaign, ARunKeepsItsIdWhenTheManifestGrowsAndAChangedRunIsNew) {
    ScratchDir dir;
    const Campaign small = create_campaign(parse_campaign_manifest(manifest_text({"ga", "cs"}, 3), "small.json"), dir.path("a"));
    const Campaign grown =
        create_campaign(parse_campaign_manifest(manifest_text({"ga", "cs", "ihs"}, 5), "grown.json"), dir.path("b"));
    // 2 products x (1 exact run + 2 algorithms x 3 runs)
    EXPECT_EQ(small.runs.size(), 2u * (1 + 2 * 3));
    const auto before = ids_by_run(small), after = ids_by_run(grown);
    for (const auto& [key, id] : before) {
        ASSERT_TRUE(after.count(key)) << key;
        EXPECT_EQ(after.at(key), id) << key;
    }
    std::set<std::string> distinct;
    for (const auto& [key, id] : after) distinct.insert(id);
    EXPECT_EQ(distinct.size(), after.size());
    // Another base seed moves every seeded run, not the exact ones.
    const Campaign reseeded =
        create_campaign(parse_campaign_manifest(manifest_text({"ga", "cs"}, 3, 7), "seed.json"), dir.path("c"));
    for (const auto& [key, id] : ids_by_run(reseeded)) EXPECT_EQ(before.at(key) == id, key.ends_with("|true")) << key;
}

TEST(Campaign, TheMergeIsTheComparisonNumberForNumber) {
    ScratchDir dir;
    const std::string manifest = dir.write("study.json", manifest_text({"ga", "cs", "sa"}, 4));
    const CliResult made = run({"campaign", "run", manifest, "--threads", "2", "--quiet"});
    ASSERT_EQ(made.code, 0) << made.err;
    const CliResult merged = run({"campaign", "merge", dir.path("study.campaign"), "--json"});
    ASSERT_EQ(merged.code, 0) << merged.err;
    const json comparisons = json::parse(merged.out)["comparisons"];
    ASSERT_EQ(comparisons.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        const std::string product = testing::product_path(k == 0 ? "motor_drive" : "fourteen_component");
        const CliResult local =
            run({"compare", product, "--algos", "ga,cs,sa", "--runs", "4", "--max-evaluations", "1500", "--json"});
        ASSERT_EQ(local.code, 0) << local.err;
        const json expected = json::parse(local.out), got = comparisons[k]["comparison"];
        EXPECT_EQ(got["global_best"], expected["global_best"]);
        EXPECT_EQ(got["global_best_source"], expected["global_best_source"]);
        EXPECT_EQ(got["significance"], expected["significance"]);
        ASSERT_EQ(got["summaries"].size(), 3u);
        for (std::size_t a = 0; a < 3; ++a)
            for (const char* field : {"algorithm", "best_value", "mean_average_value", "mean_best_value", "runs_optimal",
                                      "success_percent", "runs_feasible", "mean_evaluations_to_best"})
                EXPECT_EQ(got["summaries"][a][field], expected["summaries"][a][field]) << product << " " << field;
        ASSERT_EQ(got["runs"].size(), expected["runs"].size());
        for (std::size_t r = 0; r < got["runs"].size(); ++r)
            for (const char* field : {"algorithm", "run", "seed", "sequence", "value", "evaluations", "evaluations_to_best"})
                EXPECT_EQ(got["runs"][r][field], expected["runs"][r][field]) << product << " run " << r << " " << field;
    }
}

TEST(Campaign, AStaleClaimIsMissingAndAResultIsNeverMadeTwice) {
    ScratchDir dir;
    const Campaign c = create_campaign(parse_campaign_manifest(manifest_text({"ga"}, 2), dir.path("m.json")), dir.path("c"));
    // A claim on another host cannot be checked without Slurm: it is taken to be alive.
    const CampaignRun& first = c.runs.at(1);
    std::ofstream(dir.path("c/claims/" + first.id + ".json"))
        << json({{"host", "nowhere-but-here"}, {"pid", 0}, {"start", ""}}).dump();
    CampaignStatus s = campaign_status(c);
    EXPECT_EQ(s.total, 6);
    EXPECT_EQ(s.missing, 6 - s.running);
    EXPECT_EQ(s.running, 1);  // another host's claim without a Slurm job cannot be checked: assumed alive
    std::filesystem::remove(dir.path("c/claims/" + first.id + ".json"));
    // On this host, a pid that is not running (or runs a process started at another time) is stale.
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    std::ofstream(dir.path("c/claims/" + first.id + ".json"))
        << json({{"host", host}, {"pid", 999999999}, {"start", "1"}}).dump();
    s = campaign_status(c);
    EXPECT_EQ(s.running, 0);
    EXPECT_EQ(s.stale_claims, 1);
    EXPECT_TRUE(execute_run(c, first));
    const auto written = std::filesystem::last_write_time(dir.path("c/results/" + first.id + ".json"));
    EXPECT_FALSE(execute_run(c, first));  // done: not made again
    EXPECT_EQ(std::filesystem::last_write_time(dir.path("c/results/" + first.id + ".json")), written);
    EXPECT_FALSE(std::filesystem::exists(dir.path("c/claims/" + first.id + ".json")));
    EXPECT_EQ(run_campaign_locally(c, 2), 5);
    s = campaign_status(c);
    EXPECT_EQ(s.done, 6);
    EXPECT_EQ(s.missing, 0);
    // merge refuses nothing now; a result of a run the manifest no longer has is counted apart.
    std::ofstream(dir.path("c/results/0000000000000000.json")) << "{}";
    EXPECT_EQ(campaign_status(c).foreign_results, 1);
}

// A process killed after it created a run's result and before it removed its claim leaves both;
// the next run of the campaign removes the stale claim and keeps a live one.
TEST(Campaign, AClaimLeftBesideAResultIsRemovedWhenItsProcessHasEnded) {
    ScratchDir dir;
    const Campaign c = create_campaign(parse_campaign_manifest(manifest_text({"ga"}, 2), dir.path("m.json")), dir.path("c"));
    EXPECT_EQ(run_campaign_locally(c, 2), 6);
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    const std::string stale = dir.path("c/claims/" + c.runs.at(1).id + ".json");
    const std::string live = dir.path("c/claims/" + c.runs.at(2).id + ".json");
    std::ofstream(stale) << json({{"host", host}, {"pid", 999999999}, {"start", "1"}}).dump();
    std::ofstream(live) << json({{"host", "nowhere-but-here"}, {"pid", 1}, {"start", "1"}}).dump();
    EXPECT_EQ(campaign_status(c).done, 6);
    EXPECT_EQ(run_campaign_locally(c, 2), 0);
    EXPECT_FALSE(std::filesystem::exists(stale));
    EXPECT_TRUE(std::filesystem::exists(live));  // its owner cannot be checked: it may still be removing it
}

TEST(Campaign, AnIncompleteCampaignMergesOnlyWhenAskedAndSaysWhatIsMissing) {
    ScratchDir dir;
    const std::string manifest = dir.write("m.json", manifest_text({"ga"}, 2));
    const Campaign c = open_campaign(manifest);
    ASSERT_TRUE(execute_run(c, c.runs.at(0)));
    ASSERT_TRUE(execute_run(c, c.runs.at(1)));
    const CliResult refused = run({"campaign", "merge", dir.path("m.campaign")});
    EXPECT_EQ(refused.code, 2);
    EXPECT_NE(refused.err.find("4 of 6 runs are not done"), std::string::npos) << refused.err;
    const CliResult partial = run({"campaign", "merge", dir.path("m.campaign"), "--partial"});
    EXPECT_EQ(partial.code, 0) << partial.err;
    EXPECT_NE(partial.out.find("1 runs missing"), std::string::npos) << partial.out;
    const CliResult status = run({"campaign", "status", dir.path("m.campaign"), "--json"});
    ASSERT_EQ(status.code, 0);
    EXPECT_EQ(json::parse(status.out)["done"], 2);
    EXPECT_EQ(json::parse(status.out)["missing"], 4);
}

TEST(Campaign, ABadManifestNamesTheFileAndTheField) {
    ScratchDir dir;
    auto refused = [&](const json& m, const std::string& expected) {
        const std::string path = dir.write("bad.json", m.dump());
        const CliResult r = run({"campaign", "run", path});
        EXPECT_EQ(r.code, 2) << m.dump();
        EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    };
    const json good = json::parse(manifest_text({"ga"}, 2));
    json m = good;
    m["algorithms"] = {"gaa"};
    refused(m, "algorithms[0]");
    m = good;
    m.erase("max_evaluations");
    refused(m, "time_limit");
    m = good;
    m["runs"] = 0;
    refused(m, "runs");
    m = good;
    m["colour"] = "red";
    refused(m, "colour: unknown field");
    m = good;
    m["params"] = {"nosuch=1"};
    refused(m, "params");
    m = good;
    m["products"] = {testing::product_path("motor_drive"), testing::product_path("motor_drive")};
    refused(m, "are the same product");
}

TEST(Campaign, ABatchScriptQuotesEveryPath) {
    EXPECT_EQ(shell_word("/a b/c", "x"), "'/a b/c'");
    EXPECT_EQ(shell_word("it's", "x"), "'it'\\''s'");
    EXPECT_EQ(shell_word("$(rm -rf ~)", "x"), "'$(rm -rf ~)'");
    EXPECT_THROW(shell_word("a\nb", "the folder"), IoError);
    ScratchDir dir;
    const std::string manifest = dir.write("m.json", manifest_text({"ga"}, 2));
    const Campaign c = open_campaign(manifest, dir.path("it's $(here)"));
    SlurmSubmission s;
    s.runs_per_task = 4;
    s.dry_run = true;
    const SlurmOutcome o = submit_campaign_to_slurm(c, s, "/usr/bin/asmplan");
    EXPECT_EQ(o.runs, 6);
    EXPECT_EQ(o.tasks, 2);
    const std::string script = file_text(o.script);
    EXPECT_NE(script.find("--dir '" + dir.path("it'\\''s $(here)") + "'"), std::string::npos) << script;
    EXPECT_NE(std::find(o.sbatch.begin(), o.sbatch.end(), "--array=0-1"), o.sbatch.end());
}

}  // namespace
}  // namespace asmplan
