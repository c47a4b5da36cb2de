// SPDX-License-Identifier: Apache-2.0
#include "experiments/compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <sstream>
#include <thread>

#include "experiments/significance.hpp"
#include "solvers/result_json.hpp"
#include "util/errors.hpp"
#include "util/text_table.hpp"

namespace asmplan {

namespace {

bool same_value(double a, double b) { return std::fabs(a - b) <= 1e-9 * (1 + std::fabs(a) + std::fabs(b)); }

}  // namespace

SolverOptions compare_options(const SolverInfo& info, const CompareConfig& config) {
    SolverOptions o;
    if (!config.preset.empty())
        for (const auto& p : info.presets)
            if (p.name == config.preset) o.preset = config.preset;
    for (const auto& kv : config.params) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) throw RequestError("params", fmt::format("'{}' is not key=value", kv));
        std::string key = kv.substr(0, eq);
        const std::string value = kv.substr(eq + 1);
        const auto dot = key.find('.');
        if (dot != std::string::npos) {
            if (key.substr(0, dot) != info.id) continue;
            key = key.substr(dot + 1);
        }
        const bool has = std::any_of(info.params.begin(), info.params.end(), [&](const ParamSpec& p) { return p.name == key; });
        // A prefixed key must exist (resolve_params below names it); an unprefixed one applies
        // where it exists (run_comparison checks that some algorithm has it).
        if (has || dot != std::string::npos) o.params[key] = value;
    }
    resolve_params(info, o);  // reports a bad value before any run starts
    return o;
}

namespace {

std::vector<RunRecord> run_all(const Problem& pb, const Objective& objective, const CompareConfig& config,
                               const std::vector<std::pair<std::string, SolverOptions>>& jobs, int runs,
                               const CompareProgress& progress) {
    std::vector<RunRecord> records(jobs.size() * static_cast<std::size_t>(runs));
    std::atomic<std::size_t> next{0};
    std::atomic<int> done{0};
    std::mutex best_mutex;
    double best_cost = INFINITY;
    const int total = static_cast<int>(records.size());
    auto worker = [&] {
        while (true) {
            const std::size_t k = next.fetch_add(1);
            if (k >= records.size()) return;
            const auto& [algo, base] = jobs[k / static_cast<std::size_t>(runs)];
            RunRecord& rec = records[k];
            rec.algorithm = algo;
            rec.run = static_cast<int>(k % static_cast<std::size_t>(runs));
            rec.seed = config.base_seed + static_cast<std::uint64_t>(rec.run);
            SolverOptions o = base;
            o.seed = rec.seed;
            rec.result = run_solver(algo, pb, objective, config.stop, o);
            const int d = ++done;
            if (progress) {
                std::lock_guard<std::mutex> lock(best_mutex);
                if (rec.result.metrics.feasible) best_cost = std::min(best_cost, rec.result.cost);
                progress(d, total, best_cost);
            }
        }
    };
    const int threads = std::max(1, std::min(config.threads, total));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    return records;
}

AlgorithmSummary summarise(const std::string& algo, const std::vector<RunRecord>& runs, const Objective& objective,
                           double reference) {
    AlgorithmSummary s;
    s.algorithm = algo;
    const bool maximise = objective.sense == Sense::Maximize;
    bool first = true;
    std::vector<double> times_to_optimum;
    double evaluations = 0, seconds = 0;
    int count = 0;
    for (const auto& r : runs) {
        if (r.algorithm != algo) continue;
        ++count;
        const double v = r.result.value;
        if (first || (maximise ? v > s.best_value : v < s.best_value)) s.best_value = v;
        first = false;
        s.mean_best_value += v;
        s.mean_average_value += r.result.population_mean_value;
        s.mean_evaluations_to_best += static_cast<double>(r.result.evaluations_to_best);
        s.mean_seconds_to_best += r.result.seconds_to_best;
        s.runs_feasible += r.result.metrics.feasible;
        evaluations += static_cast<double>(r.result.evaluations);
        seconds += r.result.seconds;
        if (r.result.metrics.feasible && same_value(v, reference)) {
            ++s.runs_optimal;
            times_to_optimum.push_back(r.result.seconds_to_best);
        }
    }
    if (count) {
        s.mean_best_value /= count;
        s.mean_average_value /= count;
        s.mean_evaluations_to_best /= count;
        s.mean_seconds_to_best /= count;
        s.success_percent = 100.0 * s.runs_optimal / count;
    }
    if (!times_to_optimum.empty()) {
        std::sort(times_to_optimum.begin(), times_to_optimum.end());
        const std::size_t m = times_to_optimum.size();
        s.median_seconds_to_optimum = m % 2 ? times_to_optimum[m / 2] : (times_to_optimum[m / 2 - 1] + times_to_optimum[m / 2]) / 2;
    }
    s.evaluations_per_second = seconds > 0 ? evaluations / seconds : 0;
    return s;
}

std::vector<PairwiseTest> pairwise_significance(const std::vector<RunRecord>& runs, const std::vector<std::string>& algorithms,
                                                const Objective& objective) {
    std::vector<std::vector<double>> values(algorithms.size());
    for (const auto& r : runs) {
        const auto at = std::find(algorithms.begin(), algorithms.end(), r.algorithm);
        if (at != algorithms.end()) values[static_cast<std::size_t>(at - algorithms.begin())].push_back(r.result.value);
    }
    return pairwise_tests(algorithms, values, objective.sense == Sense::Maximize);
}

double best_over(const std::vector<RunRecord>& runs, const Objective& objective) {
    double best = objective.sense == Sense::Maximize ? -INFINITY : INFINITY;
    for (const auto& r : runs)
        if (r.result.metrics.feasible)
            best = objective.sense == Sense::Maximize ? std::max(best, r.result.value) : std::min(best, r.result.value);
    return best;
}

}  // namespace

SolveResult reference_run(const Problem& pb, const Objective& objective, double seconds) {
    StopCondition stop;
    stop.max_seconds = seconds;
    return run_solver("exact", pb, objective, stop, SolverOptions{});
}

std::optional<double> proven_optimum(const SolveResult& reference) {
    if (reference.status != Status::Optimal) return std::nullopt;
    return reference.value;
}

namespace {

std::optional<double> exact_optimum(const Problem& pb, const Objective& objective, double seconds) {
    return proven_optimum(reference_run(pb, objective, seconds));
}

}  // namespace

void check_compare_params(const CompareConfig& config) {
    for (const auto& kv : config.params) {
        const std::string key = kv.substr(0, kv.find('='));
        if (key.find('.') != std::string::npos) continue;
        bool used = false;
        for (const auto& algo : config.algorithms)
            for (const auto& p : find_solver(algo).params) used = used || p.name == key;
        if (!used) throw RequestError("params", fmt::format("'{}': none of the algorithms has a parameter '{}'", kv, key));
    }
}

CompareReport run_comparison(const Problem& pb, const Objective& objective, const CompareConfig& config,
                             const CompareProgress& progress) {
    check_compare_params(config);
    std::vector<std::pair<std::string, SolverOptions>> jobs;
    for (const auto& algo : config.algorithms) jobs.emplace_back(algo, compare_options(find_solver(algo), config));
    const std::optional<double> optimum = exact_optimum(pb, objective, config.exact_seconds);
    return assemble_comparison(pb.product->name, objective, optimum, run_all(pb, objective, config, jobs, config.runs, progress),
                               config.algorithms);
}

CompareReport assemble_comparison(const std::string& product, const Objective& objective, std::optional<double> optimum,
                                  std::vector<RunRecord> runs, const std::vector<std::string>& algorithms) {
    CompareReport report;
    report.product = product;
    report.objective = objective;
    report.optimum_value = optimum;
    report.runs = std::move(runs);
    report.reference_value = report.optimum_value ? *report.optimum_value : best_over(report.runs, objective);
    report.optimum_source = report.optimum_value ? "exact" : "best found (not proven)";
    for (const auto& algo : algorithms)
        report.summaries.push_back(summarise(algo, report.runs, objective, report.reference_value));
    report.significance = pairwise_significance(report.runs, algorithms, objective);
    return report;
}

std::string format_comparison(const CompareReport& report) {
    std::vector<std::string> header{""};
    for (const auto& s : report.summaries) header.push_back(s.algorithm);
    TextTable t(header);
    auto row = [&](const std::string& name, const std::function<std::string(const AlgorithmSummary&)>& f) {
        std::vector<std::string> r{name};
        for (const auto& s : report.summaries) r.push_back(f(s));
        t.add(r);
    };
    const int runs = report.runs.empty() ? 0 : static_cast<int>(report.runs.size() / std::max<std::size_t>(1, report.summaries.size()));
    row("Best fitness value", [](const auto& s) { return fmt::format("{:.6g}", s.best_value); });
    row(fmt::format("Mean of the average fitness values for {} runs", runs),
        [](const auto& s) { return fmt::format("{:.6g}", s.mean_average_value); });
    row(fmt::format("Mean of the best fitness values for {} runs", runs),
        [](const auto& s) { return fmt::format("{:.6g}", s.mean_best_value); });
    row(fmt::format("Runs out of {} reaching the global best", runs), [](const auto& s) { return std::to_string(s.runs_optimal); });
    row("% of obtaining the optimal sequence", [](const auto& s) { return fmt::format("{:.0f}", s.success_percent); });
    row("Runs ending feasible", [](const auto& s) { return std::to_string(s.runs_feasible); });
    row("Mean evaluations to the best", [](const auto& s) { return fmt::format("{:.0f}", s.mean_evaluations_to_best); });
    row("Mean time to the best (ms)", [](const auto& s) { return fmt::format("{:.3f}", 1e3 * s.mean_seconds_to_best); });
    row("Median time to the optimum (ms)", [](const auto& s) {
        return s.median_seconds_to_optimum < 0 ? std::string("-") : fmt::format("{:.3f}", 1e3 * s.median_seconds_to_optimum);
    });
    row("Evaluations per second", [](const auto& s) { return fmt::format("{:.3g}", s.evaluations_per_second); });
    return fmt::format("product '{}', objective {} ({}), global best {:.6f} ({})\n\n", report.product, report.objective.spec,
                       report.objective.sense == Sense::Maximize ? "maximise" : "minimise", report.reference_value,
                       report.optimum_source) +
           t.render() + (report.significance.empty() ? "" : "\n" + format_pairwise_tests(report.significance));
}

nlohmann::json comparison_to_json(const CompareReport& report, const nlohmann::json& runs) {
    nlohmann::json j;
    j["product"] = report.product;
    j["objective"] = {{"spec", report.objective.spec}, {"formula", report.objective.formula},
                      {"sense", report.objective.sense == Sense::Minimize ? "minimize" : "maximize"}};
    j["global_best"] = report.reference_value;
    j["global_best_source"] = report.optimum_source;
    nlohmann::json summaries = nlohmann::json::array();
    for (const auto& s : report.summaries)
        summaries.push_back({{"algorithm", s.algorithm},
                             {"best_value", s.best_value},
                             {"mean_average_value", s.mean_average_value},
                             {"mean_best_value", s.mean_best_value},
                             {"runs_optimal", s.runs_optimal},
                             {"success_percent", s.success_percent},
                             {"runs_feasible", s.runs_feasible},
                             {"mean_evaluations_to_best", s.mean_evaluations_to_best},
                             {"mean_seconds_to_best", s.mean_seconds_to_best},
                             {"median_seconds_to_optimum", s.median_seconds_to_optimum < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.median_seconds_to_optimum)},
                             {"evaluations_per_second", s.evaluations_per_second}});
    j["summaries"] = summaries;
    j["significance"] = pairwise_tests_to_json(report.significance);
    j["runs"] = runs;
    return j;
}

nlohmann::json comparison_to_json(const Problem& pb, const CompareReport& report, bool with_history) {
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& r : report.runs) runs.push_back(run_record_to_json(pb, report.objective, r, with_history));
    return comparison_to_json(report, runs);
}

nlohmann::json run_record_to_json(const Problem& pb, const Objective& objective, const RunRecord& record, bool with_history) {
    nlohmann::json run = result_to_json(pb, objective, record.algorithm, record.result, with_history);
    run.erase("metrics");
    run.erase("product");
    run.erase("objective");
    run["run"] = record.run;
    run["feasible"] = record.result.metrics.feasible;
    run["population_mean_value"] = record.result.population_mean_value;
    return run;
}

std::vector<SweepRow> run_sweep(const Problem& pb, const Objective& objective, const CompareConfig& config,
                                const std::string& sweep, const CompareProgress& progress) {
    const auto eq = sweep.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == sweep.size())
        throw RequestError("sweep", fmt::format("'{}' must be key=v1,v2,...", sweep));
    const std::string key = sweep.substr(0, eq);
    std::vector<std::string> values;
    std::stringstream in(sweep.substr(eq + 1));
    std::string v;
    while (std::getline(in, v, ',')) values.push_back(v);
    const std::optional<double> optimum = exact_optimum(pb, objective, config.exact_seconds);
    std::vector<std::pair<std::string, std::string>> cells;  // (algo, value)
    std::vector<std::pair<std::string, SolverOptions>> jobs;
    for (const auto& algo : config.algorithms) {
        const SolverInfo& info = find_solver(algo);
        const bool has = std::any_of(info.params.begin(), info.params.end(), [&](const ParamSpec& p) { return p.name == key; });
        if (!has) throw RequestError("sweep", fmt::format("algorithm '{}' has no parameter '{}'", algo, key));
        for (const auto& value : values) {
            SolverOptions o = compare_options(info, config);
            o.params[key] = value;
            resolve_params(info, o);
            jobs.emplace_back(algo, o);
            cells.emplace_back(algo, value);
        }
    }
    const std::vector<RunRecord> records = run_all(pb, objective, config, jobs, config.runs, progress);
    const double reference = optimum ? *optimum : best_over(records, objective);
    std::vector<SweepRow> rows;
    for (std::size_t c = 0; c < cells.size(); ++c) {
        std::vector<RunRecord> mine(records.begin() + static_cast<long>(c) * config.runs,
                                    records.begin() + static_cast<long>(c + 1) * config.runs);
        rows.push_back({cells[c].first, cells[c].second, summarise(cells[c].first, mine, objective, reference)});
    }
    return rows;
}

std::string format_sweep(const std::string& sweep, const Objective& objective, const std::vector<SweepRow>& rows) {
    const std::string key = sweep.substr(0, sweep.find('='));
    TextTable t({"algorithm", key, "Average of the best fitness", "Mean average fitness", "Success %"});
    for (const auto& r : rows)
        t.add({r.algorithm, r.value, fmt::format("{:.4f}", r.summary.mean_best_value),
               fmt::format("{:.4f}", r.summary.mean_average_value), fmt::format("{:.0f}", r.summary.success_percent)});
    return fmt::format("objective {}\n\n", objective.spec) + t.render();
}

nlohmann::json sweep_to_json(const std::string& sweep, const std::vector<SweepRow>& rows) {
    nlohmann::json j;
    j["sweep"] = sweep;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : rows)
        list.push_back({{"algorithm", r.algorithm},
                        {"value", r.value},
                        {"mean_best_value", r.summary.mean_best_value},
                        {"mean_average_value", r.summary.mean_average_value},
                        {"best_value", r.summary.best_value},
                        {"runs_optimal", r.summary.runs_optimal},
                        {"success_percent", r.summary.success_percent}});
    j["rows"] = list;
    return j;
}

}  // namespace asmplan
