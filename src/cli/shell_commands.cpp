// SPDX-License-Identifier: Apache-2.0
// subassemblies, relations: the enclosed-shell views of a product (Song et al. 2014).
#include "cli/common.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>

#include "planning/shell_views.hpp"
#include "util/errors.hpp"

namespace asmplan::cli {

namespace {

std::string group_text(const Subassembly& s) { return fmt::format("{}({})", s.name, fmt::join(s.parts, ", ")); }

int subassemblies(const ProductSource& source, bool as_json, const std::string& write, std::ostream& out) {
    const Product product = read_product(source);
    const SubassemblyReport report = subassembly_report(product);
    if (!write.empty()) write_product(write, with_identified(product, report));
    if (as_json) {
        nlohmann::json j = to_json(report);
        if (!write.empty()) j["written"] = write;
        out << j.dump(2) << "\n";
        return exit_ok;
    }
    const SubassemblyIdentification& found = report.found;
    std::vector<std::string> axial, radial;
    for (const auto& s : found.subassemblies)
        (s.kind == SubassemblyKind::Radial ? radial : axial).push_back(group_text(s));
    out << fmt::format("product '{}': foundation part {} ({}; {})\n", product.name, found.foundation,
                       product.part(found.foundation).name, found.foundation_rule);
    out << fmt::format("axial subassemblies:  {}\n", fmt::join(axial, ", "));
    out << fmt::format("radial subassemblies: {}\n", fmt::join(radial, ", "));
    if (!write.empty()) out << fmt::format("wrote {}: the product with these subassemblies, for planning\n", write);
    if (report.given.empty()) {
        out << "the product gives no subassemblies; planning uses these\n";
        return exit_ok;
    }
    if (report.difference.same()) {
        out << "the product's own list is the same; planning uses the product's list\n";
        return exit_ok;
    }
    std::vector<std::string> a, b;
    for (const auto& s : report.difference.only_given) a.push_back(group_text(s) + " " + std::string(to_string(s.kind)));
    for (const auto& s : report.difference.only_identified) b.push_back(group_text(s) + " " + std::string(to_string(s.kind)));
    out << fmt::format("differences from the product's list (which planning uses):\n  only in the product: {}\n"
                       "  only identified:     {}\n",
                       fmt::join(a, ", "), fmt::join(b, ", "));
    return exit_ok;
}

int relations(const ProductSource& source, bool built, bool as_json, std::ostream& out) {
    const RelationReport report = relation_report(read_product(source), built);
    if (as_json) {
        out << to_json(report).dump(2) << "\n";
        return exit_ok;
    }
    out << fmt::format("product '{}': assembly relation matrix r_ij = a_ij l_ij n_ij ({})\n", report.product,
                       report.from_model ? "built from the interference, the subassemblies and the component codes" : "as given");
    out << relation_table_text(report);
    if (report.given) {
        if (report.differences.empty()) {
            out << "the given matrix equals the one built from the model\n";
        } else {
            std::vector<std::string> lines;
            for (const auto& d : report.differences)
                lines.push_back(fmt::format("r({},{}) given \"{}\", model \"{}\"", d.i, d.j, d.given, d.model));
            out << fmt::format("{} cells of the given matrix differ from the model's:\n  {}\n", lines.size(), fmt::join(lines, "\n  "));
        }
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
