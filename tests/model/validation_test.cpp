// SPDX-License-Identifier: Apache-2.0
// Every bad-input case of the product format: the message names file, field and problem.
#include "model/validation.hpp"

#include <gtest/gtest.h>

#include "io/product_json.hpp"
#include "util/errors.hpp"

namespace asmplan {
namespace {

// A valid 3-part product; tests break one thing at a time.
std::string three(const std::string& parts_extra = "", const std::string& precedence = "[[0,0,0],[1,0,0],[0,1,0]]",
                  const std::string& extra = "") {
    return R"({"name": "t", "parts": [
        {"id": 1, "name": "base", "base": true, "tools": ["A"], "directions": ["-z"]},
        {"id": 2, "name": "pin", "tools": ["B"], "directions": ["-z"]},
        {"id": 3, "name": "cap", "tools": ["A"], "directions": ["+x"])" +
           parts_extra + R"(}],
      "precedence": )" +
           precedence + extra + "}";
}

std::string error_of(const std::string& text) {
    try {
        parse_product(text, "t.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void expect_error(const std::string& text, std::initializer_list<const char*> fragments) {
    const std::string message = error_of(text);
    ASSERT_FALSE(message.empty()) << "accepted: " << text;
    EXPECT_EQ(message.rfind("t.json", 0), 0u) << message;
    for (const char* f : fragments) EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' not in: " << message;
}

TEST(Validation, AValidProductIsAccepted) { EXPECT_EQ(error_of(three()), ""); }

TEST(Validation, WrongMatrixSizes) {
    expect_error(three("", "[[0,0,0],[1,0,0]]"), {"precedence", "has 2 rows", "3 x 3"});
    expect_error(three("", "[[0,0,0],[1,0],[0,1,0]]"), {"precedence[1]", "row 2 (part 2) has 2 entries; expected 3"});
    expect_error(three("", "[[0,0,0],[1,0,0],[0,1,0]]", R"(, "stability": [[0,0],[0,0]])"), {"stability", "has 2 rows"});
}

std::vector<ValidationIssue> tool_warnings(const std::string& text) {
    std::vector<ValidationIssue> found;
    for (const auto& issue : validate(parse_product(text, "t.json")).issues)
        if (issue.field.find("tools") != std::string::npos) found.push_back(issue);
    return found;
}

TEST(Validation, PartsWithoutToolsGiveOneWarning) {
    auto strip = [](std::string text, const std::string& tools) { return text.replace(text.find(tools), tools.size(), "[]"); };
    const auto one = tool_warnings(strip(three(), R"(["B"])"));
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].severity, ValidationIssue::Severity::Warning);
    EXPECT_EQ(one[0].field, "parts[1].tools");
    EXPECT_EQ(one[0].message, "part 2 has no candidate tool; it never causes a tool change");
    const auto two = tool_warnings(strip(strip(three(), R"(["B"])"), R"(["A"])"));
    ASSERT_EQ(two.size(), 1u);
    EXPECT_EQ(two[0].message, "parts 1, 2 have no candidate tool; they never cause a tool change");
    const auto all = tool_warnings(strip(strip(strip(three(), R"(["B"])"), R"(["A"])"), R"(["A"])"));
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(all[0].message, "no part has a candidate tool; tool changes are always 0");
    EXPECT_TRUE(tool_warnings(three()).empty());
}

TEST(Validation, UnknownDirectionLabel) {
    const std::string bad = R"({"parts": [{"id": 1, "directions": ["-z", "up"]}], "precedence": [[0]]})";
    expect_error(bad, {"parts[0].directions[1]", "unknown direction label 'up'", "+x -x +y -y +z -z"});
    // The papers' spellings are accepted.
    EXPECT_EQ(error_of(R"({"parts": [{"id": 1, "directions": ["X+", "z-"]}], "precedence": [[0]]})"), "");
}

TEST(Validation, DuplicateIds) {
    const std::string bad = R"({"parts": [{"id": 1}, {"id": 1}], "precedence": [[0,0],[0,0]]})";
    expect_error(bad, {"parts[1].id", "duplicate id 1 (also parts[0])"});
    const std::string gap = R"({"parts": [{"id": 1}, {"id": 3}], "precedence": [[0,0],[0,0]]})";
    expect_error(gap, {"parts[1].id", "id 3 where 2 was expected"});
}

TEST(Validation, SelfPrecedence) {
    expect_error(three("", "[[0,0,0],[1,1,0],[0,1,0]]"), {"precedence[1][1]", "part 2 is listed as its own predecessor"});
}

// A cycle is no malformed file but a product that cannot be assembled: InfeasibleProduct,
// "no feasible plan" (exit 1), with the cycle named.
TEST(Validation, CyclicPrecedenceNamesTheCycle) {
    std::string message;
    try {
        parse_product(three("", "[[0,0,1],[1,0,0],[0,1,0]]"), "t.json");
    } catch (const InfeasibleProduct& e) {
        message = e.what();
    }
    ASSERT_FALSE(message.empty()) << "a cyclic precedence was not refused as infeasible";
    EXPECT_EQ(message.rfind("t.json: no feasible sequence", 0), 0u) << message;
    for (const char* f :
         {"precedence", "cyclic", "1 needs 3 before it", "3 needs 2 before it", "2 needs 1 before it", "1 -> 3 -> 2 -> 1"})
        EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' not in: " << message;
    // With a malformed field beside it, the file is bad input first.
    expect_error(three(R"(, "count": 0)", "[[0,0,1],[1,0,0],[0,1,0]]"), {"parts[2].count", "cycle 1 -> 3 -> 2 -> 1"});
}

TEST(Validation, ValuesOutOfRange) {
    expect_error(three("", "[[0,0,0],[2,0,0],[0,1,0]]"), {"precedence[1][0]", "value 2 out of range [0, 1]"});
    expect_error(three("", "[[0,0,0],[1,0,0],[0,1,0]]", R"(, "stability": [[0,0,0],[0,0,7],[0,0,0]])"),
                 {"stability[1][2]", "value 7 out of range [0, 3]"});
    expect_error(three(R"(, "count": 0)"), {"parts[2].count", "count 0 must lie in [1, 10000]"});
    expect_error(three(R"(, "base": true)"), {"parts", "2 parts are marked base"});
    expect_error(three(R"(, "type": "gadget")"), {"parts[2].type", "unknown part type 'gadget'"});
    expect_error(three(R"(, "count": "two")"), {"parts[2].count", "expected an integer"});
    expect_error(three(R"(, "count": 99999999999)"), {"parts[2].count", "integer 99999999999 is out of range"});
}

// A NUL ends a C string: the rules engine would read "ab" where the file says "ab\0cd"
// (issue 31). Written as JSON's \u0000, the only way a NUL reaches a name.
TEST(Validation, ANulInANameIsRefused) {
    std::string nul_part = three();
    nul_part.replace(nul_part.find("\"pin\""), 5, "\"p\\u0000in\"");
    expect_error(nul_part, {"parts[1].name", "contains a NUL character"});
    std::string nul_tool = three();
    nul_tool.replace(nul_tool.find("[\"B\"]"), 5, "[\"B\\u0000\"]");
    expect_error(nul_tool, {"parts[1].tools[0]", "contains a NUL character"});
    expect_error(three(R"(, "operation": "scr\u0000ew")"), {"parts[2].operation", "contains a NUL character"});
    std::string nul_product = three();
    nul_product.replace(nul_product.find("\"t\""), 3, "\"t\\u0000\"");
    expect_error(nul_product, {"name", "contains a NUL character"});
}

TEST(Validation, UnknownFieldsAreRefused) {
    expect_error(three(R"(, "colour": "red")"), {"parts[2].colour", "unknown field"});
    expect_error(three(R"(, "attributes": {"colour": "red"})"), {"parts[2].attributes.colour", "unknown field"});
    expect_error(three(R"(, "attributes": {"mass": -1})"), {"parts[2].attributes.mass", "must be >= 0"});
    expect_error(three("", "[[0,0,0],[1,0,0],[0,1,0]]", R"(, "precedance": [])"), {"precedance", "unknown field"});
}

TEST(Validation, MissingRequiredFields) {
    expect_error(R"({"name": "x", "precedence": []})", {"required field 'parts' is missing"});
    expect_error(R"({"parts": [{"id": 1}]})", {"required field 'precedence' is missing"});
    expect_error(R"({"parts": [{"name": "a"}], "precedence": [[0]]})", {"parts[0]", "required field 'id'"});
}

TEST(Validation, MalformedJsonGivesLineAndColumn) {
    const std::string bad = "{\n  \"parts\": [\n    {\"id\": 1,}\n  ]\n}";
    expect_error(bad, {"t.json:3:", "malformed JSON"});
}

TEST(Validation, InterferenceMatrixChecks) {
    expect_error(three("", "[[0,0,0],[1,0,0],[0,1,0]]", R"(, "interference": {"+q": []})"),
                 {"interference.+q", "unknown direction label '+q'"});
    expect_error(three("", "[[0,0,0],[1,0,0],[0,1,0]]", R"(, "interference": {"+x": [[1,0,0],[0,0,0],[0,0,0]]})"),
                 {"interference.+x[0][0]", "part 1 cannot interfere with itself"});
}

TEST(Validation, CycleFinderReturnsAClosedCycle) {
    const IntMatrix m{{0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    EXPECT_TRUE(find_precedence_cycle(m).empty());
    const IntMatrix c{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
    const auto cycle = find_precedence_cycle(c);
    ASSERT_EQ(cycle.size(), 4u);
    EXPECT_EQ(cycle.front(), cycle.back());
}

}  // namespace
}  // namespace asmplan
