// SPDX-License-Identifier: Apache-2.0
// select-tools and db: the resource rules and the product database.
#include "cli/common.hpp"

#include <fmt/format.h>

#include <optional>
#include <fmt/ranges.h>

#include <memory>

#include "planning/shell_views.hpp"
#include "util/file.hpp"
#include "util/errors.hpp"
#include "util/text_table.hpp"

namespace asmplan::cli {

using nlohmann::json;

namespace {

struct SelectArgs {
    ProductSource source;
    std::string catalogue, write;
    ToolSelectionRequest request;  // allow_unassigned: exit 0 with unassigned parts
    bool write_db = false, json = false;
};

struct DbArgs {
    std::string file, input, name, out;  // input: a JSON file to import
    bool replace = false, add_tools = false, drop_plans = false, json = false;
};

int select(const SelectArgs& a, std::ostream& out, std::ostream& err) {
    const Product product = read_product(a.source);
    const ResourceCatalogue catalogue = find_catalogue(a.source, a.catalogue);
    // Unassigned parts are reported below, with the table; the exit code follows from them.
    ToolSelectionRequest request = a.request;
    request.allow_unassigned = true;
    const ToolSelection chosen = select_tools(product, catalogue, request);
    const SelectionResult& selection = chosen.selection;
    const Product& selected = chosen.product;
    if (a.json) {
        out << to_json(chosen).dump(2) << "\n";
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
    if (const std::string note = selection.undescribed_note(); !note.empty()) err << "asmplan: warning: " << note << "\n";
    if (!selection.all_assigned()) {
        err << "asmplan: " << selection.unassigned_report();
        if (!a.request.allow_unassigned) return exit_no_plan;
    }
    if (!a.write.empty()) {
        write_product(a.write, selected);
        out << fmt::format("wrote {}\n", a.write);
    }
    if (a.write_db) {
        if (a.source.db.empty()) throw UsageError("--write-db needs --db FILE --product NAME");
        store_selected_tools(a.source.db, a.source.name, chosen, catalogue);
        out << fmt::format("updated the tools of '{}' in {}\n", a.source.name, a.source.db);
    }
    return exit_ok;
}

int db(const DbArgs& a, const std::string& which, std::ostream& out) {
    if (which == "init") {
        create_database(a.file);
        out << fmt::format("{}: created (schema version {})\n", a.file, store_schema_version);
        return exit_ok;
    }
    if (which == "copy") {
        const StoreCopyCounts n = copy_database(a.file, a.input);
        out << fmt::format("copied {} products, {} resources, {} workcells and {} saved plans\n", n.products, n.resources,
                           n.workcells, n.plans);
        return exit_ok;
    }
    // Reading subcommands open the database read-only, so a read-only file can be listed.
    if (which == "import") {
        // A STEP assembly is imported first (planning/sources.hpp); its provenance says how.
        ImportOptions options;
        options.replace = a.replace;
        options.drop_plans = a.drop_plans;
        options.add_tools = a.add_tools;
        const Product product = import_product_file(a.file, a.input, options);
        out << fmt::format("{}: imported '{}' ({} parts)\n", a.file, product.name, product.size());
    } else if (which == "import-workcell") {
        const Workcell cell = import_workcell_file(a.file, a.name, a.input);
        out << fmt::format("{}: workcell '{}' stored for '{}'\n", a.file, cell.name, a.name);
    } else if (which == "import-resources") {
        const std::size_t count = import_resources_file(a.file, a.input, a.replace);
        out << fmt::format("{}: imported {} resources\n", a.file, count);
    } else if (which == "export") {
        const std::string text = product_document(load_stored_product(a.file, a.name)).dump(2) + "\n";
        if (a.out.empty()) out << text;
        else write_text_file_atomic(a.out, text);
    } else if (which == "list") {
        const auto products = list_products(a.file);
        if (a.json) {
            out << to_json(products).dump(2) << "\n";
        } else {
            TextTable t({"product", "parts", "plans", "description"});
            for (const auto& p : products) t.add({p.name, std::to_string(p.parts), std::to_string(p.plans), p.description});
            out << t.render();
        }
    } else if (which == "show") {
        const Product p = load_stored_product(a.file, a.name);
        if (a.json) {
            out << product_document(p).dump(2) << "\n";
        } else {
            out << fmt::format("product '{}': {}\n\n", p.name, p.description);
            TextTable t({"part", "name", "type", "count", "base", "tools", "directions", "operation"});
            const Problem pb = compile_problem(p);
            for (const Part& part : p.parts) {
                std::vector<std::string> dirs;
                for (Direction d : part.directions) dirs.emplace_back(to_string(d));
                std::string shown = dirs.empty() ? "any" : fmt::format("{}", fmt::join(dirs, " "));
                if (pb.is_shell())
                    shown = fmt::format("±Y ({})", shell_role_name(pb, part.id - 1));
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
        const auto plans = list_plans(a.file, a.name);
        if (a.json) {
            out << to_json(plans).dump(2) << "\n";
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

}  // namespace

void add_select_tools_command(CLI::App& app, CommandTable& table, Context& context) {
    auto a = std::make_shared<SelectArgs>();
    auto* cmd = app.add_subcommand("select-tools", "Choose a gripper or tool for every part with the CLIPS rules");
    add_product_options(cmd, a->source);
    cmd->add_option("--catalogue", a->catalogue,
                    "resource catalogue JSON (default: the database's resources, else data/resources/catalogue.json)");
    cmd->add_option("--rules", a->request.rules, "rule file (default rules/resource-selection.clp)");
    cmd->add_option("--mu", a->request.mu, describe_mu())->check(positive_validator());
    cmd->add_option("--write", a->write, "write the product with the selected tools to this JSON file");
    cmd->add_flag("--write-db", a->write_db, "store the selected tools in the database given by --db");
    cmd->add_flag("--allow-unassigned", a->request.allow_unassigned, "exit 0 even if a part has no fitting resource");
    cmd->add_flag("--json", a->json, "machine-readable output");
    cmd->footer("Example: asmplan select-tools data/products/punching_machine.json --catalogue data/resources/catalogue.json");
    table.add(cmd, [a, &context] { return select(*a, context.out, context.err); });
}

std::vector<std::string> database_option_as_file(std::vector<std::string> args) {
    // `db SUB --db FILE ...` is `db SUB FILE ...`: the other commands take the database as
    // --db, so a user's habit works here too.
    if (args.size() < 2 || args[0] != "db") return args;
    std::optional<std::string> file;
    std::vector<std::string> rest;
    for (std::size_t k = 2; k < args.size(); ++k) {
        if (args[k] == "--db" && k + 1 < args.size() && !file) {
            file = args[++k];
        } else if (args[k].rfind("--db=", 0) == 0 && !file) {
            file = args[k].substr(5);
        } else {
            rest.push_back(args[k]);
        }
    }
    if (!file) return args;
    std::vector<std::string> out{args[0], args[1], *file};
    out.insert(out.end(), rest.begin(), rest.end());
    return out;
}

void add_db_command(CLI::App& app, CommandTable& table, Context& context) {
    auto a = std::make_shared<DbArgs>();
    auto* cmd = app.add_subcommand("db", "The product and resource database (an SQLite file, or PostgreSQL)");
    cmd->require_subcommand(1);
    cmd->footer(
        "Every subcommand takes the database first, or as --db FILE like the other commands; a database is an SQLite\n"
        "file, or a PostgreSQL server's as postgresql://[user@][host][:port]/dbname[?options] (docs/database.md).\n"
        "Example: asmplan db init plant.db && asmplan db import plant.db data/products/motor_drive.json --add-tools");
    auto add = [&](const std::string& name, const std::string& help, const std::string& example) {
        auto* sub = cmd->add_subcommand(name, help);
        sub->footer("Example: " + example);
        table.add(sub, [a, name, &context] { return db(*a, name, context.out); });
        return sub;
    };
    auto* init = add("init", "Create a new database", "asmplan db init plant.db");
    init->add_option("FILE", a->file, "database file, or postgresql:// URI of an empty database")->required();
    auto* copy = add("copy", "Copy every product, resource, workcell and saved plan into a new database",
                     "asmplan db copy plant.db postgresql://planner@db.plant.example/asmplan");
    copy->add_option("FROM", a->file, "the database to copy")->required();
    copy->add_option("TO", a->input, "the new database (made with db init), empty")->required();
    auto* import = add("import", "Import a product JSON file (one transaction)",
                       "asmplan db import plant.db data/products/motor_drive.json --add-tools");
    import->add_option("FILE", a->file, "database file")->required();
    import->add_option("PRODUCT", a->input, "product JSON file")->required();
    import->add_flag("--replace", a->replace, "replace a product of the same name (its workcell and saved plans are kept)");
    import->add_flag("--drop-plans", a->drop_plans, "with --replace: delete saved plans that no longer fit the product");
    import->add_flag("--add-tools", a->add_tools, "register unknown tool names as bare resources");
    auto* resources = add("import-resources", "Import a resource catalogue (grippers and tools)",
                          "asmplan db import-resources plant.db data/resources/catalogue.json");
    resources->add_option("FILE", a->file, "database file")->required();
    resources->add_option("CATALOGUE", a->input, "resource catalogue JSON file")->required();
    resources->add_flag("--replace", a->replace, "update resources of the same name");
    auto* workcell = add("import-workcell", "Store the workcell layout a product is planned in",
                         "asmplan db import-workcell plant.db punching_machine data/workcells/punching_machine.json");
    workcell->add_option("FILE", a->file, "database file")->required();
    workcell->add_option("NAME", a->name, "product name")->required();
    workcell->add_option("WORKCELL", a->input, "workcell JSON file")->required();
    auto* exported = add("export", "Write a product as JSON (stdout, or --out)", "asmplan db export plant.db motor_drive --out motor_drive.json");
    exported->add_option("FILE", a->file, "database file")->required();
    exported->add_option("NAME", a->name, "product name")->required();
    exported->add_option("--out,-o", a->out, "output file (written atomically)");
    auto* list = add("list", "List the products", "asmplan db list build/asmplan.db");
    list->add_option("FILE", a->file, "database file")->required();
    list->add_flag("--json", a->json, "machine-readable output");
    auto* show = add("show", "Show one product's parts, tools and directions", "asmplan db show build/asmplan.db punching_machine");
    show->add_option("FILE", a->file, "database file")->required();
    show->add_option("NAME", a->name, "product name")->required();
    show->add_flag("--json", a->json, "machine-readable output");
    auto* plans = add("plans", "List and compare the saved plans of a product", "asmplan db plans build/asmplan.db punching_machine");
    plans->add_option("FILE", a->file, "database file")->required();
    plans->add_option("NAME", a->name, "product name")->required();
    plans->add_flag("--json", a->json, "machine-readable output");
}

}  // namespace asmplan::cli
