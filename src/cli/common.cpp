#include "cli/common.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <cstdlib>
#include <sstream>
#include <unistd.h>

#include "constraints/shell.hpp"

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

std::string objective_spec_for(const std::string& spec, const Problem& pb) {
    if (spec != "auto") return spec;
    return pb.is_shell() ? "song" : "lakshman";
}

std::string join_ids(const std::vector<int>& seq) { return fmt::format("{}", fmt::join(ids_from_sequence(seq), ",")); }

std::string metrics_table(const Problem& pb, const Metrics& m) {
    const bool shell = pb.is_shell();
    TextTable t(shell ? std::vector<std::string>{"step", "part", "name", "direction", "free", "changes", "feasible"}
                      : std::vector<std::string>{"step", "part", "name", "direction", "tool", "operation", "changes",
                                                 "feasible"});
    std::vector<std::string> blocked;
    PartMask assembled = 0;
    for (std::size_t k = 0; k < m.steps.size(); ++k) {
        const StepChoice& s = m.steps[k];
        std::vector<std::string> changes;
        if (s.direction_change) changes.push_back("direction");
        if (s.tool_change) changes.push_back("tool");
        if (s.operation_change) changes.push_back("operation");
        std::string feasible = s.feasible ? "yes" : "no";
        if (s.missing_predecessors) feasible += fmt::format(" ({} missing)", s.missing_predecessors);
        const int index = s.part - 1;
        if (shell) {
            if (!s.feasible) blocked.push_back(fmt::format("step {}: part {} {}", k + 1, s.part,
                                                           explain_blocked(pb, index, assembled)));
            assembled |= bit_of(index);
            t.add({std::to_string(k + 1), std::to_string(s.part), pb.product->part(s.part).name,
                   shell_direction_notation(pb, index, direction_bit(s.direction), k == 0),
                   shell_direction_notation(pb, index, s.free_directions, k == 0),
                   fmt::format("{}", fmt::join(changes, "+")), feasible});
            continue;
        }
        t.add({std::to_string(k + 1), std::to_string(s.part), pb.product->part(s.part).name,
               std::string(to_string(s.direction)),
               s.tool >= 0 ? pb.tool_names[static_cast<std::size_t>(s.tool)] : "-", pb.product->part(s.part).operation,
               fmt::format("{}", fmt::join(changes, "+")), feasible});
    }
    std::string out = t.render();
    if (!blocked.empty()) out += fmt::format("\n{}\n", fmt::join(blocked, "\n"));
    out += fmt::format(
        "\ndirection changes {}, tool changes {}, operation changes {}, stability index {}, base first {}, "
        "violations {}, feasible prefix {}/{}, separations {}{}, {}\n",
        m.direction_changes, m.tool_changes, m.operation_changes, m.stability_index, m.base_first ? "yes" : "no",
        m.violations, m.feasible_prefix, m.n, m.separations, pb.has_transition ? fmt::format(", travel {:.4g}", m.travel) : "",
        m.feasible ? "feasible" : "INFEASIBLE");
    if (shell) out += fmt::format("redirections D {}, separations G {} (seeds/002 eq. 5)\n", m.direction_changes, m.separations);
    return out;
}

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

Product select_tools_for(const Product& product, const ResourceCatalogue& catalogue, const std::string& rules, double mu,
                         bool allow_unassigned, SelectionResult* out) {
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

Workcell workcell_for(const Product& product, const std::string& path, const ProductSource& source) {
    if (!path.empty()) return read_workcell_file(path);
    if (!source.db.empty()) {
        ProductStore store(source.db, true);
        if (auto cell = store.load_workcell(source.name)) return *cell;
    }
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

SavedPlan saved_plan(const ProductSource& source, const Problem& pb, const Objective& objective, const std::string& algo,
                     const SolveResult& r, nlohmann::json options) {
    SavedPlan plan;
    plan.product = source.name;
    plan.algorithm = algo;
    plan.objective = objective.spec;
    plan.seed = r.seed;
    plan.options = std::move(options);
    plan.sequence = ids_from_sequence(r.best);
    plan.value = r.value;
    plan.status = std::string(to_string(r.status));
    plan.metrics = metrics_to_json(pb, r.metrics);
    plan.seconds = r.seconds;
    return plan;
}

}  // namespace asmplan::cli
