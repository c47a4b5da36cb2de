// SPDX-License-Identifier: Apache-2.0
#include "planning/listings.hpp"

#include <fmt/format.h>

#include "io/references_json.hpp"
#include "solvers/registry.hpp"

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

std::vector<std::string> cited_references(const std::string& text) {
    std::vector<std::string> lines;
    for (const auto& r : cited_in(text, bundled_references())) lines.push_back(fmt::format("[{}] {}", r.key, format_reference(r)));
    return lines;
}

}  // namespace asmplan
