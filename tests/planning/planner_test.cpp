// SPDX-License-Identifier: Apache-2.0
// The planning API: the whole plan equals its stages run one by one, its failures are the
// right outcomes, and a Problem stays valid on its own.
#include "planning/planner.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "io/product_json.hpp"
#include "util/errors.hpp"
#include "planning/pareto.hpp"
#include "planning/report.hpp"
#include "planning/sources.hpp"
#include "solvers/registry.hpp"
#include "../support/cli_run.hpp"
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
    const std::string html = report_html(plan, {"punching_machine", "planner_test"});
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
    // The motor drive has no part attributes: no rule can choose, so every part keeps the tools
    // the paper gives.
    request.catalogue = find_catalogue({}, "");
    const PlanResult kept = asmplan::plan(product, request);
    ASSERT_TRUE(kept.selection.has_value());
    for (const Part& part : kept.product.parts) EXPECT_EQ(part.tools, product.part(part.id).tools) << part.id;
    EXPECT_NE(kept.selection->undescribed_note().find("12 of 12 parts carry no attributes"), std::string::npos);
    // A part described so that nothing can hold it (a 500 kg sphere) is NoPlan.
    Product heavy = product;
    heavy.parts[0].attributes.shape = "spherical";
    heavy.parts[0].attributes.mass = 500;
    heavy.parts[0].attributes.diameter = 900;
    EXPECT_THROW(asmplan::plan(heavy, request), NoPlan);
    request.tools.allow_unassigned = true;
    EXPECT_NO_THROW(asmplan::plan(heavy, request));
    EXPECT_EQ(resolve_objective_spec("auto", checked.problem), "lakshman");
}

// Three parts with one tool change whatever the order; the greedy tool choice of a sequence
// takes tool Z in three of the six orders, and the cell cannot reach Z's changer slot.
TEST(Planner, ThePlanTakesTheNextRankedSequenceWhenTheCellCannotCarryOneOut) {
    const testing::ScratchDir dir;
    nlohmann::json product = {{"format", "asmplan-product"},
                              {"version", 1},
                              {"name", "three_tools"},
                              {"precedence", {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}},
                              {"parts", nlohmann::json::array()}};
    const std::vector<std::vector<std::string>> tools{{"B"}, {"C", "Z"}, {"B", "Z"}};
    for (int k = 0; k < 3; ++k)
        product["parts"].push_back({{"id", k + 1},
                                    {"name", fmt::format("part {}", k + 1)},
                                    {"tools", tools[static_cast<std::size_t>(k)]},
                                    {"directions", {"-z"}},
                                    {"operation", "insert"}});
    const Product three = read_product_file(dir.write("three_tools.json", product.dump()));
    nlohmann::json cell =
        nlohmann::json::parse(testing::file_text(std::string(ASMPLAN_DATA_DIR) + "/workcells/motor_drive.json"));
    auto& slots = cell["tool_changer"]["slots"];
    const nlohmann::json reachable = slots["A"], beside = slots["B"];
    nlohmann::json unreachable = slots["A"];
    unreachable[0] = 3000.0;
    slots = {{"B", reachable}, {"C", beside}, {"Z", unreachable}};
    cell["rack"] = {{"*", cell["rack"]["1"]}};
    PlanRequest request;
    request.program.workcell = require_workcell(three, dir.write("cell.json", cell.dump()));
    request.program.date = "2026/01/01 00:00";
    request.solve.algorithm = "random";
    request.solve.objective = "weighted:direction=0,tool=1";
    request.solve.options.best_count = 6;
    request.solve.stop.max_evaluations = 2000;
    const Problem pb = compile_problem(three);
    const auto uses_z = [&](const std::vector<int>& sequence) {
        const Metrics m = evaluate(pb, sequence, true);
        for (const StepChoice& s : m.steps)
            if (pb.tool_names[static_cast<std::size_t>(s.tool)] == "Z") return true;
        return false;
    };
    int fell_back = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        request.solve.options.seed = seed;
        const PlanResult plan = asmplan::plan(three, request);
        const auto& ranked = plan.solve.result.ranked;
        ASSERT_EQ(ranked.size(), 6u);  // every order, each once
        // The plan is the first ranked sequence that does not need Z; the ones before it are
        // rejected, each naming the slot the arm cannot reach.
        std::size_t first = 0;
        while (uses_z(ranked[first].sequence)) ++first;
        EXPECT_EQ(plan.solve.result.best, ranked[first].sequence);
        ASSERT_EQ(plan.rejected.size(), first);
        for (std::size_t k = 0; k < first; ++k) {
            EXPECT_EQ(plan.rejected[k].rank, static_cast<int>(k + 1));
            EXPECT_NE(plan.rejected[k].reason.find("changer:Z"), std::string::npos) << plan.rejected[k].reason;
        }
        EXPECT_FALSE(plan.execution.files.empty());
        if (first > 0) ++fell_back;
    }
    EXPECT_GT(fell_back, 0);
    // Without the ranking, a best sequence that needs Z is refused, and the plan ranks the
    // planning/defaults.hpp number of best ones and takes the first it can carry out.
    request.solve.options.best_count = 1;
    int refused = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        request.solve.options.seed = seed;
        const SolveOutcome alone = asmplan::solve(pb, request.solve);
        const PlanResult plan = asmplan::plan(three, request);
        EXPECT_FALSE(uses_z(plan.solve.result.best));
        if (!uses_z(alone.result.best)) continue;
        ++refused;
        ASSERT_FALSE(plan.rejected.empty());
        EXPECT_EQ(plan.rejected[0].sequence, alone.result.best);
        EXPECT_EQ(plan.rejected[0].rank, 1);
        for (const RejectedSequence& r : plan.rejected) EXPECT_TRUE(uses_z(r.sequence));
    }
    EXPECT_GT(refused, 0);
}

TEST(Planner, AFrontWithTheCycleTimeIsMeasuredInTheCell) {
    const Product product = read_product_file(testing::product_path("punching_machine"));
    const Problem pb = compile_problem(product);
    ParetoRequest request;
    request.criteria = "tool,cycle";
    request.program = ProgramRequest{require_workcell(product, ""), "", "2026/01/01 00:00", ""};
    // Each evaluation task-plans the sequence and solves the arm's joints: a small run.
    request.params = {{"population", "12"}};
    request.stop.max_evaluations = 48;
    const ParetoOutcome outcome = pareto_front(pb, request);
    EXPECT_EQ(outcome.algorithm, "nsga2");  // the cycle time is no sum of step terms
    EXPECT_NE(outcome.note.find("'cycle' is not a sum of step terms"), std::string::npos) << outcome.note;
    ASSERT_FALSE(outcome.result.front.empty());
    for (const ParetoPoint& p : outcome.result.front) {
        // Each point's cycle time is the one its sequence's program takes in the cell.
        EXPECT_DOUBLE_EQ(p.values[1], execute_sequence(pb, p.sequence, *request.program).cycle.total);
        EXPECT_EQ(p.values[0], evaluate(pb, p.sequence).tool_changes);
        for (const ParetoPoint& q : outcome.result.front) EXPECT_FALSE(dominates(q.values, p.values));
    }
    request.algorithm = "exact";
    EXPECT_THROW(pareto_front(pb, request), UsageError);
}

TEST(Planner, TheReportDrawsTheFrontAndTheRanking) {
    const Problem pb = compile_problem(read_product_file(testing::product_path("fourteen_component")));
    ReportRequest request;
    request.pareto = "direction,tool";
    request.best_count = 3;
    const std::string html = report_html(pb, request);
    EXPECT_NE(html.find("<h2>Pareto front: direction, tool</h2>"), std::string::npos);
    EXPECT_NE(html.find("id=\"pareto-front\""), std::string::npos);
    EXPECT_NE(html.find("the plan</text>"), std::string::npos);
    EXPECT_NE(html.find("<h2>The 3 best sequences</h2>"), std::string::npos);
    // The exact front over direction and tool changes has three points: (3, 7), (4, 6), (5, 5).
    const ParetoOutcome front = pareto_front(pb, {.criteria = "direction,tool"});
    std::size_t dots = 0;
    for (std::size_t at = html.find("<circle"); at != std::string::npos; at = html.find("<circle", at + 1)) ++dots;
    EXPECT_EQ(dots, front.result.front.size() + 1);  // the points and the plan's ring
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
