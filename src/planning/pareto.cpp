// SPDX-License-Identifier: Apache-2.0
#include "planning/pareto.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "planning/defaults.hpp"
#include "solvers/registry.hpp"
#include "solvers/result_json.hpp"

namespace asmplan {

namespace {

std::vector<std::vector<double>> values_of(const std::vector<ParetoPoint>& front) {
    std::vector<std::vector<double>> values;
    values.reserve(front.size());
    for (const ParetoPoint& p : front) values.push_back(p.values);
    return values;
}

}  // namespace

std::vector<double> criteria_values(const Problem& problem, const std::vector<Criterion>& criteria,
                                    const std::vector<int>& sequence, const std::optional<ProgramRequest>& cell) {
    const Metrics m = evaluate(problem, sequence);
    std::vector<double> values;
    values.reserve(criteria.size());
    for (Criterion c : criteria)
        values.push_back(c == Criterion::Cycle ? execute_sequence(problem, sequence, *cell).cycle.total : criterion_value(c, m));
    return values;
}

ParetoOutcome pareto_front(const Problem& problem, const ParetoRequest& request) {
    ParetoOutcome out;
    check_stop_condition(request.stop);
    out.criteria = parse_criteria(request.criteria);
    const bool needs_cell = std::find(out.criteria.begin(), out.criteria.end(), Criterion::Cycle) != out.criteria.end();
    if (needs_cell && !request.program)
        throw UsageError("pareto: the cycle criterion needs a workcell (each sequence's cycle time is measured in the cell)");
    const AlgorithmChoice choice = resolve_pareto_algorithm(request.algorithm, problem, out.criteria, request.stop);
    out.algorithm = choice.algorithm;
    out.note = choice.note;
    const ParetoAlgorithmInfo& info = find_pareto_algorithm(choice.algorithm);
    // The parameters are checked as a single-objective solver's are (solvers/registry.hpp).
    SolverInfo as_solver;
    as_solver.id = info.id;
    as_solver.params = info.params;
    SolverOptions options;
    options.params = request.params;
    ParetoSettings settings;
    settings.criteria = out.criteria;
    settings.seed = request.seed;
    settings.params = resolve_params(as_solver, options);
    settings.evaluate = [&](const std::vector<int>& sequence) {
        return criteria_values(problem, out.criteria, sequence, request.program);
    };
    StopCondition stop = choice.stop;
    stop.start();
    out.result = info.run(problem, stop, settings);
    for (const ParetoPoint& p : out.result.front) out.metrics.push_back(evaluate(problem, p.sequence));
    out.reference = reference_point({out.result.front});
    out.hypervolume = hypervolume(values_of(out.result.front), out.reference);
    return out;
}

nlohmann::json to_json(const Problem& problem, const ParetoOutcome& outcome) {
    nlohmann::json criteria = nlohmann::json::array();
    for (Criterion c : outcome.criteria) criteria.push_back(criterion_info(c).name);
    nlohmann::json front = nlohmann::json::array();
    for (std::size_t k = 0; k < outcome.result.front.size(); ++k) {
        const ParetoPoint& p = outcome.result.front[k];
        nlohmann::json values = nlohmann::json::object();
        for (std::size_t i = 0; i < outcome.criteria.size(); ++i)
            values[criterion_info(outcome.criteria[i]).name] = shown_value(outcome.criteria[i], p.values[i]);
        nlohmann::json metrics = metrics_to_json(problem, outcome.metrics[k]);
        metrics.erase("steps");
        front.push_back({{"values", values}, {"sequence", ids_from_sequence(p.sequence)}, {"metrics", metrics}});
    }
    nlohmann::json reference = nlohmann::json::object();
    for (std::size_t i = 0; i < outcome.criteria.size() && i < outcome.reference.size(); ++i)
        reference[criterion_info(outcome.criteria[i]).name] = shown_value(outcome.criteria[i], outcome.reference[i]);
    nlohmann::json j{{"product", problem.product->name},
                     {"algorithm", outcome.algorithm},
                     {"criteria", criteria},
                     {"exact", outcome.result.exact},
                     {"complete", outcome.result.complete},
                     {"front", front},
                     {"hypervolume", outcome.hypervolume},
                     {"reference", reference},
                     {"work", outcome.result.work},
                     {"seconds", outcome.result.seconds}};
    if (!outcome.result.exact) j["seed"] = outcome.result.seed;
    if (!outcome.note.empty()) j["note"] = outcome.note;
    if (!outcome.result.message.empty()) j["message"] = outcome.result.message;
    return j;
}

ParetoComparison compare_pareto(const Problem& problem, const ParetoRequest& request, int runs) {
    if (runs < 1 || runs > max_runs) throw RequestError("runs", fmt::format("must lie in [1, {}]; got {}", max_runs, runs));
    ParetoComparison out;
    out.criteria = parse_criteria(request.criteria);
    out.algorithm = request.algorithm == "auto" ? "nsga2" : request.algorithm;
    if (find_pareto_algorithm(out.algorithm).exact)
        throw RequestError("algorithm",
                           "a comparison runs a heuristic front algorithm against the exact front: name one, e.g. nsga2");
    const bool step_sums =
        std::all_of(out.criteria.begin(), out.criteria.end(), [](Criterion c) { return criterion_info(c).step_sum; });
    if (problem.n > 64 || !step_sums) {
        out.exact_note = problem.n > 64 ? fmt::format("no exact front: {} parts, beyond the exact front's 64", problem.n)
                                        : "no exact front: a criterion is not a sum of step terms";
    } else {
        ParetoRequest exact = request;
        exact.algorithm = "exact";
        exact.params.clear();
        exact.stop = StopCondition{};
        exact.stop.stop_now = request.stop.stop_now;
        exact.stop.max_seconds = pareto_reference_seconds;
        ParetoOutcome proven = pareto_front(problem, exact);
        if (proven.result.complete) out.exact = std::move(proven);
        else out.exact_note = "no exact front: " + proven.result.message;
    }
    std::vector<ParetoOutcome> fronts;
    for (int r = 0; r < runs; ++r) {
        ParetoRequest run = request;
        run.algorithm = out.algorithm;
        run.seed = request.seed + static_cast<std::uint64_t>(r);
        fronts.push_back(pareto_front(problem, run));
    }
    std::vector<std::vector<ParetoPoint>> all;
    if (out.exact) all.push_back(out.exact->result.front);
    for (const auto& f : fronts) all.push_back(f.result.front);
    out.reference = reference_point(all);
    if (out.exact) out.exact_hypervolume = hypervolume(values_of(out.exact->result.front), out.reference);
    for (const auto& f : fronts) {
        ParetoRun run;
        run.seed = f.result.seed;
        run.points = f.result.front.size();
        run.hypervolume = hypervolume(values_of(f.result.front), out.reference);
        run.seconds = f.result.seconds;
        if (out.exact) {
            run.ratio = out.exact_hypervolume > 0 ? run.hypervolume / out.exact_hypervolume : 1.0;
            for (const ParetoPoint& p : out.exact->result.front)
                for (const ParetoPoint& q : f.result.front)
                    if (q.values == p.values) {
                        ++run.exact_points_found;
                        break;
                    }
        }
        out.runs.push_back(run);
    }
    return out;
}

nlohmann::json to_json(const ParetoComparison& c) {
    nlohmann::json criteria = nlohmann::json::array();
    for (Criterion k : c.criteria) criteria.push_back(criterion_info(k).name);
    nlohmann::json runs = nlohmann::json::array();
    for (const ParetoRun& r : c.runs) {
        nlohmann::json run{{"seed", r.seed}, {"points", r.points}, {"hypervolume", r.hypervolume}, {"seconds", r.seconds}};
        if (c.exact) {
            run["ratio"] = r.ratio;
            run["exact_points_found"] = r.exact_points_found;
        }
        runs.push_back(run);
    }
    nlohmann::json reference = nlohmann::json::object();
    for (std::size_t i = 0; i < c.criteria.size() && i < c.reference.size(); ++i)
        reference[criterion_info(c.criteria[i]).name] = shown_value(c.criteria[i], c.reference[i]);
    nlohmann::json j{{"criteria", criteria}, {"algorithm", c.algorithm}, {"reference", reference}, {"runs", runs}};
    if (c.exact) {
        j["exact_points"] = c.exact->result.front.size();
        j["exact_hypervolume"] = c.exact_hypervolume;
    } else {
        j["exact_note"] = c.exact_note;
    }
    return j;
}

}  // namespace asmplan
