// SPDX-License-Identifier: Apache-2.0
// Knowledge-based gripper and tool selection: the product's parts and the workcell's resources
// become CLIPS facts, rules/resource-selection.clp decides, and the selections come back ranked.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/product.hpp"
#include "model/resource.hpp"
#include "model/validation.hpp"

namespace asmplan {

struct SelectionOptions {
    std::string rules_path;  // empty: the bundled rules/resource-selection.clp
    double mu = 0.3;         // friction coefficient in m g / (2 mu), Lakshman and Yatindra 2017
    double g = 9.81;
    double suction_safety = 2.0;  // S in m g S, the force a vacuum gripper must hold
};

struct Candidate {
    std::string resource;
    std::string rule;  // the rule that fired
    int preference = 100;
};

struct PartSelection {
    int part = 0;
    std::string name;
    std::vector<Candidate> candidates;  // ranked: preference, then catalogue order
    std::vector<std::string> rejections;  // "resource: reason", for parts with no candidate
    // The part carries no attributes at all (no mass, shape or dimension), so no rule could
    // match it: it keeps the tools its product gives and does not count as unassigned.
    bool undescribed = false;
};

struct SelectionResult {
    std::vector<PartSelection> parts;
    bool all_assigned() const;
    // "part 7 'Rivet c': no resource fits: ..." for every unassigned part, one per line.
    std::string unassigned_report() const;
    // What the undescribed parts do, or "" when every part is described.
    std::string undescribed_note() const;
};

// The symbolic attributes of the parts (shape, fastener_type, head_type) and of the catalogue's
// grippers (shape, tip_type, actuation) that the rules do not allow, one error each naming the
// field and the allowed values (the allowed-symbols of the rules' templates). Values are
// compared as the rules see them: lower case, spaces and '-' as '_'.
std::vector<ValidationIssue> attribute_issues(const Product& product, const std::string& rules_path = "");
std::vector<ValidationIssue> catalogue_issues(const ResourceCatalogue& catalogue, const std::string& rules_path = "");

// Throws RuleError for a malformed rule file, ValidationError for part data CLIPS cannot take
// (every attribute_issues and catalogue_issues error, listed).
SelectionResult select_resources(const Product& product, const ResourceCatalogue& catalogue,
                                 const SelectionOptions& options = {});

// Per part: {part, name, chosen, candidates: [{resource, rule, preference}], rejections}.
nlohmann::json selection_to_json(const SelectionResult& selection);

// The product with every assigned part's tools replaced by its ranked candidates; unassigned
// parts keep their tools.
Product apply_selection(const Product& product, const SelectionResult& selection);

}  // namespace asmplan
