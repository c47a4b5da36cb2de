// The planning API: the whole plan equals its stages run one by one, its failures are the
// right outcomes, and a Problem stays valid on its own.
#include "planning/planner.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "io/product_json.hpp"
#include "util/errors.hpp"
#include "planning/report.hpp"
#include "planning/sources.hpp"
#include "solvers/registry.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

TEST(Planner, ThePlanIsItsStagesRunOneByOne) {
    const Product product = read_product_file(testing::product_path("punching_machine"));
    PlanRequest request;
    request.catalogue = find_catalogue({}, "");
    request.solve.objective = "lakshman";
    request.program.workcell = require_workcell(product, "");
    request.program.date = "2026/01/01 00:00";
    const PlanResult plan = asmplan::plan(product, request);
    ASSERT_TRUE(plan.selection.has_value());

    // The same by hand, stage by stage.
    const ToolSelection chosen = select_tools(product, *request.catalogue, request.tools);
    const Problem pb = compile_problem(chosen.product);
    const Objective objective = make_objective("lakshman", pb);
    const SolveResult r = run_solver("exact", pb, objective, StopCondition{}, SolverOptions{});
    const Execution e = execute_sequence(pb, r.best, request.program);

    EXPECT_EQ(plan.solve.result.best, r.best);
    EXPECT_EQ(plan.solve.result.status, Status::Optimal);
    // docs/design.md: the punching machine's optimum is 3 direction and 6 tool changes.
    EXPECT_EQ(plan.solve.result.metrics.direction_changes, 3);
    EXPECT_EQ(plan.solve.result.metrics.tool_changes, 6);
    ASSERT_EQ(plan.execution.files.size(), e.files.size());
    for (std::size_t k = 0; k < e.files.size(); ++k) {
        EXPECT_EQ(plan.execution.files[k].name, e.files[k].name);
        EXPECT_EQ(plan.execution.files[k].content, e.files[k].content);
    }
    EXPECT_DOUBLE_EQ(plan.execution.cycle.total, e.cycle.total);
    EXPECT_EQ(plan.execution.tasks.tasks.size(), e.tasks.tasks.size());

    // The report of the plan shows the plan's cycle time, not one computed again differently.
    const std::string html = report_html(plan);
    EXPECT_NE(html.find(fmt::format("Cycle time: {:.2f} s", plan.execution.cycle.total)), std::string::npos);
}

TEST(Planner, OutcomesAreStatusesAndMisuseIsAnError) {
    const Product product = read_product_file(testing::product_path("motor_drive"));
    PlanRequest request;
    request.program.workcell = require_workcell(product, "");
    SolveRequest unknown;
    unknown.algorithm = "nope";
    const CheckedProduct checked = check_product(product);
    EXPECT_THROW(asmplan::solve(checked.problem, unknown), UsageError);
    // The motor drive has no part attributes: the rules fit no resource, which is NoPlan.
    request.catalogue = find_catalogue({}, "");
    EXPECT_THROW(asmplan::plan(product, request), NoPlan);
    request.tools.allow_unassigned = true;
    EXPECT_NO_THROW(asmplan::plan(product, request));
    EXPECT_EQ(resolve_objective_spec("auto", checked.problem), "lakshman");
}

TEST(Planner, AProblemOutlivesTheProductItCameFrom) {
    Problem pb;
    {
        Product product = read_product_file(testing::product_path("motor_drive"));
        pb = compile_problem(product);
        product.parts.clear();
        product.name = "changed";
    }
    EXPECT_EQ(pb.product->name, "motor_drive");
    EXPECT_EQ(pb.product->parts.size(), 12u);
    const Problem copy = pb;
    EXPECT_EQ(copy.product.get(), pb.product.get());
    const SolveResult r = run_solver("exact", copy, make_objective("lakshman", copy), StopCondition{}, SolverOptions{});
    EXPECT_EQ(r.metrics.direction_changes + r.metrics.tool_changes, 12);
}

TEST(Planner, ASourceIsOneFileOrOneDatabaseEntry) {
    EXPECT_THROW(read_product({"a.json", "b.db", "x"}), UsageError);
    EXPECT_THROW(read_product({"", "b.db", ""}), UsageError);
    EXPECT_THROW(read_product({}), UsageError);
    const Product product = read_product_file(testing::product_path("motor_drive"));
    Product unknown = product;
    unknown.name = "no_such_cell";
    EXPECT_FALSE(find_workcell(unknown, "").has_value());
    EXPECT_THROW(require_workcell(unknown, ""), UsageError);
}

}  // namespace
}  // namespace asmplan
