// SPDX-License-Identifier: Apache-2.0
// Enclosed-shell products on hand-made examples, where equation 2 of Song et al. 2014 can be worked
// by hand: the relation cells, Table 1, equation 4, the axial and radial direction rules, the
// infeasible cases, and subassembly identification.
#include "constraints/shell.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "constraints/relation_matrix.hpp"
#include "constraints/subassembly_identification.hpp"
#include "io/product_json.hpp"
#include "util/errors.hpp"
#include "objective/objective.hpp"
#include "solvers/registry.hpp"
#include "solvers/shell_ant_colony.hpp"

namespace asmplan {
namespace {

PartSet part_set(const Problem& pb, std::initializer_list<int> indices) {
    PartSet s = pb.empty_set();
    for (int i : indices) s.insert(i);
    return s;
}


// a_ij rows as strings of 0/1, e.g. {"011", "100", "000"}.
std::string matrix_json(const std::vector<std::string>& rows) {
    std::string out = "[";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        out += i ? ",[" : "[";
        for (std::size_t j = 0; j < rows[i].size(); ++j) out += std::string(j ? "," : "") + rows[i][j];
        out += "]";
    }
    return out + "]";
}

Product shell_product(const std::vector<std::string>& names, const std::vector<std::string>& a, const std::string& codes,
                      const std::string& subassemblies = "", int foundation = 1) {
    std::string parts;
    for (std::size_t i = 0; i < names.size(); ++i)
        parts += fmt::format("{}{{\"id\": {}, \"name\": \"{}\"}}", i ? "," : "", i + 1, names[i]);
    const std::string given_foundation = foundation > 0 ? fmt::format("\"foundation\": {}, ", foundation) : "";
    std::string text = fmt::format(R"({{"name": "hand", "parts": [{}], "shell": {{{}"component_codes": {},
        "interference_y": {}}}{}}})",
                                   parts, given_foundation, codes, matrix_json(a),
                                   subassemblies.empty() ? "" : ", \"subassemblies\": " + subassemblies);
    return parse_product(text, "hand.json");
}

std::vector<int> seq(std::initializer_list<int> ids) {
    std::vector<int> s;
    for (int id : ids) s.push_back(id - 1);
    return s;
}

TEST(RelationCell, ReadsAndWritesThePapersSpelling) {
    EXPECT_EQ(parse_relation_cell("0-2 0"), (RelationCell{0, -2, 0}));
    EXPECT_EQ(parse_relation_cell("1 2-1"), (RelationCell{1, 2, -1}));
    EXPECT_EQ(parse_relation_cell("0 1 1"), (RelationCell{0, 1, 1}));
    EXPECT_EQ(parse_relation_cell("0-1-1"), (RelationCell{0, -1, -1}));
    EXPECT_EQ(parse_relation_cell("1 -2 0"), (RelationCell{1, -2, 0}));
    for (const char* bad : {"2-2 0", "0 0 0", "0 3 0", "0-2 2", "0-2", "0-2 0 1", "x", ""})
        EXPECT_FALSE(parse_relation_cell(bad)) << bad;
    for (int a : {0, 1})
        for (int l : {-2, -1, 1, 2})
            for (int n : {-1, 0, 1}) {
                const RelationCell c{a, l, n};
                EXPECT_EQ(parse_relation_cell(format_relation_cell(c)), c);
            }
    EXPECT_EQ(format_relation_cell({0, -2, 0}), "0-2 0");
    EXPECT_EQ(format_relation_cell({1, 2, -1}), "1 2-1");
}

TEST(RelationMatrix, TableOneOfTheSubassemblyStyles) {
    EXPECT_EQ(subassembly_style_relation(false, false), -2);
    EXPECT_EQ(subassembly_style_relation(false, true), -1);
    EXPECT_EQ(subassembly_style_relation(true, false), 1);
    EXPECT_EQ(subassembly_style_relation(true, true), 2);
}

TEST(RelationMatrix, TheTableLayoutReadsBackAndBadCellsAreNamed) {
    const RelationMatrix m{{{0, -2, 0}, {1, -1, -1}}, {{0, 1, 1}, {0, 2, 0}}};
    EXPECT_EQ(parse_relation_table(format_relation_table(m), "m.txt"), m);
    // Figure 4's own spacing: cells glued together by their minus signs.
    EXPECT_EQ(parse_relation_table("1\t2\n1\t0-2 0\t1-1-1\n2\t0 1 1\t0 2 0\n", "m.txt"), m);
    try {
        parse_relation_table("1 2\n1 0-2 0\n2 0 1 1 0 2 0\n", "m.txt");
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("m.txt: row 1: cell 2 is missing"), std::string::npos) << e.what();
    }
}

TEST(RelationMatrix, AProductMayNameAFigureFourTableFile) {
    const auto dir = std::filesystem::temp_directory_path() / ("asmplan_relation_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "figure4.txt") << "\t1\t2\t3\n1\t0 2 0\t1 2-1\t0 2 0\n2\t1-1 1\t0-2 0\t0-2 1\n3\t1-1 0\t0-2-1\t0-2 0\n";
    const std::string product = (dir / "three.json").string();
    std::ofstream(product) << R"({"parts": [{"id": 1}, {"id": 2}, {"id": 3}], "shell": {"foundation": 1,
        "component_codes": [0, 1, 0], "relation_matrix": "figure4.txt"}})";
    const Product p = read_product_file(product);
    ASSERT_TRUE(p.shell);
    EXPECT_EQ(p.shell->relation_matrix[1][0], (RelationCell{1, -1, 1}));
    EXPECT_EQ(p.shell->interference_y, (IntMatrix{{0, 1, 0}, {1, 0, 0}, {1, 0, 0}}));
    // A short row is named with its file.
    std::ofstream(dir / "figure4.txt") << "\t1\t2\t3\n1\t0 2 0\t1 2-1\n2\t1-1 1\t0-2 0\t0-2 1\n3\t1-1 0\t0-2-1\t0-2 0\n";
    try {
        read_product_file(product);
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("figure4.txt: row 1: cell 3 is missing"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

TEST(RelationGuidance, EquationFourForEveryPair) {
    // Song et al. 2014 eq. 4, pair by pair.
    EXPECT_DOUBLE_EQ(relation_guidance(2, 0), 1.0);
    EXPECT_DOUBLE_EQ(relation_guidance(2, 1), 1.0);
    EXPECT_DOUBLE_EQ(relation_guidance(1, 0), 0.8);
    EXPECT_DOUBLE_EQ(relation_guidance(1, 1), 0.8);
    EXPECT_DOUBLE_EQ(relation_guidance(2, -1), 0.8);
    EXPECT_DOUBLE_EQ(relation_guidance(-2, 0), 0.6);
    EXPECT_DOUBLE_EQ(relation_guidance(-2, 1), 0.4);
    EXPECT_DOUBLE_EQ(relation_guidance(-1, -1), 0.4);
    EXPECT_DOUBLE_EQ(relation_guidance(-2, -1), 0.2);
    EXPECT_DOUBLE_EQ(relation_guidance(-1, 0), 0.0);
    EXPECT_DOUBLE_EQ(relation_guidance(-1, 1), 0.0);
    EXPECT_DOUBLE_EQ(relation_guidance(1, -1), 0.0);
}

// Figure 2 of Song et al. 2014: 1 shell, 2 gear, 3 end cover. The gear sits inside the shell, which
// holds it along the axis both ways (a21 = a12 = 1); the cover closes the hole on the -Y side
// below the gear, so the cover moved +Y hits the shell and the gear (a31 = a32 = 1).
Product figure_two() { return shell_product({"Shell", "Gear", "End cover"}, {"010", "100", "110"}, "[0, 1, 0]"); }

TEST(ShellDirections, FigureTwoByHand) {
    const Product product = figure_two();
    const Problem pb = compile_problem(product);
    ASSERT_TRUE(pb.is_shell());
    // Identification: the gear is locked by the shell, so it is radial; the cover is axial.
    ASSERT_EQ(pb.subassemblies.size(), 2u);
    EXPECT_TRUE(pb.subassemblies_identified);
    EXPECT_EQ(pb.shell_role[0], ShellRole::Foundation);
    EXPECT_EQ(pb.shell_role[1], ShellRole::Radial);
    EXPECT_EQ(pb.shell_role[2], ShellRole::Axial);
    const Metrics m = evaluate(pb, seq({1, 2, 3}), true);
    ASSERT_TRUE(m.feasible);
    EXPECT_EQ(shell_direction_notation(pb, 0, m.steps[0].free_directions, true), "Basic");
    // Gear: no radial part assembled, so both senses: ±YRa.
    EXPECT_EQ(shell_direction_notation(pb, 1, m.steps[1].free_directions, false), "±YRa");
    // Cover: +a_y = a13 + a23 = 0, -a_y = a31 + a32 = 2 > 0, so -Y.
    EXPECT_EQ(shell_direction_notation(pb, 2, m.steps[2].free_directions, false), "-Y");
    EXPECT_EQ(m.direction_changes, 0);
    // The cover before the gear breaks "the radial subassembly before the axial one related to it".
    const Metrics early_cover = evaluate(pb, seq({1, 3, 2}), true);
    EXPECT_FALSE(early_cover.feasible);
    EXPECT_EQ(early_cover.steps[1].missing_predecessors, 1);
    // The foundation comes first.
    EXPECT_FALSE(evaluate(pb, seq({2, 1, 3})).feasible);
    // a31 = 1 also closes +Y for the cover (the shell lies on its +Y side).
    EXPECT_EQ(explain_blocked(pb, 2, part_set(pb, {0})), "needs 2 first; +Y closed by 1");
}

// An open tube (1) and three axial parts stacked along Y inside it: 2 at the bottom, 3 in the
// middle, 4 on top (a23 = a24 = a34 = 1, nothing touches the tube).
Product stack(const std::string& subassemblies = "") {
    return shell_product({"Tube", "Bottom", "Middle", "Top"}, {"0000", "0011", "0001", "0000"}, "[0, 0, 0, 0]",
                         subassemblies);
}

TEST(ShellDirections, AxialPartsByHandIncludingTheSandwich) {
    const Product product = stack();
    const Problem pb = compile_problem(product);
    auto notation = [&](std::initializer_list<int> order) {
        const Metrics m = evaluate(pb, seq(order), true);
        std::string out;
        for (std::size_t k = 1; k < m.steps.size(); ++k)
            out += (k > 1 ? " " : "") + shell_direction_notation(pb, m.steps[k].part - 1, m.steps[k].free_directions, false);
        return out;
    };
    // 2 first: free both ways; 3: +a_y = a23 = 1 -> +Y; 4: +a_y = a24 + a34 = 2 -> +Y.
    EXPECT_EQ(notation({1, 2, 3, 4}), "±Y +Y +Y");
    // 4 first; 3: -a_y = a34 = 1 -> -Y; 2: -a_y = a23 + a24 = 2 -> -Y.
    EXPECT_EQ(notation({1, 4, 3, 2}), "±Y -Y -Y");
    EXPECT_EQ(notation({1, 3, 2, 4}), "±Y -Y +Y");
    // 3 between 2 and 4: +a_y = a23 = 1 and -a_y = a34 = 1, both positive: cannot go in.
    const Metrics sandwich = evaluate(pb, seq({1, 2, 4, 3}), true);
    EXPECT_FALSE(sandwich.feasible);
    EXPECT_FALSE(sandwich.steps[3].feasible);
    EXPECT_EQ(explain_blocked(pb, 2, part_set(pb, {0, 1, 3})), "+Y closed by 4; -Y closed by 2");
    EXPECT_FALSE(evaluate(pb, seq({1, 4, 2, 3})).feasible);
    // By hand: of the 6 orders of 2, 3, 4 two are infeasible (3 last between 2 and 4); 2,3,4 and
    // 4,3,2 need no redirection; 3,2,4 and 3,4,2 need one.
    SolverOptions options;
    options.max_solutions = 10;
    const SolveResult r = run_solver("exact", pb, make_objective("song", pb), StopCondition{}, options);
    ASSERT_EQ(r.status, Status::Optimal);
    EXPECT_EQ(r.exact->feasible_sequences.to_string(), "4");
    EXPECT_EQ(r.exact->optimal_sequences.to_string(), "2");
    EXPECT_DOUBLE_EQ(r.value, 1.0);  // S = w1 * 0 + w2 * 0 + 1
}

TEST(ShellDirections, PartsOfOneSubassemblyDoNotBlockEachOther) {
    // With 3 and 4 in one subassembly, a34 is set to 0 in equation 2, so 3 may follow 2 and 4.
    const Product product = stack(R"([{"name": "S_a1", "parts": [2], "kind": "axial"},
                                      {"name": "S_a2", "parts": [3, 4], "kind": "axial"}])");
    const Problem pb = compile_problem(product);
    EXPECT_FALSE(pb.subassemblies_identified);
    const Metrics m = evaluate(pb, seq({1, 2, 4, 3}), true);
    ASSERT_TRUE(m.feasible);
    EXPECT_EQ(shell_direction_notation(pb, 2, m.steps[3].free_directions, false), "+Y");
    // Leaving S_a2 unfinished is one separation: 4, then 2, then 3.
    EXPECT_EQ(evaluate(pb, seq({1, 4, 2, 3})).separations, 1);
    EXPECT_EQ(evaluate(pb, seq({1, 2, 4, 3})).separations, 0);
}

// Two radial gears in the shell, each in a subassembly of its own: 2 (code 1) below 3 (code 2),
// so a23 = 1; the shell locks both.
Product two_gears() {
    return shell_product({"Shell", "Gear A", "Gear B"}, {"011", "101", "100"}, "[0, 1, 2]",
                         R"([{"name": "S_r1", "parts": [2], "kind": "radial"},
                             {"name": "S_r2", "parts": [3], "kind": "radial"}])");
}

TEST(ShellDirections, RadialPartsByHand) {
    const Product product = two_gears();
    const Problem pb = compile_problem(product);
    // 3 after 2: -a_y = a32 = 0 over the radial parts, so it can go in; over the radial parts
    // with a smaller code (2), +a_y = a23 = 1 > -a_y = 0: +YRa.
    const Metrics m = evaluate(pb, seq({1, 2, 3}), true);
    ASSERT_TRUE(m.feasible);
    EXPECT_EQ(shell_direction_notation(pb, 1, m.steps[1].free_directions, false), "±YRa");
    EXPECT_EQ(shell_direction_notation(pb, 2, m.steps[2].free_directions, false), "+YRa");
    // 2 after 3: -a_y = a23 = 1 over the radial parts assembled: infeasible.
    const Metrics reverse = evaluate(pb, seq({1, 3, 2}), true);
    EXPECT_FALSE(reverse.feasible);
    EXPECT_EQ(explain_blocked(pb, 1, part_set(pb, {0, 2})), "+Y closed by 3; -Y closed by 3");
}

TEST(ShellDirections, ARedirectionTurnsTheFoundationOver) {
    // 3,2,4 in the stack: -Y then +Y is one redirection (D = 1), which the task plan turns
    // into one reorientation of the fixture.
    const Product product = stack();
    const Problem pb = compile_problem(product);
    const Metrics m = evaluate(pb, seq({1, 3, 2, 4}), true);
    EXPECT_EQ(m.direction_changes, 1);
    EXPECT_TRUE(m.steps[3].direction_change);
}

TEST(SubassemblyIdentification, InterlockedAxialPartsGroupAndTheFoundationIsChosen) {
    // 1 shell; 2 cover and 3 seal interlocked (a23 = a32 = 1), the pair below the shell;
    // 4 a gear locked by the shell; 5 a sleeve locked by the gear and the shell together.
    Product product = shell_product({"Shell", "Cover", "Seal", "Gear", "Sleeve"},
                                    {"00010", "10100", "11000", "10001", "10010"}, "[0, 0, 0, 1, 1]", "", 0);
    // a14 = a41 = 1 locks 4; 5 has a51 = 1 but a15 = 0: it is locked only through a45 = 1, once 4
    // is radial (the fixed point of step 2).
    const SubassemblyIdentification found = identify_subassemblies(product);
    EXPECT_EQ(found.foundation, 1);  // interferes with the most parts
    EXPECT_EQ(found.foundation_rule, "the part interfering with the most parts");
    ASSERT_EQ(found.subassemblies.size(), 2u);
    EXPECT_EQ(found.subassemblies[0].parts, (std::vector<int>{2, 3}));
    EXPECT_EQ(found.subassemblies[0].kind, SubassemblyKind::Axial);
    EXPECT_EQ(found.subassemblies[1].parts, (std::vector<int>{4, 5}));
    EXPECT_EQ(found.subassemblies[1].kind, SubassemblyKind::Radial);
    product.parts[2].base = true;
    EXPECT_EQ(identify_subassemblies(product).foundation, 3);
}

TEST(ShellValidation, BadShellSectionsAreNamed) {
    auto error_of = [](const std::string& text) {
        try {
            parse_product(text, "bad.json");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string parts = R"("parts": [{"id": 1, "name": "Shell"}, {"id": 2, "name": "Gear"}])";
    EXPECT_NE(error_of(R"({)" + parts + R"(, "shell": {"foundation": 1, "component_codes": [0, 1],
        "relation_matrix": [["0-2 0", "0-3 0"], ["0 1 1", "0 2 0"]]}})")
                  .find("bad.json: shell.relation_matrix[0][1]: '0-3 0' is not a cell"),
              std::string::npos);
    EXPECT_NE(error_of(R"({)" + parts + R"(, "shell": {"foundation": 1, "component_codes": [0],
        "interference_y": [[0, 1], [1, 0]]}})")
                  .find("shell.component_codes: has 1 entries; the product has 2 parts"),
              std::string::npos);
    EXPECT_NE(error_of(R"({)" + parts + R"(, "shell": {"foundation": 1, "component_codes": [0, 1]}})")
                  .find("give exactly one of 'relation_matrix'"),
              std::string::npos);
    EXPECT_NE(error_of(R"({)" + parts + R"(, "shell": {"foundation": 3, "component_codes": [0, 1],
        "interference_y": [[0, 1], [1, 0]]}})")
                  .find("shell.foundation: part id 3 does not exist"),
              std::string::npos);
    EXPECT_NE(error_of(R"({)" + parts + R"(, "shell": {"foundation": 1, "component_codes": [0, 1],
        "interference_y": [[0, 1], [1, 0]]}, "subassemblies": [{"name": "S", "parts": [2]}]})")
                  .find("subassemblies[0].kind: a shell product's subassemblies must say"),
              std::string::npos);
    EXPECT_NE(error_of(R"({)" + parts + R"(, "shell": {"foundation": 1, "component_codes": [0, 1],
        "interference_y": [[0, 1], [1, 0]]}, "subassemblies": [{"name": "S", "parts": [1, 2], "kind": "radial"}]})")
                  .find("part 1 is the foundation and cannot be in a subassembly"),
              std::string::npos);
    EXPECT_NE(error_of(R"({)" + parts + R"(, "shell": {"foundation": 1, "component_codes": [0, 1],
        "interference_y": [[0, 1], [1, 0]]}, "subassemblies": [{"name": "S", "parts": [2], "kind": "round"}]})")
                  .find("'round' is not a subassembly kind"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"parts": [{"id": 1}, {"id": 2}, {"id": 3}], "shell": {"foundation": 1, "component_codes": [0, 1, 1],
        "interference_y": [[0, 1, 0], [1, 0, 0], [0, 0, 0]]}, "subassemblies": [{"name": "S", "parts": [2], "kind": "radial"}]})")
                  .find("part 3 is in no subassembly"),
              std::string::npos);
    EXPECT_NE(error_of(R"({)" + parts + R"(, "shell": {"component_codes": [0, 1],
        "interference_y": [[0, 1], [1, 0]]}, "subassemblies": [{"name": "S", "parts": [2], "kind": "radial"}]})")
                  .find("shell.foundation: required when the subassemblies are given"),
              std::string::npos);
    EXPECT_NE(error_of(R"({)" + parts + R"(, "precedence": [[0, 0], [0, 0]], "interference": {"+y": [[0, 0], [0, 0]]},
        "shell": {"foundation": 1, "component_codes": [0, 1], "interference_y": [[0, 1], [1, 0]]}})")
                  .find("per-direction matrices cannot be combined"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"parts": [{"id": 1, "name": "Shell"}, {"id": 2, "name": "Gear", "directions": ["+x"]}],
        "shell": {"foundation": 1, "component_codes": [0, 1], "interference_y": [[0, 1], [1, 0]]}})")
                  .find("parts[1].directions[0]: a shell product goes in along Y only"),
              std::string::npos);
    EXPECT_NE(error_of(R"({)" + parts + R"(, "shell": {"foundation": 1, "component_codes": [0, 1],
        "interference_y": [[0, 1], [1, 0]], "radial_direction": "+y"}})")
                  .find("bad.json: shell.radial_direction: '+y' is not +x or -x"),
              std::string::npos);
}

TEST(ShellModel, TheRadialDirectionIsReadAndWrittenBack) {
    const std::string text = R"({"parts": [{"id": 1, "name": "Shell"}, {"id": 2, "name": "Gear"}],
        "shell": {"foundation": 1, "component_codes": [0, 1], "interference_y": [[0, 1], [1, 0]], "radial_direction": "X-"}})";
    const Product product = parse_product(text, "t.json");
    EXPECT_EQ(product.shell->radial_direction, Direction::MinusX);
    EXPECT_EQ(product_to_json(product)["shell"]["radial_direction"], "-x");
    // Not given: +x, and not written, so that existing files read back unchanged.
    const Product plain = parse_product(R"({"parts": [{"id": 1}, {"id": 2}],
        "shell": {"foundation": 1, "component_codes": [0, 1], "interference_y": [[0, 1], [1, 0]]}})", "t.json");
    EXPECT_EQ(plain.shell->radial_direction, Direction::PlusX);
    EXPECT_FALSE(product_to_json(plain)["shell"].contains("radial_direction"));
}

}  // namespace
}  // namespace asmplan
