// SPDX-License-Identifier: Apache-2.0
// What reaches a terminal or a spreadsheet: control characters from input files are shown, not
// obeyed, and no CSV cell starts a formula (issue 31, item 7).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "cli/cli.hpp"
#include "report/svg_chart.hpp"
#include "util/terminal_text.hpp"
#include "../support/cli_run.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

bool has_raw_controls(const std::string& text, bool allow_carriage_return = false) {
    for (std::size_t k = 0; k < text.size(); ++k) {
        const auto c = static_cast<unsigned char>(text[k]);
        if ((c < 0x20 && c != '\n' && c != '\t' && !(c == '\r' && allow_carriage_return)) || c == 0x7F) return true;
        if (c == 0xC2 && k + 1 < text.size() && static_cast<unsigned char>(text[k + 1]) <= 0x9F) return true;
    }
    return false;
}

TEST(Terminal, ControlCharactersAreShownNotObeyed) {
    EXPECT_EQ(escape_controls("a\x1b[31mb"), "a\\x1b[31mb");
    EXPECT_EQ(escape_controls("title\x1b]0;pwned\x07"), "title\\x1b]0;pwned\\x07");
    EXPECT_EQ(escape_controls("over\rwrite"), "over\\x0dwrite");
    EXPECT_EQ(escape_controls("del\x7f"), "del\\x7f");
    EXPECT_EQ(escape_controls("csi \xc2\x9b"
                              "2J"),
              "csi \\u009b2J");  // U+009B, CSI in C1
    EXPECT_EQ(escape_controls("lines\n\tand tabs"), "lines\n\tand tabs");
    // UTF-8 text passes whole; bytes that are not UTF-8 are shown.
    EXPECT_EQ(escape_controls("Pınar Özçelik → 2 µm"), "Pınar Özçelik → 2 µm");
    EXPECT_EQ(escape_controls("bad \xff\xfe"), "bad \\xff\\xfe");
    EXPECT_EQ(escape_controls("cut \xc3"), "cut \\xc3");
    EXPECT_EQ(escape_controls("overlong \xc0\x80"), "overlong \\xc0\\x80");
    // A sequence split across writes is still recognised.
    std::ostringstream out;
    {
        ControlEscapingStream safe(out, false);
        safe << "x\xc2";
        safe.flush();
        safe << "\x9b"
             << "y";
    }
    EXPECT_EQ(out.str(), "x\\u009by");
}

TEST(Terminal, NamesFromAProductReachTheTerminalEscaped) {
    const testing::ScratchDir dir;
    nlohmann::json product = nlohmann::json::parse(testing::file_text(testing::product_path("motor_drive")));
    const std::string hostile =
        "bolt\x1b]0;owned\x07\x1b[2J\xc2\x9b"
        "1m";
    product["parts"][0]["name"] = hostile;
    product["name"] = "motor\x1b[31m";
    const std::string path = dir.write("hostile.json", product.dump());
    for (const std::vector<std::string>& args : {std::vector<std::string>{"check", path},
                                                 {"solve", path, "--algo", "exact"},
                                                 {"eval", path, "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10"}}) {
        const testing::CliResult r = testing::run(args);
        SCOPED_TRACE(args.front());
        EXPECT_FALSE(has_raw_controls(r.out)) << r.out;
        EXPECT_FALSE(has_raw_controls(r.err, true)) << r.err;
    }
    const testing::CliResult shown = testing::run({"solve", path, "--algo", "exact"});
    EXPECT_NE(shown.out.find("bolt\\x1b]0;owned\\x07"), std::string::npos) << shown.out;
    // JSON stays JSON, with the same strings.
    const testing::CliResult json = testing::run({"check", path, "--json"});
    ASSERT_EQ(json.code, exit_ok) << json.err;
    EXPECT_FALSE(has_raw_controls(json.out));
    EXPECT_EQ(nlohmann::json::parse(json.out)["product"], "motor\x1b[31m");
    const testing::CliResult solved = testing::run({"solve", path, "--algo", "exact", "--json"});
    ASSERT_EQ(solved.code, exit_ok) << solved.err;
    const auto steps = nlohmann::json::parse(solved.out)["metrics"]["steps"];
    bool found = false;
    for (const auto& step : steps) found = found || step["name"] == hostile;
    EXPECT_TRUE(found);
    // An error that quotes the input shows it escaped too.
    product["parts"][0]["directions"] = {"\x1b[2Jup"};
    const testing::CliResult bad = testing::run({"check", dir.write("bad.json", product.dump())});
    EXPECT_EQ(bad.code, exit_bad_input);
    EXPECT_FALSE(has_raw_controls(bad.err, true)) << bad.err;
    EXPECT_NE(bad.err.find("\\x1b[2Jup"), std::string::npos) << bad.err;
}

TEST(Terminal, NoCsvCellStartsAFormula) {
    const std::string csv =
        csv_text({"name", "value"}, {{"=HYPERLINK(\"http://x\")", "-1.5"}, {"+cmd", "@SUM(A1)"}, {"-z", "1e3"}});
    EXPECT_NE(csv.find("\"'=HYPERLINK(\"\"http://x\"\")\",-1.5"), std::string::npos) << csv;
    EXPECT_NE(csv.find("'+cmd,'@SUM(A1)"), std::string::npos) << csv;
    // A direction is text, a number stays a number.
    EXPECT_NE(csv.find("'-z,1e3"), std::string::npos) << csv;
}

}  // namespace
}  // namespace asmplan
