// SPDX-License-Identifier: Apache-2.0
// What a user can choose from: the algorithms with their parameters and papers, the objective
// presets, and the references a listing cites, for `asmplan algorithms`/`objectives`, Python's
// algorithms()/objectives() and the server's lists.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "objective/objective.hpp"
#include "solvers/registry.hpp"

namespace asmplan {

const std::vector<SolverInfo>& algorithms();
/// Throws UsageError naming the known ids.
const SolverInfo& find_algorithm(const std::string& id);
/// The JSON of `algorithms --json` and `objectives --json` (docs/json-output.md).
nlohmann::json algorithms_to_json();
nlohmann::json objectives_to_json();

/// What an option's value may be, for the shell completions and "did you mean": the ids of
/// the registries (plus "auto" where the option has an automatic choice), and the bundled case
/// studies' names (data/products/*.json, sorted).
struct OptionChoices {
    std::vector<std::string> options;  ///< the long names that take these values, e.g. "algo"
    std::vector<std::string> values;
};
std::vector<OptionChoices> option_choices();
std::vector<std::string> bundled_product_names();

/// The bundled references (docs/references.md) whose "Author Year" a text cites, in full, one
/// "[key] citation" line each: a user has the citation, not our copies of the papers.
std::vector<std::string> cited_references(const std::string& text);

}  // namespace asmplan
