// SPDX-License-Identifier: Apache-2.0
// The project's own STEP example (cad/bracket_example.hpp): the file the build writes imports,
// and what the importer finds follows from the dimensions the model is written with; it plans
// and reports end to end in its bundled cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cad/bracket_example.hpp"
#include "cad/cad_import.hpp"
#include "cli/cli.hpp"
#include "util/errors.hpp"
#include "../support/binary_dir.hpp"
#include "../support/cli_run.hpp"

namespace asmplan {
namespace {

using nlohmann::json;

std::string bundled_example() { return testing::binary_dir() + "/examples/bracket_assembly.stp"; }

int index_of(const Product& p, const std::string& name) {
    for (std::size_t k = 0; k < p.parts.size(); ++k)
        if (p.parts[k].name == name) return static_cast<int>(k);
    ADD_FAILURE() << "no part named " << name;
    return 0;
}

// I_d[i][j]: part i arriving along d collides with part j.
int blocks(const Product& p, Direction d, const std::string& moving, const std::string& standing) {
    const auto it = p.interference.find(d);
    if (it == p.interference.end()) return 0;
    return it->second[static_cast<std::size_t>(index_of(p, moving))][static_cast<std::size_t>(index_of(p, standing))];
}

TEST(BracketExample, TheBuildWritesItAndItImportsWithTheModelsNames) {
    ASSERT_TRUE(std::filesystem::is_regular_file(bundled_example())) << bundled_example() << " was not written by the build";
    const CadImport imported = import_cad(bundled_example());
    const Product& p = imported.product;
    EXPECT_EQ(p.name, "bracket_assembly");
    ASSERT_EQ(p.size(), 6);
    for (const char* name : {"base_plate", "angle_bracket", "bolt_M8 #1", "bolt_M8 #2", "nut_M8 #1", "nut_M8 #2"})
        index_of(p, name);
}

TEST(BracketExample, TheBlockingFollowsFromTheDimensions) {
    const Product p = import_cad(bundled_example()).product;
    for (const std::string k : {"1", "2"}) {
        const std::string bolt = "bolt_M8 #" + k, nut = "nut_M8 #" + k;
        // The bracket coming down onto a mounted bolt meets its head (13 mm head over a 9 mm hole);
        // a bolt coming down into the bracket passes (8 mm shank in a 9 mm hole).
        EXPECT_EQ(blocks(p, Direction::MinusZ, "angle_bracket", bolt), 1) << bolt;
        EXPECT_EQ(blocks(p, Direction::MinusZ, bolt, "angle_bracket"), 0) << bolt;
        EXPECT_EQ(blocks(p, Direction::MinusZ, bolt, "base_plate"), 0) << bolt;
        // The nut rising onto its bolt slides along the shank (its bore is the shank's diameter:
        // contact, not interference); the plate rising from below would pass through the nut.
        EXPECT_EQ(blocks(p, Direction::PlusZ, nut, bolt), 0) << nut;
        EXPECT_EQ(blocks(p, Direction::PlusZ, "base_plate", nut), 1) << nut;
        // Sideways, the bracket's foot would cut through the shank.
        EXPECT_EQ(blocks(p, Direction::PlusX, "angle_bracket", bolt), 1) << bolt;
        EXPECT_EQ(blocks(p, Direction::PlusY, "angle_bracket", bolt), 1) << bolt;
    }
}

TEST(BracketExample, ItPlansAndReportsInItsBundledCell) {
    testing::ScratchDir dir;
    const testing::CliResult check = testing::run({"check", bundled_example(), "--json"});
    ASSERT_EQ(check.code, exit_ok) << check.err;
    EXPECT_TRUE(json::parse(check.out).at("feasible").get<bool>());
    // A bolt before the bracket leaves the bracket no way in.
    const Product p = import_cad(bundled_example()).product;
    const std::string bolt_first = fmt::format("{},{},{},{},{},{}", index_of(p, "base_plate") + 1, index_of(p, "bolt_M8 #1") + 1,
                                               index_of(p, "angle_bracket") + 1, index_of(p, "bolt_M8 #2") + 1,
                                               index_of(p, "nut_M8 #1") + 1, index_of(p, "nut_M8 #2") + 1);
    EXPECT_EQ(testing::run({"eval", bundled_example(), "--sequence", bolt_first}).code, exit_no_plan);
    const testing::CliResult plan = testing::run({"plan", bundled_example(), "--out", dir.path("program"), "--json"});
    ASSERT_EQ(plan.code, exit_ok) << plan.err;
    const json j = json::parse(plan.out);
    const std::vector<int> sequence = j.at("sequence").get<std::vector<int>>();
    const auto position = [&](const std::string& name) {
        return std::find(sequence.begin(), sequence.end(), index_of(p, name) + 1) - sequence.begin();
    };
    EXPECT_LT(position("angle_bracket"), position("bolt_M8 #1"));
    EXPECT_LT(position("angle_bracket"), position("bolt_M8 #2"));
    EXPECT_LT(position("bolt_M8 #1"), position("nut_M8 #1"));
    EXPECT_LT(position("bolt_M8 #2"), position("nut_M8 #2"));
    const testing::CliResult checked = testing::run({"program", "--check", dir.path("program/BRACKET.JBI")});
    EXPECT_EQ(checked.code, exit_ok) << checked.out << checked.err;
    const testing::CliResult report = testing::run({"report", bundled_example(), "--out", dir.path("report.html")});
    ASSERT_EQ(report.code, exit_ok) << report.err;
    const std::string html = testing::file_text(dir.path("report.html"));
    EXPECT_NE(html.find("bolt_M8 #1"), std::string::npos);
}

TEST(BracketExample, OtherDimensionsAreAnotherAssemblyAndImpossibleOnesAreRefused) {
    testing::ScratchDir dir;
    BracketExample wide;
    wide.bolt_spacing = 75;
    wide.foot_length = 110;
    const std::string path = dir.path("bracket_assembly.stp");
    write_bracket_example(path, wide);
    const Product p = import_cad(path).product;
    EXPECT_EQ(blocks(p, Direction::MinusZ, "angle_bracket", "bolt_M8 #2"), 1);
    BracketExample loose;
    loose.clearance_hole = 7;  // narrower than the 8 mm shank
    EXPECT_THROW(write_bracket_example(dir.path("bad.stp"), loose), UsageError);
    EXPECT_FALSE(std::filesystem::exists(dir.path("bad.stp")));
}

}  // namespace
}  // namespace asmplan
