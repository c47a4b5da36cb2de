// SPDX-License-Identifier: Apache-2.0
// Issue 29, item 4: the stability term of a CAD product from its contacts and gravity. A tower
// written with OpenCASCADE: a plate, block A on it, block B on A, block C on the plate against
// A's side (lower than A, so it does not touch B). On Mishra and Deb 2017's scale a part put in
// right after the part that holds it up scores 2, after one it only touches 1, else 0; each
// sequence's stability index is counted by hand below.
#include <gtest/gtest.h>

#include "cad/cad_import.hpp"
#include "constraints/problem.hpp"
#include "objective/metrics.hpp"
#include "../support/cli_run.hpp"
#include "../support/step_builder.hpp"

namespace asmplan {
namespace {

TEST(SupportStability, ATowerOfBlocksScoresAsCountedByHand) {
    testing::ScratchDir dir;
    const std::string path = dir.path("tower.step");
    ASSERT_TRUE(testing::write_step_assembly(path, "tower",
                                             {{"plate", testing::box(0, 0, 0, 100, 100, 10)},
                                              {"A", testing::box(10, 10, 10, 30, 30, 30)},
                                              {"B", testing::box(10, 10, 30, 30, 30, 50)},
                                              {"C", testing::box(30, 10, 10, 50, 30, 25)}}));
    const CadImport c = import_cad(path);
    ASSERT_EQ(c.product.size(), 4);
    const IntMatrix& s = c.product.stability;
    // Held up: A and C by the plate, B by A.
    EXPECT_EQ(s[0][1], 2);
    EXPECT_EQ(s[0][3], 2);
    EXPECT_EQ(s[1][2], 2);
    // Touching, not held up: C against A's side, either way; A under B, plate under A.
    EXPECT_EQ(s[1][3], 1);
    EXPECT_EQ(s[3][1], 1);
    EXPECT_EQ(s[2][1], 1);
    EXPECT_EQ(s[1][0], 1);
    // Apart: B and C, B and the plate.
    EXPECT_EQ(s[2][3], 0);
    EXPECT_EQ(s[0][2], 0);
    const Problem pb = compile_problem(c.product);
    // plate, A, B, C: 2 + 2 + 0; plate, A, C, B: 2 + 1 + 0; plate, C, A, B: 2 + 1 + 2.
    EXPECT_EQ(evaluate(pb, {0, 1, 2, 3}).stability_index, 4);
    EXPECT_EQ(evaluate(pb, {0, 1, 3, 2}).stability_index, 3);
    EXPECT_EQ(evaluate(pb, {0, 3, 1, 2}).stability_index, 5);
}

}  // namespace
}  // namespace asmplan
