// db and select-tools: the database and the knowledge-based resource selection.
#include "cli/commands.hpp"

#include "constraints/shell.hpp"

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
    } else if (which == "import-workcell") {
        const Workcell cell = read_workcell_file(a.input);
        store.save_workcell(a.name, cell);
        out << fmt::format("{}: workcell '{}' stored for '{}'\n", a.file, cell.name, a.name);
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
            const Problem pb = compile_problem(p);
            for (const Part& part : p.parts) {
                std::vector<std::string> dirs;
                for (Direction d : part.directions) dirs.emplace_back(to_string(d));
                std::string shown = dirs.empty() ? "any" : fmt::format("{}", fmt::join(dirs, " "));
                if (pb.is_shell())
                    shown = fmt::format("±Y ({})", to_string(pb.shell_role[static_cast<std::size_t>(part.id - 1)]));
                t.add({std::to_string(part.id), part.name, std::string(to_string(part.type)), std::to_string(part.count),
                       part.base ? "yes" : "", fmt::format("{}", fmt::join(part.tools, " | ")), shown, part.operation});
            }
            out << t.render();
            if (!p.subassemblies.empty()) {
                std::vector<std::string> subs;
                for (const Subassembly& sub : p.subassemblies)
                    subs.push_back(fmt::format("{}({}){}", sub.name, fmt::join(sub.parts, ","),
                                               sub.kind == SubassemblyKind::Unspecified ? "" : " " + std::string(to_string(sub.kind))));
                out << fmt::format("\nsubassemblies: {}\n", fmt::join(subs, ", "));
            }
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

}  // namespace asmplan::cli
