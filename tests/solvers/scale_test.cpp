// SPDX-License-Identifier: Apache-2.0
// Products of thousands of parts: they load, validate, evaluate and run with every heuristic,
// which returns a feasible sequence; the exact DP says its limit instead of failing. (How well
// the time limits are kept is measured in bench/scale.py, not asserted here: a sanitizer build
// runs ten times slower.)
#include <gtest/gtest.h>

#include <chrono>

#include "constraints/feasibility.hpp"
#include "constraints/frontier.hpp"
#include "io/product_json.hpp"
#include "util/errors.hpp"
#include "model/validation.hpp"
#include "solvers/exact.hpp"
#include "solvers/registry.hpp"
#include "../support/random_product.hpp"

namespace asmplan {
namespace {

Product large_product(int n, bool interference) {
    testing::RandomProductOptions o;
    o.parts = n;
    o.precedence_density = 3.0 / n;
    o.stability_density = 4.0 / n;
    o.interference = interference;
    o.interference_density = 2.0 / n;
    o.keep_feasible = true;
    return testing::random_product(11, o);
}

TEST(Scale, TwoThousandPartsRunWithEveryHeuristic) {
    const Product product = large_product(2000, true);
    EXPECT_TRUE(validate(product).ok());
    const Problem pb = compile_problem(product);
    ASSERT_EQ(pb.n, 2000);
    ASSERT_TRUE(find_witness(pb).has_value());
    const Objective objective = make_objective("lakshman", pb);
    for (const auto& info : solver_registry()) {
        if (info.id == "exact") continue;
        StopCondition stop;
        stop.max_seconds = 0.3;
        SolverOptions options;
        options.seed = 3;
        const SolveResult r = run_solver(info.id, pb, objective, stop, options);
        SCOPED_TRACE(info.id + ": " + std::string(to_string(r.status)) + " " + r.message);
        ASSERT_EQ(r.best.size(), 2000u);
        EXPECT_TRUE(is_feasible(pb, r.best));
        EXPECT_TRUE(r.metrics.feasible);
        EXPECT_GT(r.evaluations, 0u);
    }
}

TEST(Scale, TheExactSolverSaysItsLimit) {
    const Problem pb = compile_problem(large_product(65, false));
    try {
        run_solver("exact", pb, make_objective("lakshman", pb), StopCondition{}, SolverOptions{});
        FAIL() << "the exact solver accepted 65 parts";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("at most 64 parts"), std::string::npos) << e.what();
    }
}

TEST(Scale, LargeProductsRoundTripThroughSparseMatrices) {
    Product product = large_product(300, true);
    product.name = "large";
    const nlohmann::json doc = product_to_json(product);
    ASSERT_TRUE(doc["precedence"].is_object());
    ASSERT_TRUE(doc["interference"]["+x"].is_object());
    std::size_t ones = 0;
    for (const auto& row : product.precedence)
        for (int v : row) ones += v != 0;
    EXPECT_EQ(doc["precedence"]["entries"].size(), ones);
    const Product back = parse_product(doc.dump(), "large.json");
    EXPECT_EQ(back.precedence, product.precedence);
    EXPECT_EQ(back.stability, product.stability);
    EXPECT_EQ(back.interference, product.interference);
    // Small products keep their rows.
    EXPECT_TRUE(product_to_json(large_product(20, false))["precedence"].is_array());
}

// A travel-cost matrix between every pair is written as rows, one number per cell: as entries
// it would spell three numbers per cell. The sparse matrices of the same product stay entries.
TEST(Scale, DenseMatricesOfLargeProductsStayRows) {
    Product product = large_product(200, false);
    product.name = "travel";
    std::vector<std::vector<double>> travel(200, std::vector<double>(200, 0.0));
    for (std::size_t i = 0; i < 200; ++i)
        for (std::size_t j = 0; j < 200; ++j)
            if (i != j) travel[i][j] = static_cast<double>(1 + (i * 7 + j * 13) % 9);
    product.transition_cost = travel;
    const nlohmann::json doc = product_to_json(product);
    ASSERT_TRUE(doc["transition_cost"].is_array());
    EXPECT_EQ(doc["transition_cost"].size(), 200u);
    EXPECT_TRUE(doc["precedence"].is_object());
    const Product back = parse_product(doc.dump(), "travel.json");
    EXPECT_EQ(*back.transition_cost, travel);
    EXPECT_EQ(back.precedence, product.precedence);
    // A third of the cells non-zero is where rows become the smaller form.
    std::vector<std::vector<double>> third(200, std::vector<double>(200, 0.0));
    int set = 0;
    for (std::size_t i = 0; i < 200 && set < 200 * 200 / 3 - 1; ++i)
        for (std::size_t j = 0; j < 200 && set < 200 * 200 / 3 - 1; ++j, ++set) third[i][j] = 1;
    product.transition_cost = third;
    EXPECT_TRUE(product_to_json(product)["transition_cost"].is_object());
    third[199][199] = 1;
    third[199][198] = 1;
    product.transition_cost = third;
    EXPECT_TRUE(product_to_json(product)["transition_cost"].is_array());
}

TEST(Scale, SparseMatrixErrorsNameTheCell) {
    auto error_of = [](const std::string& precedence) {
        const std::string text = R"({"parts": [{"id": 1}, {"id": 2}], "precedence": )" + precedence + "}";
        try {
            parse_product(text, "p.json");
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(error_of(R"({"entries": [[2, 3, 1]]})").find("precedence.entries[0][1]: column id 3 is not a part id (1..2)"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"entries": [[2, 1, 1], [2, 1, 1]]})").find("precedence.entries[1]: cell (2, 1) is given twice"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"entries": [[2, 1]]})").find("precedence.entries[0]: expected [row id, column id, value]"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"cells": []})").find("precedence"), std::string::npos);
    EXPECT_EQ(error_of(R"({"entries": [[2, 1, 1]]})"), "accepted");
}

}  // namespace
}  // namespace asmplan
