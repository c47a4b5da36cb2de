// SPDX-License-Identifier: Apache-2.0
// solve, compare, algorithms, objectives: the sequencing commands.
#include "cli/common.hpp"
#include "cli/interrupt.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>
#include <sstream>

#include "cli/progress.hpp"
#include "planning/listings.hpp"
#include "planning/pareto.hpp"
#include "util/errors.hpp"
#include "util/text_table.hpp"

namespace asmplan::cli {

using nlohmann::json;

namespace {

// Progress for one solve: the best so far, with a bar when the budget is known.
class SolveProgress final : public Observer {
public:
    explicit SolveProgress(ProgressBar& bar) : bar_(bar) {}
    void on_progress(const Progress& p) override {
        bar_.set_label(fmt::format("evaluations {}", p.evaluations));
        bar_.update(p.fraction, fmt::format("{:.6g}", p.best_cost));
    }

private:
    ProgressBar& bar_;
};

// The options bind to the request itself; what is left here is the command line's own.
struct SolveArgs {
    ProductSource source;
    ToolArgs tools;
    SolveRequest request;
    std::vector<std::string> params;  // key=value, as --param gives them
    std::string pareto, workcell, out_file;
    bool json = false, history = false, save = false;
};

struct CompareArgs {
    ProductSource source;
    CompareRequest request;
    std::string sweep, pareto, out_file;
    bool json = false, history = false;
};

// The front over the criteria of --pareto: a table of its points, or its JSON.
int pareto(const SolveArgs& a, const CheckedProduct& loaded, std::ostream& out) {
    if (a.save || a.request.options.best_count > 1 || a.request.options.max_solutions > 0)
        throw UsageError("--pareto gives a front: --save, --best and --list do not apply to it");
    const Problem& pb = loaded.problem;
    ParetoRequest request;
    request.criteria = a.pareto;
    request.algorithm = a.request.algorithm;
    request.seed = a.request.options.seed;
    request.params = parse_params(a.params);
    request.stop = a.request.stop;
    if (const auto cell = find_workcell(loaded.product, a.workcell, a.source))
        request.program = ProgramRequest{*cell, "", "2000/01/01 00:00", ""};
    const ParetoOutcome outcome = pareto_front(pb, request);
    write_json_output(a.out_file, to_json(pb, outcome), a.json, out);
    if (a.json) {
        out << to_json(pb, outcome).dump(2) << "\n";
    } else {
        std::vector<std::string> header{"point"};
        for (Criterion c : outcome.criteria) header.push_back(criterion_info(c).name);
        header.push_back("sequence");
        TextTable t(header);
        for (std::size_t k = 0; k < outcome.result.front.size(); ++k) {
            const ParetoPoint& p = outcome.result.front[k];
            std::vector<std::string> row{std::to_string(k + 1)};
            for (std::size_t i = 0; i < outcome.criteria.size(); ++i)
                row.push_back(fmt::format("{:.6g}", shown_value(outcome.criteria[i], p.values[i])));
            row.push_back(join_ids(p.sequence));
            t.add(row);
        }
        out << fmt::format("product '{}', Pareto front over {} by {}\n", loaded.product.name, a.pareto, outcome.algorithm);
        if (!outcome.note.empty()) out << outcome.note << "\n";
        out << fmt::format(
            "{} points, {}{}\n", outcome.result.front.size(),
            outcome.result.exact ? (outcome.result.complete ? "proven (exact)" : "not complete") : "not proven (heuristic)",
            outcome.result.message.empty() ? "" : " — " + outcome.result.message);
        if (!outcome.result.front.empty()) out << "\n" << t.render();
        out << fmt::format("\nhypervolume {:.6g} (reference: each criterion's worst value on the front + 1), time {:.3f} s\n",
                           outcome.hypervolume, outcome.result.seconds);
    }
    return outcome.result.front.empty() ? exit_no_plan : exit_ok;
}

int solve(const SolveArgs& a, std::ostream& out, std::ostream& err, bool show_progress) {
    if (a.save && a.source.db.empty()) throw UsageError("--save needs --db FILE --product NAME");
    CheckedProduct loaded = load(a.source);
    if (a.tools.select) {
        ToolSelection chosen = select_tools(loaded.product, find_catalogue(a.source, a.tools.catalogue), a.tools.request);
        if (const std::string note = chosen.selection.undescribed_note(); !note.empty())
            err << "asmplan: warning: " << note << "\n";
        loaded.product = std::move(chosen.product);
        loaded.problem = compile_problem(loaded.product);
    }
    if (!a.pareto.empty()) return pareto(a, loaded, out);
    const Problem& pb = loaded.problem;
    SolveRequest request = a.request;
    request.options.params = parse_params(a.params);
    const InterruptScope interrupt;
    request.stop.stop_now = interrupt.flag();
    ProgressBar bar(err, show_progress && !a.json);
    SolveProgress progress(bar);
    request.observer = &progress;
    const SolveOutcome outcome = asmplan::solve(pb, request);
    const SolveResult& r = outcome.result;
    const Objective& objective = outcome.objective;
    bar.finish();
    std::int64_t saved = 0;
    if (a.save && !r.best.empty()) {
        const SavedPlan plan = saved_plan(a.source.name, pb, outcome,
                                          {{"preset", request.options.preset}, {"params", a.params}, {"time_limit", request.stop.max_seconds},
                                           {"max_evaluations", request.stop.max_evaluations}, {"max_iterations", request.stop.max_iterations}});
        saved = save_plan(a.source.db, plan);
    }
    write_json_output(a.out_file, to_json(pb, outcome, a.history), a.json, out);
    if (a.json) {
        out << to_json(pb, outcome, a.history).dump(2) << "\n";
    } else {
        out << fmt::format("product '{}', algorithm {}, objective {} ({})\n", loaded.product.name, outcome.algorithm,
                           objective.spec, objective.formula);
        if (!outcome.note.empty()) out << outcome.note << "\n";
        out << fmt::format("status: {}{}\n", to_string(r.status), r.message.empty() ? "" : " — " + r.message);
        if (!r.best.empty()) {
            out << fmt::format("best sequence: {}\nobjective value: {:.6f}\n", join_ids(r.best), r.value);
            // The TSPLIB convention: the path from node 1 to node n, the sum of its arc costs.
            if (outcome.tsplib_cost) out << fmt::format("TSPLIB path cost: {}\n", *outcome.tsplib_cost);
            out << "\n" << metrics_table(pb, r.metrics);
        }
        if (r.exact) {
            const ExactSummary& e = *r.exact;
            if (e.complete && e.counted) {
                out << fmt::format("\nfeasible sequences: {}\noptimal sequences: {}\n", e.feasible_sequences.to_string(),
                                   e.optimal_sequences.to_string());
                for (const auto& s : e.optimal_list) out << "  " << join_ids(s) << "\n";
            } else if (e.complete) {
                out << fmt::format("\nproven optimal: weighted cost {:.6g}\n", e.optimal_weighted_cost);
            } else {
                out << fmt::format("\nlower bound on the weighted cost: {:.6g}\n", e.lower_bound);
            }
            out << fmt::format("{}: {}, time: {:.3f} s\n", e.counted ? "states" : "nodes", e.states, r.seconds);
        } else {
            out << fmt::format("\nseed {}, evaluations {}, time {:.3f} s\n", r.seed, r.evaluations, r.seconds);
        }
        if (!r.ranked.empty()) out << "\n" << ranking_table(r);
        if (saved) out << fmt::format("saved as plan {} in {}\n", saved, a.source.db);
    }
    if (interrupt.interrupted()) {
        err << (r.best.empty() ? "asmplan: interrupted before a feasible sequence was found\n"
                               : "asmplan: interrupted: the result above is the best found so far\n");
        return exit_interrupted;
    }
    return r.best.empty() || !r.metrics.feasible ? exit_no_plan : exit_ok;
}

// Seeded runs of a heuristic front against each other and the exact front, by hypervolume.
int compare_fronts(const CompareArgs& a, const CheckedProduct& loaded, std::ostream& out) {
    const CompareConfig& c = a.request.config;
    ParetoRequest request;
    request.criteria = a.pareto;
    if (c.algorithms != compare_default_algorithms) {
        if (c.algorithms.size() != 1)
            throw UsageError("--pareto compares the runs of one front algorithm: give one with --algos, e.g. nsga2");
        request.algorithm = c.algorithms.front();
    }
    request.seed = c.base_seed;
    request.params = parse_params(c.params);
    request.stop = c.stop;
    const ParetoComparison comparison = compare_pareto(loaded.problem, request, c.runs);
    write_json_output(a.out_file, to_json(comparison), a.json, out);
    if (a.json) {
        out << to_json(comparison).dump(2) << "\n";
        return exit_ok;
    }
    out << fmt::format("product '{}', {} runs of {} over {}\n", loaded.product.name, comparison.runs.size(), comparison.algorithm,
                       a.pareto);
    if (comparison.exact)
        out << fmt::format("exact front: {} points, hypervolume {:.6g}\n", comparison.exact->result.front.size(),
                           comparison.exact_hypervolume);
    else out << comparison.exact_note << "\n";
    TextTable t(comparison.exact
                    ? std::vector<std::string>{"seed", "points", "hypervolume", "of the exact", "exact points found", "seconds"}
                    : std::vector<std::string>{"seed", "points", "hypervolume", "seconds"});
    double sum = 0;
    for (const ParetoRun& r : comparison.runs) {
        sum += comparison.exact ? r.ratio : r.hypervolume;
        if (comparison.exact)
            t.add({std::to_string(r.seed), std::to_string(r.points), fmt::format("{:.6g}", r.hypervolume),
                   fmt::format("{:.1f}%", 100 * r.ratio),
                   fmt::format("{}/{}", r.exact_points_found, comparison.exact->result.front.size()),
                   fmt::format("{:.3f}", r.seconds)});
        else
            t.add({std::to_string(r.seed), std::to_string(r.points), fmt::format("{:.6g}", r.hypervolume),
                   fmt::format("{:.3f}", r.seconds)});
    }
    out << "\n" << t.render();
    const double mean = sum / static_cast<double>(comparison.runs.size());
    out << (comparison.exact ? fmt::format("\nmean hypervolume {:.1f}% of the exact front's\n", 100 * mean)
                             : fmt::format("\nmean hypervolume {:.6g}\n", mean));
    std::string reference;
    for (std::size_t i = 0; i < comparison.criteria.size(); ++i)
        reference += fmt::format("{}{} {:.6g}", i ? ", " : "", criterion_info(comparison.criteria[i]).name,
                                 shown_value(comparison.criteria[i], comparison.reference[i]));
    out << fmt::format("reference point (each criterion's worst value over every front, + 1): {}\n", reference);
    return exit_ok;
}

int compare(const CompareArgs& a, std::ostream& out, std::ostream& err, bool show_progress) {
    const CheckedProduct loaded = load(a.source);
    if (!a.pareto.empty()) return compare_fronts(a, loaded, out);
    const Problem& pb = loaded.problem;
    CompareRequest request = a.request;
    const InterruptScope interrupt;
    request.config.stop.stop_now = interrupt.flag();
    ProgressBar bar(err, show_progress && !a.json);
    request.progress = [&](int done, int total, double best) {
        bar.update(static_cast<double>(done) / total, fmt::format("{:.6g} ({}/{} runs)", best, done, total));
    };
    if (!a.sweep.empty()) {
        const SweepOutcome outcome = asmplan::sweep(pb, request, a.sweep);
        bar.finish();
        write_json_output(a.out_file, sweep_to_json(a.sweep, outcome.rows), a.json, out);
        out << (a.json ? sweep_to_json(a.sweep, outcome.rows).dump(2) + "\n" : format_sweep(a.sweep, outcome.objective, outcome.rows));
        return exit_ok;
    }
    const CompareOutcome outcome = asmplan::compare(pb, request);
    bar.finish();
    write_json_output(a.out_file, to_json(pb, outcome, a.history), a.json, out);
    out << (a.json ? to_json(pb, outcome, a.history).dump(2) + "\n" : format_comparison(outcome.report));
    if (interrupt.interrupted()) {
        err << "asmplan: interrupted: the runs above stopped at the request, with the best each had found\n";
        return exit_interrupted;
    }
    return exit_ok;
}

// The papers a listing cites, in full: a user has the citation, not our copies of the papers.
std::string references_text(const std::string& listing) {
    std::string out = "\nreferences (docs/references.md):\n";
    for (const auto& line : cited_references(listing)) out += "  " + line + "\n";
    return out;
}

int algorithms_command(bool as_json, std::ostream& out) {
    if (as_json) {
        out << algorithms_to_json().dump(2) << "\n";
        return exit_ok;
    }
    std::string text;
    for (const auto& info : algorithms()) {
        text += fmt::format("{}  {}\n    {}\n    reference: {}\n    traits: {}{}\n", info.id, info.name, info.description,
                            info.reference, info.traits.exact ? "exact" : "heuristic",
                            info.traits.stochastic ? ", stochastic (takes --seed)" : "");
        for (const auto& p : info.params)
            text += fmt::format("    --param {}={} [{}, {}]  {}\n", p.name, p.default_value, p.min, p.max, p.meaning);
        for (const auto& p : info.presets) text += fmt::format("    --preset {}: {}\n", p.name, p.note);
    }
    out << text << references_text(text);
    return exit_ok;
}

int objectives_command(bool as_json, std::ostream& out) {
    if (as_json) {
        out << objectives_to_json().dump(2) << "\n";
        return exit_ok;
    }
    std::string text;
    for (const auto& p : objective_presets()) {
        text += fmt::format("{}  {}\n    {}\n", p.id, p.reference, p.description);
        for (const auto& q : p.params) text += fmt::format("    {}={}  {}\n", q.name, q.default_value, q.meaning);
    }
    out << text << references_text(text);
    return exit_ok;
}

}  // namespace

void add_solve_command(CLI::App& app, CommandTable& table, Context& context) {
    auto a = std::make_shared<SolveArgs>();
    auto* cmd = app.add_subcommand("solve", "Find the best sequence with an algorithm");
    add_product_options(cmd, a->source);
    cmd->add_flag("--save", a->save, "save the plan in the database given by --db");
    add_tool_options(cmd, a->tools, true);
    SolveRequest& r = a->request;
    cmd->add_option("--algo,-a", r.algorithm, "algorithm id (see `asmplan algorithms`), or " + describe_auto_algorithm())->capture_default_str();
    cmd->add_option("--objective", r.objective, "objective spec NAME[:key=value,...]; " + describe_auto_objective())
        ->capture_default_str();
    cmd->add_option("--param,-p", a->params, "algorithm parameter key=value (repeatable)");
    cmd->add_option("--preset", r.options.preset, "named parameter preset, e.g. paper");
    cmd->add_option("--seed", r.options.seed, "random seed")->capture_default_str()->check(seed_validator());
    cmd->add_option("--list", r.options.max_solutions, "exact: list up to N optimal sequences")->check(CLI::Range(0, 1000000));
    cmd->add_option("--best", r.options.best_count,
                    "return the K best: exact solvers the K best values (proven when complete), heuristics the K best distinct "
                    "sequences they met")
        ->capture_default_str()
        ->check(CLI::Range(1, max_best_count));
    cmd->add_option("--threads", r.options.threads, describe_solver_threads())
        ->capture_default_str()
        ->check(CLI::Range(1, max_threads));
    cmd->add_option("--time-limit", r.stop.max_seconds, "stop after this many seconds (0: none)")->check(seconds_validator());
    cmd->add_option("--max-evaluations", r.stop.max_evaluations, "stop after this many evaluations (0: none)")->check(count_validator());
    cmd->add_option("--max-iterations", r.stop.max_iterations, "stop after this many iterations (0: none)")->check(count_validator());
    cmd->add_option("--pareto", a->pareto,
                    "the Pareto front over two to four criteria instead of one objective, e.g. direction,tool (criteria: " +
                        describe_criteria() + "); --algo exact, nsga2 or " + describe_auto_pareto());
    cmd->add_option("--workcell", a->workcell,
                    "with --pareto and the cycle criterion: the workcell JSON (default: the product's)");
    cmd->add_flag("--history", a->history, "include the convergence history in --json output");
    cmd->add_flag("--json", a->json, "machine-readable output");
    cmd->add_option("--out,-o", a->out_file, "also write the JSON result to this file (atomically)");
    cmd->footer("Example: asmplan solve data/products/punching_machine.json --algo exact --objective lakshman --list 5");
    table.add(cmd, [a, &context] { return solve(*a, context.out, context.err, context.show_progress()); });
}

void add_compare_command(CLI::App& app, CommandTable& table, Context& context) {
    auto a = std::make_shared<CompareArgs>();
    auto* cmd = app.add_subcommand("compare", "Run several algorithms many times: the table of Mishra and Deb 2017 Table 2");
    add_product_options(cmd, a->source);
    CompareConfig& c = a->request.config;
    cmd->add_option("--algos", c.algorithms, "comma-separated algorithm ids; " + describe_compare_algorithms())->delimiter(',');
    cmd->add_option("--objective", a->request.objective, "objective spec NAME[:key=value,...]; " + describe_auto_objective())
        ->capture_default_str();
    cmd->add_option("--runs", c.runs, "independent runs per algorithm")->capture_default_str()->check(CLI::Range(1, max_runs));
    cmd->add_option("--seed", c.base_seed, "seed of run 0; run r uses seed + r")->capture_default_str()->check(seed_validator());
    cmd->add_option("--threads", c.threads, "worker threads (results do not depend on it)")->check(CLI::Range(1, max_threads));
    cmd->add_option("--param,-p", c.params, "key=value for every algorithm that has it, or algo.key=value");
    cmd->add_option("--preset", c.preset, "preset for every algorithm that has it, e.g. paper");
    cmd->add_option("--sweep", a->sweep, "key=v1,v2,...: a parameter sweep (Mishra and Deb 2017 Table 1)");
    cmd->add_option(
        "--pareto", a->pareto,
        "compare the fronts of seeded runs of one front algorithm (--algos nsga2, the default here) over these criteria "
        "by hypervolume, against the exact front where it is known");
    cmd->add_option("--time-limit", c.stop.max_seconds, "per run, seconds (0: none)")->check(seconds_validator());
    cmd->add_option("--max-evaluations", c.stop.max_evaluations, "per run (0: none)")->check(count_validator());
    cmd->add_flag("--history", a->history, "include convergence histories in --json output");
    cmd->add_flag("--json", a->json, "machine-readable output with every run");
    cmd->add_option("--out,-o", a->out_file, "also write the JSON result (with every run) to this file (atomically)");
    cmd->footer("Example: asmplan compare data/products/punching_machine.json --algos cs,ihs,ga --runs 30 --threads 2");
    table.add(cmd, [a, &context] { return compare(*a, context.out, context.err, context.show_progress()); });
}

void add_algorithms_command(CLI::App& app, CommandTable& table, Context& context) {
    auto json_out = std::make_shared<bool>(false);
    auto* cmd = app.add_subcommand("algorithms", "List the algorithms, their parameters and papers");
    cmd->add_flag("--json", *json_out, "machine-readable output");
    cmd->footer("Example: asmplan algorithms --json");
    table.add(cmd, [json_out, &context] { return algorithms_command(*json_out, context.out); });
}

void add_objectives_command(CLI::App& app, CommandTable& table, Context& context) {
    auto json_out = std::make_shared<bool>(false);
    auto* cmd = app.add_subcommand("objectives", "List the objective presets and their parameters");
    cmd->add_flag("--json", *json_out, "machine-readable output");
    cmd->footer("Example: asmplan objectives");
    table.add(cmd, [json_out, &context] { return objectives_command(*json_out, context.out); });
}

}  // namespace asmplan::cli
