// SPDX-License-Identifier: Apache-2.0
// Objective presets against the papers' reported values and their own formulas.
#include "objective/objective.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/product_json.hpp"
#include "util/errors.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

struct Fixture {
    Product product;
    Problem pb;
    explicit Fixture(const std::string& name) : product(read_product_file(testing::product_path(name))) {
        pb = compile_problem(product);
    }
    Metrics eval(const std::vector<int>& ids) const { return evaluate(pb, sequence_from_ids(pb, ids)); }
};

TEST(Objective, MishraDebReproducesSeeds000) {
    const Fixture f("fourteen_component");
    const Objective o = make_objective("mishra-deb", f.pb);
    EXPECT_EQ(o.sense, Sense::Maximize);
    const double cs = o.value(f.eval({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14}));
    EXPECT_NEAR(cs, 1.5269, 5e-5);  // paper: 1.5269
    // Independent: 0.25*9/13 + 0.25*6/13 + 0.1 + 0.4*9/26 + 1 = 1.526923...
    EXPECT_NEAR(cs, 0.25 * 9 / 13 + 0.25 * 6 / 13 + 0.1 + 0.4 * 9 / 26 + 1, 1e-12);
    const double ihs = o.value(f.eval({1, 4, 2, 3, 5, 6, 11, 12, 13, 14, 7, 8, 9, 10}));
    EXPECT_NEAR(ihs, 1.5077, 5e-5);  // paper: 1.5077
}

TEST(Objective, LakshmanIsThePapersCodeFitness) {
    const Fixture f("motor_drive");
    const Objective o = make_objective("lakshman", f.pb);
    EXPECT_NEAR(o.value(f.eval({1, 5, 3, 2, 11, 7, 8, 4, 9, 12, 6, 10})), 0.0005 * 12, 1e-12);
    EXPECT_NEAR(o.value(f.eval({12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1})), 0.01 * 41, 1e-12);
}

TEST(Objective, ShanFollowsItsFormulaNotThePapersTable) {
    // Shan et al. 2006: N = 12 with one change of each kind gives 1.5 * (24 + 3) = 40.5 by eq. 1,
    // not the 37.823 of Table 2 (DESIGN.md).
    Metrics m;
    m.n = 12;
    m.tool_changes = m.direction_changes = m.operation_changes = 1;
    m.feasible_prefix = 12;
    m.feasible = true;
    Product p;
    for (int i = 1; i <= 12; ++i) {
        Part part;
        part.id = i;
        p.parts.push_back(part);
    }
    p.precedence.assign(12, std::vector<int>(12, 0));
    p.stability = p.precedence;
    const Problem pb = compile_problem(p);
    EXPECT_NEAR(make_objective("shan", pb).value(m), 40.5, 1e-12);
    m.feasible = false;
    m.feasible_prefix = 6;
    EXPECT_NEAR(make_objective("shan", pb).value(m), 27.0 / 2.0, 1e-12);  // (2.5-0.5)^-1 * 27
}

TEST(Objective, MuraliWeightsAndParameters) {
    const Fixture f("motor_drive");
    const Metrics m = f.eval({1, 5, 3, 2, 11, 7, 8, 4, 9, 12, 6, 10});
    EXPECT_NEAR(make_objective("murali", f.pb).value(m), 6.0, 1e-12);
    EXPECT_NEAR(make_objective("murali:w=1", f.pb).value(m), 4.0, 1e-12);
    EXPECT_NEAR(make_objective("weighted:direction=2,tool=0.5", f.pb).value(m), 12.0, 1e-12);
}

TEST(Objective, LexicographicOrdersKeysStrictly) {
    const Fixture f("fourteen_component");
    const Objective o = make_objective("lexicographic:order=tool_changes>direction_changes", f.pb);
    Metrics a, b;
    a.tool_changes = 6;
    a.direction_changes = 13;
    b.tool_changes = 7;
    b.direction_changes = 0;
    EXPECT_LT(o.cost(a), o.cost(b));
    b.tool_changes = 6;
    EXPECT_LT(o.cost(b), o.cost(a));
}

TEST(Objective, BadSpecsNameTheProblem) {
    const Fixture f("motor_drive");
    try {
        make_objective("nosuch", f.pb);
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown objective 'nosuch'"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("mishra-deb"), std::string::npos);
    }
    try {
        make_objective("murali:x=1", f.pb);
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("no parameter 'x'"), std::string::npos);
    }
    EXPECT_THROW(make_objective("murali:w=abc", f.pb), UsageError);
    EXPECT_THROW(make_objective("murali:w=2", f.pb), UsageError);
    EXPECT_THROW(make_objective("lexicographic:order=speed", f.pb), UsageError);
}

}  // namespace
}  // namespace asmplan
