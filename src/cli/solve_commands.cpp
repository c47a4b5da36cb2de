// solve, compare, algorithms, objectives: the sequencing commands.
#include "cli/commands.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <cstdlib>
#include <sstream>
#include <unistd.h>

#include "cli/progress.hpp"
#include "constraints/feasibility.hpp"
#include "experiments/compare.hpp"
#include "kbs/resource_selection.hpp"
#include "robot/jbi_reader.hpp"
#include "robot/program_writer.hpp"
#include "taskplan/cycle_time.hpp"
#include "taskplan/motion.hpp"
#include "taskplan/task_plan.hpp"
#include "taskplan/workcell.hpp"
#include "io/product_json.hpp"
#include "io/product_store.hpp"
#include "io/resource_json.hpp"
#include "io/file.hpp"
#include "io/result_json.hpp"
#include "model/errors.hpp"
#include "model/validation.hpp"
#include "report/html_report.hpp"
#include "report/precedence_graph.hpp"
#include "report/table.hpp"
#include "solvers/registry.hpp"

namespace asmplan::cli {

using nlohmann::json;

namespace {

// Progress for one solve: the best so far, with a bar when the budget is known.
class SolveProgress final : public Observer {
public:
    SolveProgress(ProgressBar& bar, const StopCondition& stop) : bar_(bar), stop_(stop) {}
    void on_improvement(const HistoryPoint& h) override {
        double fraction = -1;
        if (stop_.max_evaluations) fraction = static_cast<double>(h.evaluations) / static_cast<double>(stop_.max_evaluations);
        else if (stop_.max_seconds > 0) fraction = h.seconds / stop_.max_seconds;
        bar_.set_label(fmt::format("evaluations {}", h.evaluations));
        bar_.update(fraction, fmt::format("{:.6g}", h.best_cost));
    }

private:
    ProgressBar& bar_;
    const StopCondition& stop_;
};

SolverOptions solver_options(const SolveArgs& a) {
    SolverOptions o;
    o.seed = a.seed;
    o.threads = a.threads;
    o.preset = a.preset;
    o.max_solutions = a.list;
    for (const auto& kv : a.params) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) throw UsageError(fmt::format("--param '{}' is not key=value", kv));
        o.params[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    return o;
}

}  // namespace

int cmd_solve(const SolveArgs& a, std::ostream& out, std::ostream& err, bool show_progress) {
    if (a.save && a.source.db.empty()) throw UsageError("--save needs --db FILE --product NAME");
    auto loaded = load(a.source);
    if (a.select_tools) {
        loaded->product = select_tools_for(loaded->product, catalogue_for(a.source, a.catalogue), a.rules, a.mu,
                                           a.allow_unassigned);
        loaded->problem = compile_problem(loaded->product);
    }
    const Problem& pb = loaded->problem;
    const Objective objective = make_objective(objective_spec_for(a.objective, pb), pb);
    StopCondition stop;
    stop.max_seconds = a.seconds;
    stop.max_evaluations = a.evaluations;
    stop.max_iterations = a.iterations;
    ProgressBar bar(err, show_progress && !a.json);
    SolveProgress progress(bar, stop);
    const SolveResult r = run_solver(a.algo, pb, objective, stop, solver_options(a), &progress);
    bar.finish();
    std::int64_t saved = 0;
    if (a.save && !r.best.empty()) {
        ProductStore store(a.source.db, true);
        const SavedPlan plan = saved_plan(a.source, pb, objective, a.algo, r,
                                          {{"preset", a.preset}, {"params", a.params}, {"time_limit", a.seconds},
                                           {"max_evaluations", a.evaluations}, {"max_iterations", a.iterations}});
        saved = store.save_plan(plan);
    }
    if (a.json) {
        out << result_to_json(pb, objective, a.algo, r, a.history).dump(2) << "\n";
    } else {
        out << fmt::format("product '{}', algorithm {}, objective {} ({})\n", loaded->product.name, a.algo,
                           objective.spec, objective.formula);
        out << fmt::format("status: {}{}\n", to_string(r.status), r.message.empty() ? "" : " — " + r.message);
        if (!r.best.empty()) {
            out << fmt::format("best sequence: {}\nobjective value: {:.6f}\n", join_ids(r.best), r.value);
            out << "\n" << metrics_table(pb, r.metrics);
        }
        if (r.exact) {
            const ExactSummary& e = *r.exact;
            if (e.complete) {
                out << fmt::format("\nfeasible sequences: {}\noptimal sequences: {}\n", e.feasible_sequences.to_string(),
                                   e.optimal_sequences.to_string());
                for (const auto& s : e.optimal_list) out << "  " << join_ids(s) << "\n";
            } else {
                out << fmt::format("\nlower bound on the weighted cost: {:.6g}\n", e.lower_bound);
            }
            out << fmt::format("states: {}, time: {:.3f} s\n", e.states, r.seconds);
        } else {
            out << fmt::format("\nseed {}, evaluations {}, time {:.3f} s\n", r.seed, r.evaluations, r.seconds);
        }
        if (saved) out << fmt::format("saved as plan {} in {}\n", saved, a.source.db);
    }
    return r.best.empty() || !r.metrics.feasible ? exit_no_plan : exit_ok;
}

int cmd_compare(const CompareArgs& a, std::ostream& out, std::ostream& err, bool show_progress) {
    const auto loaded = load(a.source);
    const Problem& pb = loaded->problem;
    const Objective objective = make_objective(objective_spec_for(a.objective, pb), pb);
    CompareConfig config;
    std::stringstream list(a.algos);
    std::string id;
    while (std::getline(list, id, ',')) {
        find_solver(id);
        config.algorithms.push_back(id);
    }
    if (config.algorithms.empty()) throw UsageError("--algos: no algorithm given");
    config.runs = a.runs;
    config.base_seed = a.seed;
    config.threads = a.threads;
    config.preset = a.preset;
    config.params = a.params;
    config.stop.max_seconds = a.seconds;
    config.stop.max_evaluations = a.evaluations;
    ProgressBar bar(err, show_progress && !a.json);
    auto progress = [&](int done, int total, double best) {
        bar.update(static_cast<double>(done) / total, fmt::format("{:.6g} ({}/{} runs)", best, done, total));
    };
    if (!a.sweep.empty()) {
        const auto rows = run_sweep(pb, objective, config, a.sweep, progress);
        bar.finish();
        out << (a.json ? sweep_to_json(a.sweep, rows).dump(2) + "\n" : format_sweep(a.sweep, objective, rows));
        return exit_ok;
    }
    const CompareReport report = run_comparison(pb, objective, config, progress);
    bar.finish();
    out << (a.json ? comparison_to_json(pb, report, a.history).dump(2) + "\n" : format_comparison(report));
    return exit_ok;
}

int cmd_algorithms(bool as_json, std::ostream& out) {
    json list = json::array();
    std::string text;
    for (const auto& info : solver_registry()) {
        json params = json::array();
        text += fmt::format("{}  {}\n    {}\n    reference: {}\n    traits: {}{}{}\n", info.id, info.name,
                            info.description, info.reference, info.traits.exact ? "exact" : "heuristic",
                            info.traits.stochastic ? ", stochastic (takes --seed)" : "",
                            info.traits.handles_interference ? ", handles interference" : "");
        for (const auto& p : info.params) {
            params.push_back({{"name", p.name}, {"default", p.default_value}, {"min", p.min}, {"max", p.max},
                              {"integer", p.integer}, {"meaning", p.meaning}});
            text += fmt::format("    --param {}={} [{}, {}]  {}\n", p.name, p.default_value, p.min, p.max, p.meaning);
        }
        json presets = json::array();
        for (const auto& p : info.presets) {
            presets.push_back({{"name", p.name}, {"values", p.values}, {"note", p.note}});
            text += fmt::format("    --preset {}: {}\n", p.name, p.note);
        }
        list.push_back({{"id", info.id},
                        {"name", info.name},
                        {"description", info.description},
                        {"reference", info.reference},
                        {"traits",
                         {{"exact", info.traits.exact},
                          {"proves_optimality", info.traits.proves_optimality},
                          {"stochastic", info.traits.stochastic},
                          {"handles_interference", info.traits.handles_interference},
                          {"thread_safe", info.traits.thread_safe}}},
                        {"params", params},
                        {"presets", presets}});
    }
    out << (as_json ? list.dump(2) + "\n" : text);
    return exit_ok;
}

int cmd_objectives(bool as_json, std::ostream& out) {
    json list = json::array();
    std::string text;
    for (const auto& p : objective_presets()) {
        json params = json::array();
        text += fmt::format("{}  {}\n    {}\n", p.id, p.reference, p.description);
        for (const auto& q : p.params) {
            params.push_back({{"name", q.name}, {"default", q.default_value}, {"meaning", q.meaning}});
            text += fmt::format("    {}={}  {}\n", q.name, q.default_value, q.meaning);
        }
        list.push_back({{"id", p.id}, {"reference", p.reference}, {"description", p.description}, {"params", params}});
    }
    out << (as_json ? list.dump(2) + "\n" : text);
    return exit_ok;
}

}  // namespace asmplan::cli
