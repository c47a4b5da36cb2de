// SPDX-License-Identifier: Apache-2.0
// The rocker arm of Song et al. 2014 (Figure 3, Figure 4, Table 2) against the paper and against an
// independent exhaustive computation of its figures.
//
// The reference counts below come from a separate dynamic programme written for this check
// (tests/support/rocker_arm_check.py, a Python transcription of equation 2 that shares no code
// with asmplan), run on the same resolved Figure 4.
#include <gtest/gtest.h>

#include <set>

#include "constraints/relation_matrix.hpp"
#include "constraints/shell.hpp"
#include "constraints/subassembly_identification.hpp"
#include "io/product_json.hpp"
#include "objective/objective.hpp"
#include "solvers/registry.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

const std::vector<int> table_2{20, 15, 10, 9, 8, 14, 11, 12, 6, 5, 13, 7, 4, 2, 1, 3, 19, 17, 16, 18};

Product rocker_arm() { return read_product_file(testing::product_path("rocker_arm")); }

SolveResult exact(const Problem& pb, const std::string& objective) {
    return run_solver("exact", pb, make_objective(objective, pb), StopCondition{}, SolverOptions{});
}

TEST(RockerArm, IdentifiedSubassembliesAgainstThePapersList) {
    const Product product = rocker_arm();
    const SubassemblyIdentification found = identify_subassemblies(product);
    EXPECT_EQ(found.foundation, 20);
    std::set<std::pair<SubassemblyKind, std::vector<int>>> groups;
    for (const auto& s : found.subassemblies) groups.insert({s.kind, s.parts});
    const auto A = SubassemblyKind::Axial, R = SubassemblyKind::Radial;
    // The paper: S_a1(1,3), S_a2(2,4), S_a3(16,18), S_a4(5,6,13), S_a6(17), S_a7(19), S_a8(7),
    // S_r1(8,9,10,11,12,14), S_r2(15). S_a2 is split: a(2,4) = 1 but a(4,2) = 0, so the bearing
    // and the gear shaft are not interlocked along the axis (recorded in the data file).
    const std::set<std::pair<SubassemblyKind, std::vector<int>>> expected{
        {A, {1, 3}}, {A, {2}}, {A, {4}}, {A, {16, 18}}, {A, {5, 6, 13}}, {A, {17}}, {A, {19}}, {A, {7}},
        {R, {8, 9, 10, 11, 12, 14}}, {R, {15}}};
    EXPECT_EQ(groups, expected);
    EXPECT_NE(product.provenance["subassemblies"].get<std::string>().find("splits into (2) and (4)"), std::string::npos);
}

TEST(RockerArm, ThePapersListIsWhatPlanningUses) {
    const Product product = rocker_arm();
    const Problem pb = compile_problem(product);
    EXPECT_FALSE(pb.subassemblies_identified);
    EXPECT_EQ(pb.subassemblies.size(), 9u);
    EXPECT_EQ(pb.base, 19);
    for (int radial : {8, 9, 10, 11, 12, 14, 15}) EXPECT_EQ(pb.shell_role[static_cast<std::size_t>(radial - 1)], ShellRole::Radial);
    EXPECT_EQ(pb.shell_role[6], ShellRole::Axial);  // S_a8(7), although Figure 4 gives it radial l values
}

TEST(RockerArm, TableTwoUnderTheMatrixAsPrinted) {
    const Product product = rocker_arm();
    const Problem pb = compile_problem(product);
    const Metrics m = evaluate(pb, sequence_from_ids(pb, table_2), true);
    // Table 2's directions, with its "Y_a" read as ±YRa (the only reading that gives D = 1).
    const std::vector<std::string> paper{"Basic", "±YRa", "±YRa", "±YRa", "±YRa", "±YRa", "±YRa", "±YRa",
                                         "-Y",    "-Y",   "-Y",   "-Y",   "-Y",   "-Y",   "-Y",   "-Y",
                                         "+Y",    "+Y"};
    for (std::size_t k = 0; k < paper.size(); ++k) {
        EXPECT_TRUE(m.steps[k].feasible) << "step " << k + 1;
        EXPECT_EQ(shell_direction_notation(pb, m.steps[k].part - 1, m.steps[k].free_directions, k == 0), paper[k])
            << "step " << k + 1 << ", part " << m.steps[k].part;
    }
    // Step 19: part 16 after 19 and 17. +a_y = a(1,16) + a(3,16) + a(15,16) = 3 and
    // -a_y = a(16,17) = 1: both positive, so equation 2 forbids it (rows 16, 17 and 19 of
    // Figure 4 are identical; see the data file's gaps).
    EXPECT_FALSE(m.steps[18].feasible);
    PartSet before = pb.empty_set();
    for (std::size_t k = 0; k < 18; ++k) before.insert(table_2[k] - 1);
    EXPECT_EQ(explain_blocked(pb, 15, before), "+Y closed by 17; -Y closed by 1, 3, 15");
    EXPECT_TRUE(m.steps[19].feasible);
    EXPECT_EQ(m.feasible_prefix, 18);
    // The paper's counts hold for the sequence itself: 1 redirection, 0 separations.
    EXPECT_EQ(m.direction_changes, 1);
    EXPECT_EQ(m.separations, 0);
}

TEST(RockerArm, ExactOptimumAgreesWithTheIndependentComputation) {
    const Product product = rocker_arm();
    const Problem pb = compile_problem(product);
    const SolveResult both = exact(pb, "song");
    ASSERT_EQ(both.status, Status::Optimal);
    EXPECT_EQ(both.metrics.direction_changes + both.metrics.separations, 2);
    EXPECT_DOUBLE_EQ(both.value, 3.0);
    EXPECT_EQ(both.exact->optimal_sequences.to_string(), "2073600");
    EXPECT_EQ(both.exact->feasible_sequences.to_string(), "3128732006400");
    EXPECT_EQ(exact(pb, "song:w1=1,w2=0").metrics.direction_changes, 1);
    EXPECT_EQ(exact(pb, "song:w1=0,w2=1").metrics.separations, 1);
}

TEST(RockerArm, RelationMatrixDiffersFromTheModelOnlyWherePart7AndRow15AreRecorded) {
    const Product product = rocker_arm();
    Product built_from_model = product;
    built_from_model.shell->relation_matrix.clear();
    const RelationMatrix built = compile_problem(built_from_model).relation;
    const RelationMatrix& given = product.shell->relation_matrix;
    ASSERT_EQ(given.size(), 20u);
    std::set<std::pair<int, int>> differ, expected;
    for (int i = 1; i <= 20; ++i)
        for (int j = 1; j <= 20; ++j) {
            if (!(given[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(j - 1)] ==
                  built[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(j - 1)]))
                differ.insert({i, j});
            // Figure 4 gives part 7 radial l values (the list says S_a8(7)), and row 15 axial l
            // values in columns 6-14 (the list says S_r2(15)).
            if (i == 7 || j == 7 || (i == 15 && j >= 6 && j <= 14)) expected.insert({i, j});
        }
    EXPECT_EQ(differ, expected);
}

TEST(RockerArm, FigureFourRowsWithALostCellAreRecorded) {
    const Product product = rocker_arm();
    const auto& garbled = product.provenance["garbled_rows"];
    // 17 of the 20 rows: all but 6, 15 and 20.
    EXPECT_EQ(garbled.size(), 17u);
    for (const char* complete : {"6", "15", "20"}) EXPECT_FALSE(garbled.contains(complete));
    for (const auto& [row, info] : garbled.items()) EXPECT_EQ(info["cells_printed"], 19) << row;
}

}  // namespace
}  // namespace asmplan
