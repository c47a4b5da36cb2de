// SPDX-License-Identifier: Apache-2.0
#include "planning/listings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "io/references_json.hpp"
#include "objective/criteria.hpp"
#include "robot/program_writer.hpp"
#include "solvers/registry.hpp"
#include "util/data_paths.hpp"

namespace asmplan {

const std::vector<SolverInfo>& algorithms() { return solver_registry(); }

const SolverInfo& find_algorithm(const std::string& id) { return find_solver(id); }

nlohmann::json algorithms_to_json() {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& info : solver_registry()) {
        nlohmann::json params = nlohmann::json::array();
        for (const auto& p : info.params)
            params.push_back({{"name", p.name}, {"default", p.default_value}, {"min", p.min}, {"max", p.max},
                              {"integer", p.integer}, {"meaning", p.meaning}});
        nlohmann::json presets = nlohmann::json::array();
        for (const auto& p : info.presets) presets.push_back({{"name", p.name}, {"values", p.values}, {"note", p.note}});
        list.push_back({{"id", info.id},
                        {"name", info.name},
                        {"description", info.description},
                        {"reference", info.reference},
                        {"traits",
                         {{"exact", info.traits.exact},
                          {"proves_optimality", info.traits.proves_optimality},
                          {"stochastic", info.traits.stochastic}}},
                        {"params", params},
                        {"presets", presets}});
    }
    return list;
}

nlohmann::json objectives_to_json() {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& p : objective_presets()) {
        nlohmann::json params = nlohmann::json::array();
        for (const auto& q : p.params) params.push_back({{"name", q.name}, {"default", q.default_value}, {"meaning", q.meaning}});
        list.push_back({{"id", p.id}, {"reference", p.reference}, {"description", p.description}, {"params", params}});
    }
    return list;
}

std::vector<std::string> bundled_product_names() {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(default_data_dir()) / "products", ec))
        if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<OptionChoices> option_choices() {
    std::vector<std::string> solvers{"auto"}, objectives{"auto"}, dialects, criteria_names;
    for (const auto& info : solver_registry()) solvers.push_back(info.id);
    for (const auto& p : objective_presets()) objectives.push_back(p.id);
    for (const auto& d : program_dialects()) dialects.push_back(d.id);
    for (const auto& c : criteria()) criteria_names.push_back(c.name);
    std::vector<std::string> compared(solvers.begin() + 1, solvers.end());
    return {{{"algo"}, solvers},     {{"algos"}, compared},        {{"objective"}, objectives},
            {{"dialect"}, dialects}, {{"pareto"}, criteria_names}, {{"product"}, bundled_product_names()}};
}

std::vector<std::string> cited_references(const std::string& text) {
    std::vector<std::string> lines;
    for (const auto& r : cited_in(text, bundled_references())) lines.push_back(fmt::format("[{}] {}", r.key, format_reference(r)));
    return lines;
}

}  // namespace asmplan
