#include "cli/cli.hpp"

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

namespace asmplan {

namespace {

using nlohmann::json;

// A loaded product and its compiled problem; the problem points into the product.
struct Loaded {
    Product product;
    Problem problem;
};

// Where a product comes from: a JSON file, or a database and a product name.
struct ProductSource {
    std::string path;
    std::string db;
    std::string name;
};

void add_product_options(CLI::App* cmd, ProductSource& source) {
    cmd->add_option("PRODUCT", source.path, "product JSON file (or use --db and --product)");
    cmd->add_option("--db", source.db, "product database (SQLite) instead of a JSON file");
    cmd->add_option("--product", source.name, "product name in the database given by --db");
}

Product read_source(const ProductSource& source) {
    const bool from_db = !source.db.empty() || !source.name.empty();
    if (from_db && !source.path.empty())
        throw UsageError("give either a PRODUCT file or --db FILE --product NAME, not both");
    if (from_db) {
        if (source.db.empty() || source.name.empty()) throw UsageError("--db and --product go together");
        ProductStore store(source.db, true);
        return store.load_product(source.name);
    }
    if (source.path.empty()) throw UsageError("no product given: pass a PRODUCT file, or --db FILE --product NAME");
    return read_product_file(source.path);
}

std::unique_ptr<Loaded> load(const ProductSource& source) {
    auto l = std::make_unique<Loaded>();
    l->product = read_source(source);
    l->problem = compile_problem(l->product);
    const FeasibilityReport feasible = find_feasible_sequence(l->problem);
    if (!feasible.witness) throw ValidationError(fmt::format("{}: {}", l->product.source, feasible.reason));
    return l;
}

std::vector<int> parse_sequence(const std::string& text) {
    std::vector<int> ids;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        try {
            std::size_t used = 0;
            ids.push_back(std::stoi(item, &used));
            if (used != item.size()) throw std::invalid_argument(item);
        } catch (const std::exception&) {
            throw UsageError(fmt::format("--sequence: '{}' is not a part id", item));
        }
    }
    return ids;
}

std::string join_ids(const std::vector<int>& seq) { return fmt::format("{}", fmt::join(ids_from_sequence(seq), ",")); }

std::string metrics_table(const Problem& pb, const Metrics& m) {
    TextTable t({"step", "part", "name", "direction", "tool", "operation", "changes", "feasible"});
    for (std::size_t k = 0; k < m.steps.size(); ++k) {
        const StepChoice& s = m.steps[k];
        std::vector<std::string> changes;
        if (s.direction_change) changes.push_back("direction");
        if (s.tool_change) changes.push_back("tool");
        if (s.operation_change) changes.push_back("operation");
        std::string feasible = s.feasible ? "yes" : "no";
        if (s.missing_predecessors) feasible += fmt::format(" ({} missing)", s.missing_predecessors);
        t.add({std::to_string(k + 1), std::to_string(s.part), pb.product->part(s.part).name,
               std::string(to_string(s.direction)),
               s.tool >= 0 ? pb.tool_names[static_cast<std::size_t>(s.tool)] : "-", pb.product->part(s.part).operation,
               fmt::format("{}", fmt::join(changes, "+")), feasible});
    }
    std::string out = t.render();
    out += fmt::format(
        "\ndirection changes {}, tool changes {}, operation changes {}, stability index {}, base first {}, "
        "violations {}, feasible prefix {}/{}, separations {}{}, {}\n",
        m.direction_changes, m.tool_changes, m.operation_changes, m.stability_index, m.base_first ? "yes" : "no",
        m.violations, m.feasible_prefix, m.n, m.separations, pb.has_transition ? fmt::format(", travel {:.4g}", m.travel) : "",
        m.feasible ? "feasible" : "INFEASIBLE");
    return out;
}

int cmd_check(const ProductSource& source, bool as_json, std::ostream& out) {
    Product product = read_source(source);
    const std::string path = product.source;
    const ValidationReport report = validate(product);
    const Problem pb = compile_problem(product);
    const FeasibilityReport feasible = find_feasible_sequence(pb);
    int edges = 0;
    for (const auto& row : product.precedence)
        for (int v : row) edges += v;
    if (as_json) {
        json j;
        j["file"] = path;
        j["product"] = product.name;
        j["parts"] = product.size();
        j["precedence_relations"] = edges;
        j["interference"] = pb.has_interference;
        j["tools"] = pb.tool_names;
        j["feasible"] = feasible.witness.has_value();
        if (feasible.witness) j["witness"] = ids_from_sequence(*feasible.witness);
        else j["reason"] = feasible.reason;
        json issues = json::array();
        for (const auto& i : report.issues)
            issues.push_back({{"severity", i.severity == ValidationIssue::Severity::Error ? "error" : "warning"},
                              {"field", i.field},
                              {"message", i.message}});
        j["issues"] = issues;
        out << j.dump(2) << "\n";
    } else {
        out << fmt::format("{}: product '{}', {} parts, {} precedence relations, {} tools, {}\n", path, product.name,
                           product.size(), edges, pb.tool_names.size(),
                           pb.has_interference ? "interference matrices given" : "precedence only");
        out << report.format(path);
        if (feasible.witness) out << fmt::format("ok: a feasible sequence exists, e.g. {}\n", join_ids(*feasible.witness));
        else out << fmt::format("{}: error: {}\n", path, feasible.reason);
    }
    return feasible.witness ? exit_ok : exit_bad_input;
}

int cmd_eval(const ProductSource& path, const std::string& sequence_text, const std::vector<std::string>& objectives,
             bool as_json, std::ostream& out) {
    const auto loaded = load(path);
    const Problem& pb = loaded->problem;
    const std::vector<int> seq = sequence_from_ids(pb, parse_sequence(sequence_text));
    const Metrics m = evaluate(pb, seq, true);
    std::vector<std::string> specs = objectives;
    if (specs.empty())
        for (const auto& p : objective_presets()) specs.push_back(p.id);
    json values = json::array();
    TextTable t({"objective", "value", "sense", "formula"});
    for (const auto& spec : specs) {
        const Objective o = make_objective(spec, pb);
        const double v = o.value(m);
        values.push_back({{"id", o.id}, {"spec", o.spec}, {"value", v}, {"formula", o.formula},
                          {"sense", o.sense == Sense::Minimize ? "minimize" : "maximize"}});
        t.add({o.spec, fmt::format("{:.6f}", v), o.sense == Sense::Minimize ? "min" : "max", o.formula});
    }
    if (as_json) {
        json j;
        j["product"] = loaded->product.name;
        j["sequence"] = ids_from_sequence(seq);
        j["metrics"] = metrics_to_json(pb, m);
        j["objectives"] = values;
        out << j.dump(2) << "\n";
    } else {
        out << fmt::format("product '{}', sequence {}\n\n", loaded->product.name, join_ids(seq));
        out << metrics_table(pb, m) << "\n" << t.render();
    }
    return exit_ok;
}

struct SelectArgs {
    ProductSource source;
    std::string catalogue, rules, write;
    double mu = 0.3;
    bool write_db = false, allow_unassigned = false, json = false;
};

ResourceCatalogue catalogue_for(const ProductSource& source, const std::string& catalogue) {
    if (!catalogue.empty()) return read_catalogue_file(catalogue);
    if (!source.db.empty()) {
        ProductStore store(source.db, true);
        ResourceCatalogue c = store.load_resources();
        // Bare resources (names only, from --add-tools) carry nothing the rules can match.
        std::erase_if(c.resources, [](const Resource& r) { return r.type.empty(); });
        if (!c.resources.empty()) return c;
    }
    return read_catalogue_file(default_data_dir() + "/resources/catalogue.json");
}

// Runs the rules; returns the product with the selected tools, or throws NoPlan when a part has
// no resource and that is not allowed.
struct NoPlan : std::runtime_error {
    using std::runtime_error::runtime_error;
};

Product select_tools_for(const Product& product, const ResourceCatalogue& catalogue, const std::string& rules, double mu,
                         bool allow_unassigned, SelectionResult* out = nullptr) {
    SelectionOptions options;
    options.rules_path = rules;
    options.mu = mu;
    const SelectionResult selection = select_resources(product, catalogue, options);
    if (out) *out = selection;
    if (!selection.all_assigned() && !allow_unassigned)
        throw NoPlan(fmt::format("{}: resource selection failed (use --allow-unassigned to plan anyway):\n{}", product.source,
                                 selection.unassigned_report()));
    return apply_selection(product, selection);
}

int cmd_select(const SelectArgs& a, std::ostream& out, std::ostream& err) {
    const Product product = read_source(a.source);
    const ResourceCatalogue catalogue = catalogue_for(a.source, a.catalogue);
    SelectionResult selection;
    Product selected;
    try {
        selected = select_tools_for(product, catalogue, a.rules, a.mu, a.allow_unassigned, &selection);
    } catch (const NoPlan&) {
        selected = apply_selection(product, selection);
    }
    if (a.json) {
        json parts = json::array();
        for (const auto& sel : selection.parts) {
            json candidates = json::array();
            for (const auto& c : sel.candidates)
                candidates.push_back({{"resource", c.resource}, {"rule", c.rule}, {"preference", c.preference}});
            parts.push_back({{"part", sel.part},
                             {"name", sel.name},
                             {"chosen", sel.candidates.empty() ? json(nullptr) : json(sel.candidates.front().resource)},
                             {"candidates", candidates},
                             {"rejections", sel.rejections}});
        }
        out << json{{"product", product.name}, {"catalogue", catalogue.source}, {"all_assigned", selection.all_assigned()},
                    {"parts", parts}}
                   .dump(2)
            << "\n";
    } else {
        TextTable t({"part", "name", "chosen", "rule", "other candidates"});
        for (const auto& sel : selection.parts) {
            std::vector<std::string> others;
            for (std::size_t k = 1; k < sel.candidates.size(); ++k) others.push_back(sel.candidates[k].resource);
            t.add({std::to_string(sel.part), sel.name, sel.candidates.empty() ? "NONE" : sel.candidates.front().resource,
                   sel.candidates.empty() ? "-" : sel.candidates.front().rule, fmt::format("{}", fmt::join(others, ", "))});
        }
        out << fmt::format("product '{}', catalogue {}\n\n", product.name, catalogue.source) << t.render();
    }
    if (!selection.all_assigned()) {
        err << "asmplan: " << selection.unassigned_report();
        if (!a.allow_unassigned) return exit_no_plan;
    }
    if (!a.write.empty()) {
        write_product_file(a.write, selected);
        out << fmt::format("wrote {}\n", a.write);
    }
    if (a.write_db) {
        if (a.source.db.empty()) throw UsageError("--write-db needs --db FILE --product NAME");
        ProductStore store(a.source.db, true);
        // The chosen resources must exist in the database with their attributes.
        ResourceCatalogue used;
        for (const auto& sel : selection.parts)
            for (const auto& c : sel.candidates)
                if (const Resource* r = catalogue.find(c.resource); r && !used.find(r->name)) used.resources.push_back(*r);
        store.import_resources(used, true);
        std::vector<std::vector<std::string>> tools;
        for (const Part& p : selected.parts) tools.push_back(p.tools);
        store.set_part_tools(a.source.name, tools);
        out << fmt::format("updated the tools of '{}' in {}\n", a.source.name, a.source.db);
    }
    return exit_ok;
}

struct SolveArgs {
    ProductSource source;
    std::string algo = "exact", objective = "lakshman", preset;
    std::vector<std::string> params;
    std::uint64_t seed = 1;
    int threads = 1;
    int list = 0;
    double seconds = 0;
    std::uint64_t evaluations = 0, iterations = 0;
    bool json = false, history = false, save = false;
    bool select_tools = false, allow_unassigned = false;
    std::string catalogue, rules;
};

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

int cmd_solve(const SolveArgs& a, std::ostream& out, std::ostream& err, bool show_progress) {
    if (a.save && a.source.db.empty()) throw UsageError("--save needs --db FILE --product NAME");
    auto loaded = load(a.source);
    if (a.select_tools) {
        loaded->product = select_tools_for(loaded->product, catalogue_for(a.source, a.catalogue), a.rules, 0.3,
                                           a.allow_unassigned);
        loaded->problem = compile_problem(loaded->product);
    }
    const Problem& pb = loaded->problem;
    const Objective objective = make_objective(a.objective, pb);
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
        SavedPlan plan;
        plan.product = a.source.name;
        plan.algorithm = a.algo;
        plan.objective = objective.spec;
        plan.seed = r.seed;
        plan.options = {{"preset", a.preset}, {"params", a.params}, {"time_limit", a.seconds},
                        {"max_evaluations", a.evaluations}, {"max_iterations", a.iterations}};
        plan.sequence = ids_from_sequence(r.best);
        plan.value = r.value;
        plan.status = std::string(to_string(r.status));
        plan.metrics = metrics_to_json(pb, r.metrics);
        plan.seconds = r.seconds;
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

struct CompareArgs {
    ProductSource source;
    std::string algos = "cs,ihs,ga", objective = "lakshman", preset, sweep;
    std::vector<std::string> params;
    int runs = 30, threads = 1;
    std::uint64_t seed = 1;
    double seconds = 0;
    std::uint64_t evaluations = 0;
    bool json = false, history = false;
};

int cmd_compare(const CompareArgs& a, std::ostream& out, std::ostream& err, bool show_progress) {
    const auto loaded = load(a.source);
    const Problem& pb = loaded->problem;
    const Objective objective = make_objective(a.objective, pb);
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

struct DbArgs {
    std::string file, input, name, out;
    bool replace = false, add_tools = false, json = false;
};

int cmd_db(const DbArgs& a, CLI::App* db, std::ostream& out) {
    const std::string which = db->get_subcommands().front()->get_name();
    if (which == "init") {
        ProductStore::init(a.file);
        out << fmt::format("{}: created (schema version {})\n", a.file, store_schema_version);
        return exit_ok;
    }
    ProductStore store(a.file, true);
    if (which == "import") {
        Product product = read_product_file(a.input);
        const Problem pb = compile_problem(product);
        const FeasibilityReport feasible = find_feasible_sequence(pb);
        if (!feasible.witness) throw ValidationError(fmt::format("{}: {}", a.input, feasible.reason));
        ImportOptions options;
        options.replace = a.replace;
        options.add_tools = a.add_tools;
        store.import_product(product, options);
        out << fmt::format("{}: imported '{}' ({} parts)\n", a.file, product.name, product.size());
    } else if (which == "import-resources") {
        const ResourceCatalogue c = read_catalogue_file(a.input);
        store.import_resources(c, a.replace);
        out << fmt::format("{}: imported {} resources\n", a.file, c.resources.size());
    } else if (which == "export") {
        const std::string text = product_to_json(store.load_product(a.name)).dump(2) + "\n";
        if (a.out.empty()) out << text;
        else write_text_file_atomic(a.out, text);
    } else if (which == "list") {
        const auto products = store.list_products();
        if (a.json) {
            json list = json::array();
            for (const auto& p : products)
                list.push_back({{"name", p.name}, {"description", p.description}, {"parts", p.parts}, {"plans", p.plans}});
            out << list.dump(2) << "\n";
        } else {
            TextTable t({"product", "parts", "plans", "description"});
            for (const auto& p : products) t.add({p.name, std::to_string(p.parts), std::to_string(p.plans), p.description});
            out << t.render();
        }
    } else if (which == "show") {
        const Product p = store.load_product(a.name);
        if (a.json) {
            out << product_to_json(p).dump(2) << "\n";
        } else {
            out << fmt::format("product '{}': {}\n\n", p.name, p.description);
            TextTable t({"part", "name", "type", "count", "base", "tools", "directions", "operation"});
            for (const Part& part : p.parts) {
                std::vector<std::string> dirs;
                for (Direction d : part.directions) dirs.emplace_back(to_string(d));
                t.add({std::to_string(part.id), part.name, std::string(to_string(part.type)), std::to_string(part.count),
                       part.base ? "yes" : "", fmt::format("{}", fmt::join(part.tools, " | ")),
                       dirs.empty() ? "any" : fmt::format("{}", fmt::join(dirs, " ")), part.operation});
            }
            out << t.render();
        }
    } else if (which == "plans") {
        const auto plans = store.list_plans(a.name);
        if (a.json) {
            json list = json::array();
            for (const auto& p : plans)
                list.push_back({{"id", p.id}, {"created", p.created}, {"algorithm", p.algorithm}, {"objective", p.objective},
                                {"seed", p.seed}, {"options", p.options}, {"sequence", p.sequence}, {"value", p.value},
                                {"status", p.status}, {"metrics", p.metrics}, {"seconds", p.seconds}});
            out << list.dump(2) << "\n";
        } else {
            TextTable t({"plan", "created", "algorithm", "objective", "seed", "value", "dir.", "tools", "status", "sequence"});
            for (const auto& p : plans)
                t.add({std::to_string(p.id), p.created, p.algorithm, p.objective, std::to_string(p.seed),
                       fmt::format("{:.6g}", p.value), p.metrics.value("direction_changes", json(0)).dump(),
                       p.metrics.value("tool_changes", json(0)).dump(), p.status, fmt::format("{}", fmt::join(p.sequence, ","))});
            out << t.render();
        }
    }
    return exit_ok;
}

struct ProgramArgs {
    ProductSource source;
    std::string sequence, plan_file, workcell, dialect = "inform", out_dir, check, date, rules;
    bool json = false;
};

Workcell workcell_for(const Product& product, const std::string& path) {
    if (!path.empty()) return read_workcell_file(path);
    const std::string bundled = default_data_dir() + "/workcells/" + product.name + ".json";
    if (!std::filesystem::exists(bundled))
        throw UsageError(fmt::format("no workcell for product '{}': pass --workcell FILE (docs/workcell.md)", product.name));
    return read_workcell_file(bundled);
}

std::vector<int> sequence_argument(const std::string& sequence, const std::string& plan_file) {
    if (!sequence.empty() && !plan_file.empty()) throw UsageError("give --sequence or --plan, not both");
    if (!sequence.empty()) return parse_sequence(sequence);
    if (plan_file.empty()) throw UsageError("no sequence: pass --sequence 1,2,... or --plan FILE (the JSON of `solve --json`)");
    const json doc = parse_json_text(read_text_file(plan_file), plan_file);
    if (!doc.is_object() || !doc.contains("sequence") || !doc["sequence"].is_array())
        throw ValidationError(fmt::format("{}: sequence: required array of part ids is missing", plan_file));
    std::vector<int> ids;
    for (const auto& v : doc["sequence"]) {
        if (!v.is_number_integer()) throw ValidationError(fmt::format("{}: sequence: {} is not a part id", plan_file, v.dump()));
        ids.push_back(v.get<int>());
    }
    return ids;
}

std::string now_for_jobs() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    localtime_r(&t, &tm);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y/%m/%d %H:%M", &tm);
    return buffer;
}

// Everything after the sequence: task plan, motions, program files, cycle time.
struct Pipeline {
    TaskPlan tasks;
    MotionProgram motions;
    std::vector<ProgramFile> files;
    CycleTime cycle;
};

Pipeline run_pipeline(const Problem& pb, const std::vector<int>& seq, const Workcell& cell, const std::string& dialect,
                      const std::string& date, const std::string& rules) {
    Pipeline p;
    const Metrics m = evaluate(pb, seq, true);
    if (!m.feasible) throw ValidationError(fmt::format("{}: the sequence is not feasible ({} violations)", pb.product->source, m.violations));
    p.tasks = plan_tasks(pb, seq, m, cell, rules);
    p.motions = build_motions(p.tasks, cell);
    p.files = make_program_writer(dialect)->write(p.motions, cell, date.empty() ? now_for_jobs() : date);
    p.cycle = estimate_cycle_time(p.motions, cell);
    return p;
}

void write_files(const std::string& dir, const std::vector<ProgramFile>& files, std::ostream& out) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw IoError(fmt::format("{}: cannot create the directory: {}", dir, ec.message()));
    for (const auto& f : files) {
        write_text_file_atomic((std::filesystem::path(dir) / f.name).string(), f.content);
        out << fmt::format("wrote {}\n", (std::filesystem::path(dir) / f.name).string());
    }
}

int cmd_taskplan(const ProgramArgs& a, std::ostream& out) {
    const auto loaded = load(a.source);
    const Problem& pb = loaded->problem;
    const std::vector<int> seq = sequence_from_ids(pb, sequence_argument(a.sequence, a.plan_file));
    const Workcell cell = workcell_for(loaded->product, a.workcell);
    const Metrics m = evaluate(pb, seq, true);
    if (!m.feasible) throw ValidationError(fmt::format("{}: the sequence is not feasible ({} violations)", loaded->product.source, m.violations));
    const TaskPlan plan = plan_tasks(pb, seq, m, cell, a.rules);
    if (!a.out_dir.empty()) write_text_file_atomic(a.out_dir, task_plan_to_json(plan).dump(2) + "\n");
    if (a.json) out << task_plan_to_json(plan).dump(2) << "\n";
    else
        out << fmt::format("product '{}', sequence {}: {} tasks, {} tool changes, {} reorientations\n\n", plan.product,
                           join_ids(seq), plan.tasks.size(), plan.count("tool-change"),
                           plan.count("reorient-fixture") + plan.count("reorient-wrist"))
            << task_plan_table(plan);
    return exit_ok;
}

int cmd_program(const ProgramArgs& a, std::ostream& out) {
    if (!a.check.empty()) {
        const JbiJob job = read_jbi_file(a.check);
        out << fmt::format("{}: ok: job {}, {} robot and {} station positions, {} instructions, calls {}\n", a.check, job.name,
                           job.robot_positions, job.station_positions, job.instructions.size(), fmt::join(job.calls, ","));
        return exit_ok;
    }
    const auto loaded = load(a.source);
    const Problem& pb = loaded->problem;
    const std::vector<int> seq = sequence_from_ids(pb, sequence_argument(a.sequence, a.plan_file));
    const Workcell cell = workcell_for(loaded->product, a.workcell);
    const Pipeline p = run_pipeline(pb, seq, cell, a.dialect, a.date, a.rules);
    if (a.out_dir.empty()) throw UsageError("--out DIR is required to write the program");
    write_files(a.out_dir, p.files, out);
    if (a.json) out << cycle_time_to_json(p.cycle).dump(2) << "\n";
    else out << cycle_time_report(p.cycle);
    return exit_ok;
}

struct PlanArgs {
    ProductSource source;
    std::string algo = "exact", objective = "lakshman", workcell, dialect = "inform", out_dir, catalogue, date;
    std::uint64_t seed = 1;
    bool select_tools = false, allow_unassigned = false, json = false, save = false;
};

int cmd_plan(const PlanArgs& a, std::ostream& out) {
    if (a.save && a.source.db.empty()) throw UsageError("--save needs --db FILE --product NAME");
    auto loaded = load(a.source);
    std::string tools_note = "tools as given in the product";
    if (a.select_tools) {
        loaded->product = select_tools_for(loaded->product, catalogue_for(a.source, a.catalogue), "", 0.3, a.allow_unassigned);
        loaded->problem = compile_problem(loaded->product);
        tools_note = "tools selected by rules/resource-selection.clp";
    }
    const Problem& pb = loaded->problem;
    const Objective objective = make_objective(a.objective, pb);
    SolverOptions options;
    options.seed = a.seed;
    const SolveResult r = run_solver(a.algo, pb, objective, StopCondition{}, options);
    if (r.best.empty() || !r.metrics.feasible) {
        out << "no feasible sequence found\n";
        return exit_no_plan;
    }
    const Workcell cell = workcell_for(loaded->product, a.workcell);
    const Pipeline p = run_pipeline(pb, r.best, cell, a.dialect, a.date, "");
    if (!a.out_dir.empty()) {
        std::ostringstream silent;
        write_files(a.out_dir, p.files, a.json ? silent : out);
        write_text_file_atomic((std::filesystem::path(a.out_dir) / "taskplan.json").string(), task_plan_to_json(p.tasks).dump(2) + "\n");
    }
    if (a.save) {
        ProductStore store(a.source.db, true);
        SavedPlan plan;
        plan.product = a.source.name;
        plan.algorithm = a.algo;
        plan.objective = objective.spec;
        plan.seed = r.seed;
        plan.options = {{"select_tools", a.select_tools}, {"dialect", a.dialect}, {"cycle_time_s", p.cycle.total}};
        plan.sequence = ids_from_sequence(r.best);
        plan.value = r.value;
        plan.status = std::string(to_string(r.status));
        plan.metrics = metrics_to_json(pb, r.metrics);
        plan.seconds = r.seconds;
        plan.program = p.files.front().content;
        store.save_plan(plan);
    }
    if (a.json) {
        json j = result_to_json(pb, objective, a.algo, r, false);
        j["tasks"] = task_plan_to_json(p.tasks)["tasks"];
        j["cycle_time"] = cycle_time_to_json(p.cycle);
        json files = json::array();
        for (const auto& f : p.files) files.push_back(f.name);
        j["program_files"] = files;
        j["dialect"] = a.dialect;
        out << j.dump(2) << "\n";
        return exit_ok;
    }
    out << fmt::format("product '{}' ({} parts), {}\n", loaded->product.name, pb.n, tools_note);
    out << fmt::format("sequence ({}, {}, {}): {}\n", a.algo, objective.spec, to_string(r.status), join_ids(r.best));
    out << fmt::format("  direction changes {}, tool changes {}, stability index {}\n", r.metrics.direction_changes,
                       r.metrics.tool_changes, r.metrics.stability_index);
    out << fmt::format("task plan: {} tasks, {} tool changes, {} fixture reorientations\n", p.tasks.tasks.size(),
                       p.tasks.count("tool-change"), p.tasks.count("reorient-fixture") + p.tasks.count("reorient-wrist"));
    out << fmt::format("robot program ({}): {} file(s), main job {}\n", a.dialect, p.files.size(), p.files.front().name);
    out << cycle_time_report(p.cycle);
    return exit_ok;
}

struct ReportArgs {
    ProductSource source;
    std::string plan_file, compare_file, objective, workcell, out_file, format = "svg", kind = "precedence", layout = "auto";
};

int cmd_report(const ReportArgs& a, std::ostream& out) {
    if (a.out_file.empty()) throw UsageError("--out FILE is required");
    const auto loaded = load(a.source);
    const Problem& pb = loaded->problem;
    ReportInput in;
    in.product = &loaded->product;
    in.problem = &pb;
    std::string spec = a.objective;
    if (!a.compare_file.empty()) {
        in.comparison = parse_json_text(read_text_file(a.compare_file), a.compare_file);
        if (!in.comparison->contains("summaries") || !in.comparison->contains("runs"))
            throw ValidationError(fmt::format("{}: not the output of `asmplan compare --json` (summaries, runs missing)", a.compare_file));
        if (spec.empty() && (*in.comparison)["objective"].contains("spec")) spec = (*in.comparison)["objective"]["spec"];
    }
    if (!a.plan_file.empty()) {
        in.sequence = sequence_from_ids(pb, sequence_argument("", a.plan_file));
        const json plan = parse_json_text(read_text_file(a.plan_file), a.plan_file);
        if (spec.empty() && plan.contains("objective") && plan["objective"].is_object() && plan["objective"].contains("spec"))
            spec = plan["objective"]["spec"];
    }
    if (spec.empty()) spec = "lakshman";
    in.objective = make_objective(spec, pb);
    if (!in.sequence && !in.comparison) {
        const SolveResult r = run_solver("exact", pb, *in.objective, StopCondition{}, SolverOptions{});
        if (!r.best.empty()) in.sequence = r.best;
    }
    try {
        in.workcell = workcell_for(loaded->product, a.workcell);
    } catch (const UsageError&) {
        // No layout for this product: the report leaves out the task plan and cycle time.
    }
    write_text_file_atomic(a.out_file, html_report(in));
    out << fmt::format("wrote {}\n", a.out_file);
    return exit_ok;
}

bool graphviz_available() { return std::system("command -v dot >/dev/null 2>&1") == 0; }

std::string run_graphviz(const std::string& dot) {
    const auto dir = std::filesystem::temp_directory_path();
    const std::string in = (dir / fmt::format("asmplan_{}.dot", ::getpid())).string();
    const std::string svg = in + ".svg";
    write_text_file_atomic(in, dot);
    const int rc = std::system(fmt::format("dot -Tsvg '{}' -o '{}' 2>/dev/null", in, svg).c_str());
    std::string text;
    if (rc == 0) text = read_text_file(svg);
    std::filesystem::remove(in);
    std::filesystem::remove(svg);
    if (rc != 0) throw IoError("graphviz `dot` failed on the generated graph");
    return text;
}

int cmd_graph(const ReportArgs& a, std::ostream& out) {
    const auto loaded = load(a.source);
    GraphKind kind;
    if (a.kind == "precedence") kind = GraphKind::Precedence;
    else if (a.kind == "liaison") kind = GraphKind::Liaison;
    else throw UsageError(fmt::format("--kind '{}' must be precedence or liaison", a.kind));
    if (kind == GraphKind::Liaison && loaded->product.contact.empty())
        throw ValidationError(fmt::format("{}: contact: the product has no contact (liaison) matrix", loaded->product.source));
    std::string text;
    if (a.format == "dot") {
        text = graph_dot(loaded->product, loaded->problem, kind);
    } else if (a.format == "svg") {
        const bool use_dot = a.layout == "graphviz" || (a.layout == "auto" && graphviz_available());
        if (a.layout == "graphviz" && !graphviz_available()) throw UsageError("--layout graphviz: `dot` is not installed (Debian package graphviz)");
        if (a.layout != "auto" && a.layout != "graphviz" && a.layout != "builtin")
            throw UsageError(fmt::format("--layout '{}' must be auto, graphviz or builtin", a.layout));
        text = use_dot ? run_graphviz(graph_dot(loaded->product, loaded->problem, kind))
                       : graph_svg(loaded->product, loaded->problem, kind);
    } else {
        throw UsageError(fmt::format("--format '{}' must be dot or svg", a.format));
    }
    if (a.out_file.empty()) out << text;
    else {
        write_text_file_atomic(a.out_file, text);
        out << fmt::format("wrote {}\n", a.out_file);
    }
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

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool terminal) {
    CLI::App app{"asmplan: robotic assembly planning — tools, sequences, robot programs"};
    app.name("asmplan");
    app.require_subcommand(1);
    app.footer("Exit codes: 0 ok, 1 no feasible plan, 2 bad input or usage.");

    bool json_out = false;
    bool quiet = false;
    app.add_flag("--quiet,-q", quiet, "no progress output");

    auto* check = app.add_subcommand("check", "Validate a product file and report what it holds");
    ProductSource source;
    add_product_options(check, source);
    check->add_flag("--json", json_out, "machine-readable output");
    check->footer("Example: asmplan check data/products/motor_drive.json");

    std::string sequence;
    std::vector<std::string> objectives;
    auto* eval = app.add_subcommand("eval", "Evaluate one sequence: counts, choices, every objective");
    add_product_options(eval, source);
    eval->add_option("--sequence,-s", sequence, "comma-separated part ids, e.g. 1,2,3")->required();
    eval->add_option("--objective,-o", objectives, "objective spec (repeatable; default: all presets)");
    eval->add_flag("--json", json_out, "machine-readable output");
    eval->footer("Example: asmplan eval data/products/motor_drive.json --sequence 1,5,3,2,11,7,8,4,9,12,6,10");

    SolveArgs solve_args;
    auto* solve = app.add_subcommand("solve", "Find the best sequence with an algorithm");
    add_product_options(solve, solve_args.source);
    solve->add_flag("--save", solve_args.save, "save the plan in the database given by --db");
    solve->add_flag("--select-tools", solve_args.select_tools, "choose grippers and tools with the CLIPS rules first");
    solve->add_option("--catalogue", solve_args.catalogue, "resource catalogue for --select-tools");
    solve->add_option("--rules", solve_args.rules, "rule file for --select-tools (default rules/resource-selection.clp)");
    solve->add_flag("--allow-unassigned", solve_args.allow_unassigned, "plan even if a part has no fitting resource");
    solve->add_option("--algo,-a", solve_args.algo, "algorithm id (see `asmplan algorithms`)")->capture_default_str();
    solve->add_option("--objective,-o", solve_args.objective, "objective spec NAME[:key=value,...]")
        ->capture_default_str();
    solve->add_option("--param,-p", solve_args.params, "algorithm parameter key=value (repeatable)");
    solve->add_option("--preset", solve_args.preset, "named parameter preset, e.g. paper");
    solve->add_option("--seed", solve_args.seed, "random seed")->capture_default_str();
    solve->add_option("--threads", solve_args.threads, "worker threads")->check(CLI::Range(1, 256));
    solve->add_option("--list", solve_args.list, "exact: list up to N optimal sequences")->check(CLI::Range(0, 1000000));
    solve->add_option("--time-limit", solve_args.seconds, "stop after this many seconds (0: none)")
        ->check(CLI::NonNegativeNumber);
    solve->add_option("--max-evaluations", solve_args.evaluations, "stop after this many evaluations (0: none)");
    solve->add_option("--max-iterations", solve_args.iterations, "stop after this many iterations (0: none)");
    solve->add_flag("--history", solve_args.history, "include the convergence history in --json output");
    solve->add_flag("--json", solve_args.json, "machine-readable output");
    solve->footer("Example: asmplan solve data/products/punching_machine.json --algo exact --objective lakshman --list 5");

    CompareArgs compare_args;
    auto* compare = app.add_subcommand("compare", "Run several algorithms many times: the table of seeds/000 Table 2");
    add_product_options(compare, compare_args.source);
    compare->add_option("--algos", compare_args.algos, "comma-separated algorithm ids")->capture_default_str();
    compare->add_option("--objective,-o", compare_args.objective, "objective spec NAME[:key=value,...]")
        ->capture_default_str();
    compare->add_option("--runs", compare_args.runs, "independent runs per algorithm")->capture_default_str()->check(CLI::Range(1, 1000000));
    compare->add_option("--seed", compare_args.seed, "seed of run 0; run r uses seed + r")->capture_default_str();
    compare->add_option("--threads", compare_args.threads, "worker threads (results do not depend on it)")
        ->check(CLI::Range(1, 256));
    compare->add_option("--param,-p", compare_args.params, "key=value for every algorithm that has it, or algo.key=value");
    compare->add_option("--preset", compare_args.preset, "preset for every algorithm that has it, e.g. paper");
    compare->add_option("--sweep", compare_args.sweep, "key=v1,v2,...: a parameter sweep (seeds/000 Table 1)");
    compare->add_option("--time-limit", compare_args.seconds, "per run, seconds (0: none)")->check(CLI::NonNegativeNumber);
    compare->add_option("--max-evaluations", compare_args.evaluations, "per run (0: none)");
    compare->add_flag("--history", compare_args.history, "include convergence histories in --json output");
    compare->add_flag("--json", compare_args.json, "machine-readable output with every run");
    compare->footer("Example: asmplan compare data/products/punching_machine.json --algos cs,ihs,ga --runs 30 --threads 2");

    SelectArgs select_args;
    auto* select = app.add_subcommand("select-tools", "Choose a gripper or tool for every part with the CLIPS rules");
    add_product_options(select, select_args.source);
    select->add_option("--catalogue", select_args.catalogue,
                       "resource catalogue JSON (default: the database's resources, else data/resources/catalogue.json)");
    select->add_option("--rules", select_args.rules, "rule file (default rules/resource-selection.clp)");
    select->add_option("--mu", select_args.mu, "friction coefficient in m*g/(2*mu)")->capture_default_str()->check(CLI::PositiveNumber);
    select->add_option("--write", select_args.write, "write the product with the selected tools to this JSON file");
    select->add_flag("--write-db", select_args.write_db, "store the selected tools in the database given by --db");
    select->add_flag("--allow-unassigned", select_args.allow_unassigned, "exit 0 even if a part has no fitting resource");
    select->add_flag("--json", select_args.json, "machine-readable output");
    select->footer("Example: asmplan select-tools data/products/punching_machine.json --catalogue data/resources/catalogue.json");

    ProgramArgs taskplan_args;
    auto* taskplan = app.add_subcommand("taskplan", "The task-level plan of a sequence (rules/task-planning.clp)");
    add_product_options(taskplan, taskplan_args.source);
    taskplan->add_option("--sequence,-s", taskplan_args.sequence, "comma-separated part ids");
    taskplan->add_option("--plan", taskplan_args.plan_file, "a JSON file with a sequence (e.g. from solve --json)");
    taskplan->add_option("--workcell", taskplan_args.workcell, "workcell JSON (default data/workcells/PRODUCT.json)");
    taskplan->add_option("--rules", taskplan_args.rules, "task-planning rule file");
    taskplan->add_option("--out", taskplan_args.out_dir, "write the task plan JSON to this file");
    taskplan->add_flag("--json", taskplan_args.json, "machine-readable output");
    taskplan->footer("Example: asmplan taskplan data/products/fourteen_component.json --sequence 1,2,3,4,5,6,7,8,9,10,11,12,13,14");

    ProgramArgs program_args;
    auto* program = app.add_subcommand("program", "Write the robot program of a sequence, or check a .JBI job");
    add_product_options(program, program_args.source);
    program->add_option("--sequence,-s", program_args.sequence, "comma-separated part ids");
    program->add_option("--plan", program_args.plan_file, "a JSON file with a sequence (e.g. from solve --json)");
    program->add_option("--workcell", program_args.workcell, "workcell JSON (default data/workcells/PRODUCT.json)");
    program->add_option("--dialect", program_args.dialect, "inform or urscript")->capture_default_str();
    program->add_option("--out", program_args.out_dir, "directory for the program files");
    program->add_option("--date", program_args.date, "the ///DATE to write (default: now)");
    program->add_option("--rules", program_args.rules, "task-planning rule file");
    program->add_option("--check", program_args.check, "validate an INFORM .JBI file instead");
    program->add_flag("--json", program_args.json, "machine-readable cycle time");
    program->footer("Example: asmplan program data/products/punching_machine.json --plan plan.json --dialect inform --out jobs/");

    PlanArgs plan_args;
    auto* plan = app.add_subcommand("plan", "The whole pipeline: tools, sequence, task plan, robot program, cycle time");
    add_product_options(plan, plan_args.source);
    plan->add_option("--algo,-a", plan_args.algo, "sequencing algorithm")->capture_default_str();
    plan->add_option("--objective,-o", plan_args.objective, "objective spec")->capture_default_str();
    plan->add_option("--seed", plan_args.seed, "random seed")->capture_default_str();
    plan->add_flag("--select-tools", plan_args.select_tools, "choose grippers and tools with the CLIPS rules first");
    plan->add_option("--catalogue", plan_args.catalogue, "resource catalogue for --select-tools");
    plan->add_flag("--allow-unassigned", plan_args.allow_unassigned, "plan even if a part has no fitting resource");
    plan->add_option("--workcell", plan_args.workcell, "workcell JSON (default data/workcells/PRODUCT.json)");
    plan->add_option("--dialect", plan_args.dialect, "inform or urscript")->capture_default_str();
    plan->add_option("--out", plan_args.out_dir, "directory for the program files and taskplan.json");
    plan->add_option("--date", plan_args.date, "the ///DATE to write (default: now)");
    plan->add_flag("--save", plan_args.save, "save the plan (with its program) in the database given by --db");
    plan->add_flag("--json", plan_args.json, "machine-readable output");
    plan->footer("Example: asmplan plan --db build/asmplan.db --product punching_machine --select-tools --out jobs/");

    ReportArgs report_args;
    auto* report = app.add_subcommand("report", "A self-contained HTML report: product, graph, plan, cycle time, comparison");
    add_product_options(report, report_args.source);
    report->add_option("--plan", report_args.plan_file, "a JSON file with a sequence (solve --json or plan --json)");
    report->add_option("--compare", report_args.compare_file, "the JSON of `compare --json --history`");
    report->add_option("--objective,-o", report_args.objective, "objective spec (default: the plan's or comparison's)");
    report->add_option("--workcell", report_args.workcell, "workcell JSON for the task plan and cycle time");
    report->add_option("--out", report_args.out_file, "the HTML file to write")->required();
    report->footer("Example: asmplan report data/products/punching_machine.json --plan plan.json --out report.html");

    ReportArgs graph_args;
    auto* graph = app.add_subcommand("graph", "The precedence or liaison graph as Graphviz DOT or SVG");
    add_product_options(graph, graph_args.source);
    graph->add_option("--format", graph_args.format, "dot or svg")->capture_default_str();
    graph->add_option("--kind", graph_args.kind, "precedence or liaison")->capture_default_str();
    graph->add_option("--layout", graph_args.layout, "svg layout: auto (Graphviz if installed), graphviz or builtin")->capture_default_str();
    graph->add_option("--out", graph_args.out_file, "file to write (default: stdout)");
    graph->footer("Example: asmplan graph data/products/motor_drive.json --format svg --out motor.svg");

    DbArgs db_args;
    auto* db = app.add_subcommand("db", "The product and resource database (SQLite)");
    db->require_subcommand(1);
    db->footer("Example: asmplan db init plant.db && asmplan db import plant.db data/products/motor_drive.json --add-tools");
    auto* db_init = db->add_subcommand("init", "Create a new database");
    db_init->footer("Example: asmplan db init plant.db");
    db_init->add_option("FILE", db_args.file, "database file")->required();
    auto* db_import = db->add_subcommand("import", "Import a product JSON file (one transaction)");
    db_import->footer("Example: asmplan db import plant.db data/products/motor_drive.json --add-tools");
    db_import->add_option("FILE", db_args.file, "database file")->required();
    db_import->add_option("PRODUCT", db_args.input, "product JSON file")->required();
    db_import->add_flag("--replace", db_args.replace, "replace a product of the same name");
    db_import->add_flag("--add-tools", db_args.add_tools, "register unknown tool names as bare resources");
    auto* db_resources = db->add_subcommand("import-resources", "Import a resource catalogue (grippers and tools)");
    db_resources->footer("Example: asmplan db import-resources plant.db data/resources/catalogue.json");
    db_resources->add_option("FILE", db_args.file, "database file")->required();
    db_resources->add_option("CATALOGUE", db_args.input, "resource catalogue JSON file")->required();
    db_resources->add_flag("--replace", db_args.replace, "update resources of the same name");
    auto* db_export = db->add_subcommand("export", "Write a product as JSON (stdout, or --out)");
    db_export->footer("Example: asmplan db export plant.db motor_drive --out motor_drive.json");
    db_export->add_option("FILE", db_args.file, "database file")->required();
    db_export->add_option("NAME", db_args.name, "product name")->required();
    db_export->add_option("--out", db_args.out, "output file (written atomically)");
    auto* db_list = db->add_subcommand("list", "List the products");
    db_list->footer("Example: asmplan db list build/asmplan.db");
    db_list->add_option("FILE", db_args.file, "database file")->required();
    db_list->add_flag("--json", db_args.json, "machine-readable output");
    auto* db_show = db->add_subcommand("show", "Show one product's parts, tools and directions");
    db_show->footer("Example: asmplan db show build/asmplan.db punching_machine");
    db_show->add_option("FILE", db_args.file, "database file")->required();
    db_show->add_option("NAME", db_args.name, "product name")->required();
    db_show->add_flag("--json", db_args.json, "machine-readable output");
    auto* db_plans = db->add_subcommand("plans", "List and compare the saved plans of a product");
    db_plans->footer("Example: asmplan db plans build/asmplan.db punching_machine");
    db_plans->add_option("FILE", db_args.file, "database file")->required();
    db_plans->add_option("NAME", db_args.name, "product name")->required();
    db_plans->add_flag("--json", db_args.json, "machine-readable output");

    auto* algorithms = app.add_subcommand("algorithms", "List the algorithms, their parameters and papers");
    algorithms->add_flag("--json", json_out, "machine-readable output");
    algorithms->footer("Example: asmplan algorithms --json");
    auto* objectives_cmd = app.add_subcommand("objectives", "List the objective presets and their parameters");
    objectives_cmd->add_flag("--json", json_out, "machine-readable output");
    objectives_cmd->footer("Example: asmplan objectives");

    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        out << app.help(app.get_subcommands().empty() ? "" : app.get_subcommands().front()->get_name());
        return exit_ok;
    } catch (const CLI::CallForAllHelp&) {
        out << app.help("", CLI::AppFormatMode::All);
        return exit_ok;
    } catch (const CLI::ParseError& e) {
        err << "asmplan: " << e.what() << "\n";
        if (!app.get_subcommands().empty()) err << "Run 'asmplan " << app.get_subcommands().front()->get_name() << " --help' for usage.\n";
        else err << "Run 'asmplan --help' for usage.\n";
        return exit_bad_input;
    }
    try {
        if (check->parsed()) return cmd_check(source, json_out, out);
        if (eval->parsed()) return cmd_eval(source, sequence, objectives, json_out, out);
        if (db->parsed()) return cmd_db(db_args, db, out);
        if (select->parsed()) return cmd_select(select_args, out, err);
        if (taskplan->parsed()) return cmd_taskplan(taskplan_args, out);
        if (program->parsed()) return cmd_program(program_args, out);
        if (plan->parsed()) return cmd_plan(plan_args, out);
        if (report->parsed()) return cmd_report(report_args, out);
        if (graph->parsed()) return cmd_graph(graph_args, out);
        if (solve->parsed()) return cmd_solve(solve_args, out, err, terminal && !quiet);
        if (compare->parsed()) return cmd_compare(compare_args, out, err, terminal && !quiet);
        if (algorithms->parsed()) return cmd_algorithms(json_out, out);
        if (objectives_cmd->parsed()) return cmd_objectives(json_out, out);
    } catch (const InputError& e) {
        err << "asmplan: " << e.what() << "\n";
        return exit_bad_input;
    } catch (const NoPlan& e) {
        err << "asmplan: " << e.what();
        return exit_no_plan;
    }
    return exit_bad_input;
}

}  // namespace asmplan
