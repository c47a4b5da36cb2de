// SPDX-License-Identifier: Apache-2.0
#include "planning/shell_views.hpp"

#include <fmt/format.h>

#include "constraints/relation_matrix.hpp"
#include "constraints/shell.hpp"
#include "util/errors.hpp"

namespace asmplan {

const ShellModel& require_shell(const Product& product, const std::string& command) {
    if (!product.shell)
        throw UsageError(fmt::format("{}: product '{}' has no shell model (the 'shell' section of "
                                     "docs/shell-products.md); `{}` works on enclosed-shell products",
                                     product.source, product.name, command));
    return *product.shell;
}

SubassemblyReport subassembly_report(const Product& product) {
    require_shell(product, "subassemblies");
    SubassemblyReport r;
    r.product = product.name;
    r.found = identify_subassemblies(product);
    r.given = product.subassemblies;
    r.difference = compare_subassemblies(product.subassemblies, r.found.subassemblies);
    return r;
}

Product with_identified(const Product& product, const SubassemblyReport& report) {
    return with_identified_subassemblies(product, report.found);
}

namespace {

nlohmann::json groups_json(const std::vector<Subassembly>& groups) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& s : groups) list.push_back({{"name", s.name}, {"kind", std::string(to_string(s.kind))}, {"parts", s.parts}});
    return list;
}

}  // namespace

nlohmann::json to_json(const SubassemblyReport& r) {
    nlohmann::json j;
    j["product"] = r.product;
    j["foundation"] = r.found.foundation;
    j["foundation_rule"] = r.found.foundation_rule;
    j["identified"] = groups_json(r.found.subassemblies);
    if (!r.given.empty()) {
        j["given"] = groups_json(r.given);
        j["only_identified"] = groups_json(r.difference.only_identified);
        j["only_given"] = groups_json(r.difference.only_given);
    }
    return j;
}

RelationReport relation_report(const Product& product, bool built) {
    const ShellModel& shell = require_shell(product, "relations");
    Product for_building = product;
    for_building.shell->relation_matrix.clear();
    const RelationMatrix from_model = compile_problem(for_building).relation;
    RelationReport r;
    r.product = product.name;
    r.given = !shell.relation_matrix.empty();
    r.from_model = built || !r.given;
    r.shown = r.from_model ? from_model : shell.relation_matrix;
    if (r.given)
        for (std::size_t i = 0; i < from_model.size(); ++i)
            for (std::size_t j = 0; j < from_model.size(); ++j)
                if (!(shell.relation_matrix[i][j] == from_model[i][j]))
                    r.differences.push_back({static_cast<int>(i + 1), static_cast<int>(j + 1),
                                             format_relation_cell(shell.relation_matrix[i][j]), format_relation_cell(from_model[i][j])});
    return r;
}

nlohmann::json to_json(const RelationReport& r) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& row : r.shown) {
        nlohmann::json cells = nlohmann::json::array();
        for (const auto& c : row) cells.push_back(format_relation_cell(c));
        rows.push_back(cells);
    }
    nlohmann::json differences = nlohmann::json::array();
    for (const auto& d : r.differences) differences.push_back({{"i", d.i}, {"j", d.j}, {"given", d.given}, {"model", d.model}});
    return {{"product", r.product}, {"matrix", r.from_model ? "model" : "given"}, {"relation_matrix", rows}, {"differences", differences}};
}

std::string relation_table_text(const RelationReport& report) { return format_relation_table(report.shown); }

std::string step_direction_notation(const Problem& problem, const StepChoice& step, bool first_step) {
    return shell_direction_notation(problem, step.part - 1, direction_bit(step.direction), first_step);
}

std::string step_free_notation(const Problem& problem, const StepChoice& step, bool first_step) {
    return shell_direction_notation(problem, step.part - 1, step.free_directions, first_step);
}

std::string shell_role_name(const Problem& problem, int part_index) {
    return std::string(to_string(problem.shell_role[static_cast<std::size_t>(part_index)]));
}

std::string explain_blocked_step(const Problem& problem, const StepChoice& step, const PartSet& assembled) {
    return explain_blocked(problem, step.part - 1, assembled);
}

}  // namespace asmplan
