// SPDX-License-Identifier: Apache-2.0
// The enclosed-shell views of a product (Song et al. 2014): its identified subassemblies
// beside the ones it gives (Section 3.1), its assembly relation matrix beside the one the model
// builds (Figure 4), and the paper's direction notation of each step of a sequence. The
// command line's `subassemblies` and `relations` and its step tables come through here.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "constraints/problem.hpp"
#include "constraints/subassembly_identification.hpp"
#include "model/product.hpp"
#include "objective/metrics.hpp"

namespace asmplan {

/// Throws UsageError naming `command` for a product without a shell model.
const ShellModel& require_shell(const Product& product, const std::string& command);

struct SubassemblyReport {
    std::string product;
    SubassemblyIdentification found;
    std::vector<Subassembly> given;  ///< the product's own list; empty when it gives none
    SubassemblyDifference difference;
};

SubassemblyReport subassembly_report(const Product& product);
/// The product with the identified subassemblies in place of its own (for planning).
Product with_identified(const Product& product, const SubassemblyReport& report);
/// The JSON of `subassemblies --json` (docs/json-output.md).
nlohmann::json to_json(const SubassemblyReport& report);

struct RelationCellDifference {
    int i = 0, j = 0;  ///< 1-based
    std::string given, model;
};

struct RelationReport {
    std::string product;
    bool from_model = false;  ///< the shown matrix is the one built from the model
    bool given = false;       ///< the product gives a matrix of its own
    RelationMatrix shown;
    std::vector<RelationCellDifference> differences;  ///< given against the model's
};

/// `built`: show the model's matrix even when the product gives one.
RelationReport relation_report(const Product& product, bool built);
/// The JSON of `relations --json` (docs/json-output.md).
nlohmann::json to_json(const RelationReport& report);
/// The shown matrix as the paper's Figure 4 prints it.
std::string relation_table_text(const RelationReport& report);

/// The paper's notation of a step's direction and of its open directions ("+Y", "±YRa", "Basic"),
/// and why a part cannot go in where it is blocked.
std::string step_direction_notation(const Problem& problem, const StepChoice& step, bool first_step);
std::string step_free_notation(const Problem& problem, const StepChoice& step, bool first_step);
std::string explain_blocked_step(const Problem& problem, const StepChoice& step, const PartSet& assembled);
/// A part's role in the shell model: foundation, axial or radial (0-based index).
std::string shell_role_name(const Problem& problem, int part_index);

}  // namespace asmplan
