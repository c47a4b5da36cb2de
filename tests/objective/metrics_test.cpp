// SPDX-License-Identifier: Apache-2.0
// Metrics against the papers' reported counts and hand-made products.
#include "objective/metrics.hpp"

#include <gtest/gtest.h>

#include "io/product_json.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

Metrics eval_ids(const Problem& pb, const std::vector<int>& ids) { return evaluate(pb, sequence_from_ids(pb, ids), true); }

TEST(Metrics, MotorDriveGaSequenceOfSeeds003) {
    const Product product = read_product_file(testing::product_path("motor_drive"));
    const Problem pb = compile_problem(product);
    const Metrics m = eval_ids(pb, {1, 5, 3, 2, 11, 7, 8, 4, 9, 12, 6, 10});
    EXPECT_TRUE(m.feasible);
    EXPECT_EQ(m.direction_changes, 4);
    EXPECT_EQ(m.tool_changes, 8);
}

TEST(Metrics, PunchingMachineGaSequenceOfSeeds003) {
    const Product product = read_product_file(testing::product_path("punching_machine"));
    const Problem pb = compile_problem(product);
    const Metrics m = eval_ids(pb, {1, 3, 4, 10, 9, 6, 7, 8, 5, 16, 15, 2, 13, 14, 12, 11});
    EXPECT_TRUE(m.feasible);
    EXPECT_EQ(m.violations, 0);
    EXPECT_EQ(m.direction_changes, 3);
    EXPECT_EQ(m.tool_changes, 6);
}

TEST(Metrics, FourteenComponentSequencesOfSeeds000) {
    const Product product = read_product_file(testing::product_path("fourteen_component"));
    const Problem pb = compile_problem(product);
    const Metrics cs = eval_ids(pb, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14});
    EXPECT_EQ(cs.tool_changes, 7);
    EXPECT_EQ(cs.stability_index, 9);
    EXPECT_EQ(cs.base_first, 1);
    EXPECT_EQ(cs.violations, 0);
    EXPECT_EQ(cs.direction_changes, 4);  // the reconstruction's purpose: the paper's count
    const Metrics ihs = eval_ids(pb, {1, 4, 2, 3, 5, 6, 11, 12, 13, 14, 7, 8, 9, 10});
    EXPECT_EQ(ihs.tool_changes, 7);
    EXPECT_EQ(ihs.stability_index, 9);
    EXPECT_EQ(ihs.direction_changes, 5);
    EXPECT_TRUE(ihs.feasible);
}

TEST(Metrics, ViolationsCountMissingPredecessorsLikeCheckPrecedenceSwaps) {
    const Product product = read_product_file(testing::product_path("motor_drive"));
    const Problem pb = compile_problem(product);
    // Reversed order: when part k is placed, the parts placed are those numbered above k, so it
    // misses its predecessors numbered below k. From Table 1 per row: 0,1,1,3,1,5,2,2,7,9,1,9.
    const Metrics m = eval_ids(pb, {12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1});
    EXPECT_EQ(m.violations, 0 + 1 + 1 + 3 + 1 + 5 + 2 + 2 + 7 + 9 + 1 + 9);
    EXPECT_EQ(m.feasible_prefix, 0);
    EXPECT_FALSE(m.feasible);
    EXPECT_EQ(m.base_first, 0);
}

Product three_parts() {
    Product p;
    p.source = "hand";
    for (int i = 1; i <= 3; ++i) {
        Part part;
        part.id = i;
        p.parts.push_back(part);
    }
    p.precedence.assign(3, std::vector<int>(3, 0));
    p.stability.assign(3, std::vector<int>(3, 0));
    return p;
}

TEST(Metrics, SeveralCandidatesAreChosenToAvoidChanges) {
    Product p = three_parts();
    p.parts[0].directions = {Direction::MinusZ};
    p.parts[1].directions = {Direction::PlusX, Direction::MinusZ};
    p.parts[2].directions = {Direction::PlusX};
    p.parts[0].tools = {"A"};
    p.parts[1].tools = {"B", "A"};
    p.parts[2].tools = {"B"};
    const Problem pb = compile_problem(p);
    // 1 (-z, A), 2 (-z or +x; A or B), 3 (+x, B): exactly one change of each, whatever part 2 takes.
    const Metrics m = eval_ids(pb, {1, 2, 3});
    EXPECT_EQ(m.direction_changes, 1);
    EXPECT_EQ(m.tool_changes, 1);
    // 2 between two +x parts takes +x: order 3,2,1 -> +x,+x,-z.
    const Metrics r = eval_ids(pb, {3, 2, 1});
    EXPECT_EQ(r.steps[1].direction, Direction::PlusX);
    EXPECT_EQ(r.steps[1].tool, r.steps[0].tool);
    EXPECT_EQ(r.direction_changes, 1);
    EXPECT_EQ(r.tool_changes, 1);
    // Part 2 alone between 1 and 1-like parts takes the shared choice.
    p.parts[2].directions = {Direction::MinusZ};
    p.parts[2].tools = {"A"};
    const Problem pb2 = compile_problem(p);
    const Metrics same = eval_ids(pb2, {1, 2, 3});
    EXPECT_EQ(same.direction_changes, 0);
    EXPECT_EQ(same.tool_changes, 0);
    EXPECT_EQ(same.steps[1].direction, Direction::MinusZ);
}

TEST(Metrics, InterferenceDecidesFeasibleDirections) {
    Product p = three_parts();
    // Part 3 can go in along +z unless part 1 is there, and along -x unless part 2 is there.
    p.parts[2].directions = {Direction::PlusZ, Direction::MinusX};
    p.interference[Direction::PlusZ] = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
    p.interference[Direction::MinusX] = {{0, 0, 0}, {0, 0, 0}, {0, 1, 0}};
    const Problem pb = compile_problem(p);
    const Metrics after_1 = eval_ids(pb, {1, 3, 2});
    EXPECT_TRUE(after_1.feasible);
    EXPECT_EQ(after_1.steps[1].direction, Direction::MinusX);
    const Metrics blocked = eval_ids(pb, {1, 2, 3});
    EXPECT_FALSE(blocked.feasible);
    EXPECT_EQ(blocked.feasible_prefix, 2);
    EXPECT_EQ(blocked.violations, 1);
}

TEST(Metrics, SequenceMustBeAPermutation) {
    const Product p = three_parts();
    const Problem pb = compile_problem(p);
    EXPECT_THROW(sequence_from_ids(pb, {1, 2}), std::exception);
    EXPECT_THROW(sequence_from_ids(pb, {1, 1, 2}), std::exception);
    EXPECT_THROW(sequence_from_ids(pb, {1, 2, 4}), std::exception);
}

}  // namespace
}  // namespace asmplan
