#include "planning/report.hpp"

#include "report/html_report.hpp"
#include "solvers/registry.hpp"

namespace asmplan {

std::string report_html(const Problem& problem, const ReportRequest& request) {
    ReportInput in;
    in.problem = &problem;
    in.comparison = request.comparison;
    in.geometry = request.geometry.get();
    in.objective = make_objective(resolve_objective_spec(request.objective.empty() ? "auto" : request.objective, problem), problem);
    in.sequence = request.sequence;
    if (!in.sequence && !in.comparison) {
        // The sequence `solve` would give with the same objective: "auto" bounds its time.
        SolveRequest solve_request;
        solve_request.objective = in.objective->spec;
        const SolveOutcome outcome = solve(problem, solve_request);
        if (outcome.feasible()) in.sequence = outcome.result.best;
    }
    if (in.sequence) {
        in.metrics = evaluate(problem, *in.sequence, true);
        if (request.workcell && in.metrics->feasible) {
            in.tasks = plan_tasks(problem, *in.sequence, *in.metrics, *request.workcell);
            in.motions = build_motions(*in.tasks, *request.workcell);
            in.cycle = estimate_cycle_time(*in.motions, *request.workcell);
        }
    }
    return html_report(in);
}

std::string report_html(const PlanResult& plan, const std::optional<nlohmann::json>& comparison) {
    ReportInput in;
    in.problem = &plan.problem;
    in.comparison = comparison;
    in.objective = plan.solve.objective;
    in.sequence = plan.solve.result.best;
    in.metrics = plan.execution.metrics;
    in.tasks = plan.execution.tasks;
    in.motions = plan.execution.motions;
    in.cycle = plan.execution.cycle;
    return html_report(in);
}

}  // namespace asmplan
