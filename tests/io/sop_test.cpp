// SPDX-License-Identifier: Apache-2.0
// TSPLIB SOP files as products: both file forms, the precedence and costs they carry, the path
// cost in the TSPLIB convention, and the instances the exact solver proves today, against the
// proven optima the literature reports (../shared/sop/README.md). The instances are public
// TSPLIB files, not the project's: they are read from the shared benchmark folder beside the
// clone (ASMPLAN_SHARED_DIR), and the tests that need them skip, saying so, where it is absent.
#include "io/sop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "constraints/problem.hpp"
#include "util/errors.hpp"
#include "../support/cli_run.hpp"

namespace asmplan {
namespace {

// br17.10 and br17.12 in the form TSPLIB distributes them (18 nodes, with their header) are in
// the shared folder's tsplib/; the copy of br17.10 in the benchmark set itself is garbled.
std::string sop_path(const std::string& name) {
    const std::string folder = std::string(ASMPLAN_SHARED_DIR) + "/sop/";
    return folder + (name.rfind("br17", 0) == 0 ? "tsplib/" : "") + name + ".sop";
}

#define REQUIRE_SHARED_SOP(name)                                                                                 \
    if (!std::filesystem::is_regular_file(sop_path(name)))                                                        \
    GTEST_SKIP() << sop_path(name) << " is absent: the public SOP instances are read from the shared benchmark " \
                    "folder beside the clone, not shipped with the project"

// The matrix as plain numbers, read here without the library, for an independent path cost.
std::vector<std::vector<long long>> raw_matrix(const std::string& path) {
    std::istringstream in(testing::file_text(path));
    std::vector<long long> v;
    for (long long x; in >> x;) v.push_back(x);
    const auto n = static_cast<std::size_t>(std::llround(std::sqrt(static_cast<double>(v.size()))));
    std::vector<std::vector<long long>> m(n, std::vector<long long>(n));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) m[i][j] = v[i * n + j];
    return m;
}

TEST(Sop, TheBareMatrixBecomesAProductWithItsPrecedenceAndCosts) {
    REQUIRE_SHARED_SOP("ESC07");
    const Product p = read_sop_file(sop_path("ESC07"));
    const auto raw = raw_matrix(sop_path("ESC07"));
    ASSERT_EQ(p.size(), 9);
    EXPECT_TRUE(is_sop_product(p));
    for (std::size_t i = 0; i < raw.size(); ++i)
        for (std::size_t j = 0; j < raw.size(); ++j) {
            if (raw[i][j] == -1) EXPECT_EQ(p.precedence[i][j], 1) << i << "," << j;
            else EXPECT_EQ((*p.transition_cost)[i][j], static_cast<double>(raw[i][j]));
        }
    // Node 1 first and node 9 last.
    for (std::size_t i = 1; i < 9; ++i) EXPECT_EQ(p.precedence[i][0], 1);
    for (std::size_t j = 0; j < 8; ++j) EXPECT_EQ(p.precedence[8][j], 1);
    // The path cost is the sum of the arcs, as TSPLIB counts it.
    const std::vector<int> path{1, 2, 5, 3, 8, 7, 6, 4, 9};
    long long expected = 0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) expected += raw[static_cast<std::size_t>(path[k] - 1)][static_cast<std::size_t>(path[k + 1] - 1)];
    EXPECT_EQ(sop_path_cost(p, path), expected);
}

TEST(Sop, TheTsplibHeaderFormReadsTheSame) {
    REQUIRE_SHARED_SOP("ESC07");
    const std::string matrix = testing::file_text(sop_path("ESC07"));
    const std::string text = "NAME: ESC07.sop\nTYPE: SOP\nCOMMENT: Received by Norbert Ascheuer\nDIMENSION: 9\n"
                             "EDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n9\n" + matrix + "EOF\n";
    const Product a = parse_sop(text, "ESC07.sop"), b = read_sop_file(sop_path("ESC07"));
    EXPECT_EQ(a.name, "ESC07.sop");
    EXPECT_EQ(a.precedence, b.precedence);
    EXPECT_EQ(*a.transition_cost, *b.transition_cost);
    EXPECT_NE(a.description.find("Received by Norbert Ascheuer"), std::string::npos);
}

TEST(Sop, BadFilesNameTheLineAndTheProblem) {
    auto error = [](const std::string& text) {
        try {
            parse_sop(text, "x.sop");
        } catch (const ValidationError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(error("TYPE: TSP\n"), "x.sop:1: TYPE: 'TSP': only SOP files are read here");
    EXPECT_EQ(error("0 1 2\n-1 0\n-1 -1 0\n"), "x.sop:2: 2 numbers on this line, 3 on most others: 8 numbers are not a square matrix");
    EXPECT_EQ(error("0 1 2\n-1 0 3\n"), "x.sop:2: 6 numbers are not a square matrix");
    EXPECT_EQ(error("DIMENSION: 3\nEDGE_WEIGHT_SECTION\n0 1\n-1 0\nEOF\n"), "x.sop: DIMENSION is 3 but the matrix is 2 x 2");
    // The section opens with the dimension again (TSPLIB): another number there is refused.
    EXPECT_EQ(error("DIMENSION: 2\nEDGE_WEIGHT_SECTION\n7\n0 1\n-1 0\nEOF\n"),
              "x.sop:3: EDGE_WEIGHT_SECTION opens with 7, but DIMENSION is 2");
    EXPECT_EQ(error("DIMENSION: 3\nEDGE_WEIGHT_SECTION\n2\n0 1\n-1 0\nEOF\n"),
              "x.sop:3: DIMENSION is 3, but EDGE_WEIGHT_SECTION opens with 2 and holds a 2 x 2 matrix");
    EXPECT_EQ(error("0 1 2\n-1 -1 3\n-1 -1 0\n"), "x.sop:2: entry (2, 2): node 2 cannot come before itself");
    EXPECT_EQ(error("0 1 2\n-1 0 x\n-1 -1 0\n"), "x.sop:2: entry (2, 3): 'x' is not an integer");
    EXPECT_EQ(error("0 -7\n-1 0\n"), "x.sop:1: entry (1, 2): -7 is neither -1 nor a cost in [0, 10^9]");
    EXPECT_EQ(error("FOO: 1\n"), "x.sop:1: unknown TSPLIB keyword 'FOO'");
    EXPECT_EQ(error(""), "x.sop: no matrix: expected n lines of n integers (or a TSPLIB SOP file)");
    // A cycle of -1 entries: the product's validation names it, and the CLI exits 1 (no
    // feasible plan: the file is well-formed, the order it asks for cannot exist).
    testing::ScratchDir dir;
    const std::string cyclic = dir.write("cyclic.sop", "0 0 0 0\n-1 0 -1 0\n-1 -1 0 0\n-1 -1 -1 0\n");
    const testing::CliResult r = testing::run({"check", cyclic});
    EXPECT_EQ(r.code, exit_no_plan);
    EXPECT_NE(r.err.find("cyclic.sop"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cycle"), std::string::npos) << r.err;
}

// The proven optima of ESC07, ESC11 and ESC12 (Ascheuer's instances; best known values of the
// SOP literature, e.g. Gambardella, Montemanni and Weyland 2012), found and proven by `solve`,
// which picks the travel objective for an SOP file by itself.
TEST(Sop, TheExactSolverProvesTheSmallInstancesAtTheirKnownOptima) {
    REQUIRE_SHARED_SOP("ESC12");
    for (const auto& [name, optimum] : std::vector<std::pair<std::string, long long>>{{"ESC07", 2125}, {"ESC11", 2075}, {"ESC12", 1675}}) {
        const testing::CliResult r = testing::run({"solve", sop_path(name), "--json"});
        ASSERT_EQ(r.code, 0) << name << r.err;
        const auto j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["status"], "optimal") << name;
        EXPECT_EQ(j["tsplib_cost"].get<long long>(), optimum) << name;
        EXPECT_EQ(j["objective"]["spec"], sop_objective) << name;
        const testing::CliResult text = testing::run({"solve", sop_path(name)});
        EXPECT_NE(text.out.find("TSPLIB path cost: " + std::to_string(optimum) + "\n"), std::string::npos) << text.out;
    }
}

// The branch and bound proves ESC25 too, and the smaller ones, at the same known optima.
TEST(Sop, TheBranchAndBoundProvesEsc07ToEsc25AtTheirKnownOptima) {
    REQUIRE_SHARED_SOP("ESC25");
    for (const auto& [name, optimum] : std::vector<std::pair<std::string, long long>>{
             {"ESC07", 2125}, {"ESC11", 2075}, {"ESC12", 1675}, {"ESC25", 1681}}) {
        const testing::CliResult r = testing::run({"solve", sop_path(name), "--algo", "bnb", "--json"});
        ASSERT_EQ(r.code, 0) << name << r.err;
        const auto j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["status"], "optimal") << name;
        EXPECT_EQ(j["tsplib_cost"].get<long long>(), optimum) << name;
        EXPECT_EQ(j["exact"]["optimal_weighted_cost"].get<double>(), static_cast<double>(optimum)) << name;
        EXPECT_FALSE(j["exact"].contains("feasible_sequences")) << "the branch and bound does not count sequences";
    }
}

// br17.10 and br17.12 as TSPLIB distributes them (18 nodes, with their header; ../shared/sop/README.md):
// both are read in the header form, carry the -1 entries of their matrices as precedence, and
// both the DP and the branch and bound prove the literature's optimum of 55.
TEST(Sop, TheOriginalBr17FilesAreReadWithTheirHeaderAndProvenAt55) {
    REQUIRE_SHARED_SOP("br17.10");
    for (const std::string name : {"br17.10", "br17.12"}) {
        std::istringstream in(testing::file_text(sop_path(name)));
        std::vector<std::string> words;
        for (std::string w; in >> w;) words.push_back(w);
        const auto section = std::find(words.begin(), words.end(), "EDGE_WEIGHT_SECTION");
        ASSERT_NE(section, words.end()) << name;
        ASSERT_EQ(*(section + 1), "18") << name;
        std::vector<long long> raw;
        for (auto w = section + 2; w != words.end() && *w != "EOF"; ++w) raw.push_back(std::stoll(*w));
        ASSERT_EQ(raw.size(), 18u * 18u) << name;
        const Product p = read_sop_file(sop_path(name));
        ASSERT_EQ(p.size(), 18) << name;
        EXPECT_EQ(p.name, name + ".sop");
        int minus_ones = 0;
        for (std::size_t i = 0; i < 18; ++i)
            for (std::size_t j = 0; j < 18; ++j) {
                if (raw[i * 18 + j] != -1) continue;
                ++minus_ones;
                EXPECT_EQ(p.precedence[i][j], 1) << name << " " << i << "," << j;
            }
        // Beyond "node 1 first, node 18 last" (the 17 + 16 entries of the first column and the last row).
        EXPECT_GT(minus_ones, 17 + 16) << name;
        for (const std::string algo : {"exact", "bnb"}) {
            const testing::CliResult r = testing::run({"solve", sop_path(name), "--algo", algo, "--json"});
            ASSERT_EQ(r.code, 0) << name << " " << algo << r.err;
            const auto j = nlohmann::json::parse(r.out);
            EXPECT_EQ(j["status"], "optimal") << name << " " << algo;
            EXPECT_EQ(j["tsplib_cost"].get<long long>(), 55) << name << " " << algo;
        }
    }
}

}  // namespace
}  // namespace asmplan

namespace asmplan {
namespace {

// The iterated local search on two instances beyond the exact DP, with a fixed evaluation budget
// (not a time; under the travel objective each priced move counts as one evaluation): it reaches their proven optima, 1681 and 83005 (the SOP
// literature's values, ../shared/sop/README.md), and the same seed gives the same sequence.
TEST(Sop, TheLocalSearchReachesTheProvenOptimaOfEsc25AndP43) {
    REQUIRE_SHARED_SOP("p43.4");
    for (const auto& [name, optimum] : std::vector<std::pair<std::string, long long>>{{"ESC25", 1681}, {"p43.4", 83005}}) {
        const std::vector<std::string> args{"solve", sop_path(name), "--algo", "ils", "--seed", "1", "--max-evaluations", "3000000", "--json"};
        const testing::CliResult r = testing::run(args);
        ASSERT_EQ(r.code, 0) << name << r.err;
        const auto j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["tsplib_cost"].get<long long>(), optimum) << name;
        EXPECT_EQ(j["sequence"], nlohmann::json::parse(testing::run(args).out)["sequence"]) << name;
    }
}

}  // namespace
}  // namespace asmplan
