// subassemblies, relations: the enclosed-shell views of a product (Song et al. 2014).
#include "cli/common.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <memory>

#include "constraints/relation_matrix.hpp"
#include "constraints/shell.hpp"
#include "constraints/subassembly_identification.hpp"
#include "io/product_json.hpp"
#include "util/errors.hpp"
#include "util/text_table.hpp"

namespace asmplan::cli {

using nlohmann::json;

namespace {

const ShellModel& require_shell(const Product& product, const std::string& command) {
    if (!product.shell)
        throw UsageError(fmt::format("{}: product '{}' has no shell model (the 'shell' section of "
                                     "docs/shell-products.md); `{}` works on enclosed-shell products",
                                     product.source, product.name, command));
    return *product.shell;
}

std::string group_text(const Subassembly& s) { return fmt::format("{}({})", s.name, fmt::join(s.parts, ", ")); }

json group_json(const Subassembly& s) {
    return {{"name", s.name}, {"kind", std::string(to_string(s.kind))}, {"parts", s.parts}};
}

int subassemblies(const ProductSource& source, bool as_json, const std::string& write, std::ostream& out) {
    const Product product = read_product(source);
    require_shell(product, "subassemblies");
    const SubassemblyIdentification found = identify_subassemblies(product);
    if (!write.empty()) write_product_file(write, with_identified_subassemblies(product, found));
    const SubassemblyDifference diff = compare_subassemblies(product.subassemblies, found.subassemblies);
    if (as_json) {
        json j;
        j["product"] = product.name;
        j["foundation"] = found.foundation;
        j["foundation_rule"] = found.foundation_rule;
        j["identified"] = json::array();
        for (const auto& s : found.subassemblies) j["identified"].push_back(group_json(s));
        if (!product.subassemblies.empty()) {
            j["given"] = json::array();
            for (const auto& s : product.subassemblies) j["given"].push_back(group_json(s));
            j["only_identified"] = json::array();
            for (const auto& s : diff.only_identified) j["only_identified"].push_back(group_json(s));
            j["only_given"] = json::array();
            for (const auto& s : diff.only_given) j["only_given"].push_back(group_json(s));
        }
        if (!write.empty()) j["written"] = write;
        out << j.dump(2) << "\n";
        return exit_ok;
    }
    std::vector<std::string> axial, radial;
    for (const auto& s : found.subassemblies)
        (s.kind == SubassemblyKind::Radial ? radial : axial).push_back(group_text(s));
    out << fmt::format("product '{}': foundation part {} ({}; {})\n", product.name, found.foundation,
                       product.part(found.foundation).name, found.foundation_rule);
    out << fmt::format("axial subassemblies:  {}\n", fmt::join(axial, ", "));
    out << fmt::format("radial subassemblies: {}\n", fmt::join(radial, ", "));
    if (!write.empty()) out << fmt::format("wrote {}: the product with these subassemblies, for planning\n", write);
    if (product.subassemblies.empty()) {
        out << "the product gives no subassemblies; planning uses these\n";
        return exit_ok;
    }
    if (diff.same()) {
        out << "the product's own list is the same; planning uses the product's list\n";
        return exit_ok;
    }
    std::vector<std::string> a, b;
    for (const auto& s : diff.only_given) a.push_back(group_text(s) + " " + std::string(to_string(s.kind)));
    for (const auto& s : diff.only_identified) b.push_back(group_text(s) + " " + std::string(to_string(s.kind)));
    out << fmt::format("differences from the product's list (which planning uses):\n  only in the product: {}\n"
                       "  only identified:     {}\n",
                       fmt::join(a, ", "), fmt::join(b, ", "));
    return exit_ok;
}

int relations(const ProductSource& source, bool built, bool as_json, std::ostream& out) {
    const Product product = read_product(source);
    const ShellModel& shell = require_shell(product, "relations");
    Product for_building = product;
    for_building.shell->relation_matrix.clear();
    const Problem built_pb = compile_problem(for_building);
    const RelationMatrix& from_model = built_pb.relation;
    const bool given = !shell.relation_matrix.empty();
    const RelationMatrix& shown = built || !given ? from_model : shell.relation_matrix;
    std::vector<std::string> differences;
    json diff_json = json::array();
    if (given)
        for (std::size_t i = 0; i < shown.size(); ++i)
            for (std::size_t j = 0; j < shown.size(); ++j)
                if (!(shell.relation_matrix[i][j] == from_model[i][j])) {
                    differences.push_back(fmt::format("r({},{}) given \"{}\", model \"{}\"", i + 1, j + 1,
                                                      format_relation_cell(shell.relation_matrix[i][j]),
                                                      format_relation_cell(from_model[i][j])));
                    diff_json.push_back({{"i", i + 1},
                                         {"j", j + 1},
                                         {"given", format_relation_cell(shell.relation_matrix[i][j])},
                                         {"model", format_relation_cell(from_model[i][j])}});
                }
    if (as_json) {
        json rows = json::array();
        for (const auto& row : shown) {
            json cells = json::array();
            for (const auto& c : row) cells.push_back(format_relation_cell(c));
            rows.push_back(cells);
        }
        out << json{{"product", product.name},
                    {"matrix", built || !given ? "model" : "given"},
                    {"relation_matrix", rows},
                    {"differences", diff_json}}
                   .dump(2)
            << "\n";
        return exit_ok;
    }
    out << fmt::format("product '{}': assembly relation matrix r_ij = a_ij l_ij n_ij ({})\n", product.name,
                       built || !given ? "built from the interference, the subassemblies and the component codes"
                                       : "as given");
    out << format_relation_table(shown);
    if (given) {
        if (differences.empty()) out << "the given matrix equals the one built from the model\n";
        else
            out << fmt::format("{} cells of the given matrix differ from the model's:\n  {}\n", differences.size(),
                               fmt::join(differences, "\n  "));
    }
    return exit_ok;
}

}  // namespace

void add_subassemblies_command(CLI::App& app, CommandTable& table, Context& context) {
    struct Args {
        ProductSource source;
        bool json = false;
        std::string write;
    };
    auto a = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("subassemblies",
                                   "Identify the axial and radial subassemblies of an enclosed-shell product (Song et al. 2014)");
    add_product_options(cmd, a->source);
    cmd->add_flag("--json", a->json, "machine-readable output");
    cmd->add_option("--write", a->write, "write the product with the identified subassemblies (replacing its own) to this JSON file");
    cmd->footer("Example: asmplan subassemblies data/products/rocker_arm.json");
    table.add(cmd, [a, &context] { return subassemblies(a->source, a->json, a->write, context.out); });
}

void add_relations_command(CLI::App& app, CommandTable& table, Context& context) {
    struct Args {
        ProductSource source;
        bool built = false, json = false;
    };
    auto a = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("relations", "The assembly relation matrix of an enclosed-shell product");
    add_product_options(cmd, a->source);
    cmd->add_flag("--built", a->built, "show the matrix built from the model, not the given one");
    cmd->add_flag("--json", a->json, "machine-readable output");
    cmd->footer("Example: asmplan relations data/products/rocker_arm.json --built");
    table.add(cmd, [a, &context] { return relations(a->source, a->built, a->json, context.out); });
}

}  // namespace asmplan::cli
