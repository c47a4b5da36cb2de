// Knowledge-based gripper and tool selection: the product's parts and the workcell's resources
// become CLIPS facts, rules/resource-selection.clp decides, and the selections come back ranked.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/product.hpp"
#include "model/resource.hpp"

namespace asmplan {

struct SelectionOptions {
    std::string rules_path;  // empty: the bundled rules/resource-selection.clp
    double mu = 0.3;         // friction coefficient in m g / (2 mu), seeds/003
    double g = 9.81;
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
};

struct SelectionResult {
    std::vector<PartSelection> parts;
    bool all_assigned() const;
    // "part 7 'Rivet c': no resource fits: ..." for every unassigned part, one per line.
    std::string unassigned_report() const;
};

// Throws RuleError for a malformed rule file, ValidationError for part data CLIPS cannot take.
SelectionResult select_resources(const Product& product, const ResourceCatalogue& catalogue,
                                 const SelectionOptions& options = {});

// Per part: {part, name, chosen, candidates: [{resource, rule, preference}], rejections}.
nlohmann::json selection_to_json(const SelectionResult& selection);

// The product with every assigned part's tools replaced by its ranked candidates; unassigned
// parts keep their tools.
Product apply_selection(const Product& product, const SelectionResult& selection);

}  // namespace asmplan
