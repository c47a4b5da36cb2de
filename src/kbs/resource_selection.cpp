// SPDX-License-Identifier: Apache-2.0
#include "kbs/resource_selection.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <functional>
#include <map>

#include "kbs/clips_engine.hpp"
#include "util/data_paths.hpp"

namespace asmplan {

bool SelectionResult::all_assigned() const {
    return std::all_of(parts.begin(), parts.end(), [](const PartSelection& p) { return p.undescribed || !p.candidates.empty(); });
}

std::string SelectionResult::undescribed_note() const {
    std::vector<int> ids;
    for (const auto& p : parts)
        if (p.undescribed) ids.push_back(p.part);
    if (ids.empty()) return "";
    constexpr std::size_t shown = 12;
    const std::vector<int> head(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(std::min(shown, ids.size())));
    const std::string more = ids.size() > shown ? fmt::format(" and {} more", ids.size() - shown) : "";
    return fmt::format(
        "{} of {} parts carry no attributes (mass, shape, dimensions: docs/product-format.md), so no rule can "
        "choose for them; they keep the tools the product gives (part{} {}{})",
        ids.size(), parts.size(), ids.size() == 1 ? "" : "s", fmt::join(head, ", "), more);
}

std::string SelectionResult::unassigned_report() const {
    std::string out;
    for (const auto& p : parts) {
        if (!p.candidates.empty() || p.undescribed) continue;
        out += fmt::format("part {} '{}': no resource fits:", p.part, p.name);
        if (p.rejections.empty()) out += " the catalogue has no resource of the kind it needs";
        for (const auto& r : p.rejections) out += "\n    " + r;
        out += "\n";
    }
    return out;
}

namespace {

// Symbols from the data must be plain CLIPS symbols.
std::string symbol(const std::string& text, const std::string& field) {
    std::string s;
    for (char c : text) s += c == ' ' || c == '-' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }))
        throw ValidationError(fmt::format("{}: '{}' is not a valid symbol (letters, digits, '_')", field, text));
    return s;
}

std::string number(double v) { return fmt::format("{}", v); }

std::string rules_file(const std::string& rules_path) {
    return rules_path.empty() ? default_rules_dir() + "/resource-selection.clp" : rules_path;
}

// A symbol as the rules see it, or "" when it cannot be one.
std::string normalised(const std::string& text) {
    std::string s;
    for (char c : text) s += c == ' ' || c == '-' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
    return plain ? s : std::string();
}

struct SymbolSlot {
    const char* attribute;  // the JSON field
    const char* slot;       // the template slot
};

void check_symbol(ValidationReport& report, const std::string& field, const std::string& value,
                  const std::vector<std::string>& allowed) {
    if (allowed.empty()) return;
    const std::string s = normalised(value);
    if (std::find(allowed.begin(), allowed.end(), s) != allowed.end()) return;
    std::vector<std::string> listed;
    for (const auto& a : allowed)
        if (a != "none") listed.push_back(a);
    report.error(field, fmt::format("'{}' is not one of the values the rules know: {}", value, fmt::join(listed, ", ")));
}

std::vector<ValidationIssue> symbol_issues(ClipsEngine& engine, const std::string& deftemplate, const std::vector<SymbolSlot>& slots,
                                           const std::function<void(const std::vector<std::vector<std::string>>&, ValidationReport&)>& visit) {
    std::vector<std::vector<std::string>> allowed;
    allowed.reserve(slots.size());
    for (const auto& s : slots) allowed.push_back(engine.allowed_symbols(deftemplate, s.slot));
    ValidationReport report;
    visit(allowed, report);
    return report.issues;
}

// Both read the allowed values from an engine that has loaded the rules.
std::vector<ValidationIssue> attribute_issues_in(ClipsEngine& engine, const Product& product) {
    static const std::vector<SymbolSlot> slots{{"shape", "shape"}, {"fastener_type", "type"}, {"head_type", "head_type"}};
    return symbol_issues(engine, "component", slots, [&](const auto& allowed, ValidationReport& report) {
        for (std::size_t k = 0; k < product.parts.size(); ++k) {
            const PartAttributes& a = product.parts[k].attributes;
            const std::optional<std::string>* values[] = {&a.shape, &a.fastener_type, &a.head_type};
            for (std::size_t s = 0; s < slots.size(); ++s)
                if (*values[s]) check_symbol(report, fmt::format("parts[{}].attributes.{}", k, slots[s].attribute), **values[s], allowed[s]);
        }
    });
}

std::vector<ValidationIssue> catalogue_issues_in(ClipsEngine& engine, const ResourceCatalogue& catalogue) {
    static const std::vector<SymbolSlot> slots{{"shape", "shape"}, {"tip_type", "finger_tiptype"}, {"actuation", "actuation_type"}};
    return symbol_issues(engine, "gripper_available", slots, [&](const auto& allowed, ValidationReport& report) {
        for (std::size_t k = 0; k < catalogue.resources.size(); ++k) {
            const Resource& r = catalogue.resources[k];
            if (r.kind != ResourceKind::Gripper) continue;
            const std::optional<std::string>* values[] = {&r.shape, &r.tip_type, &r.actuation};
            for (std::size_t s = 0; s < slots.size(); ++s)
                if (*values[s]) check_symbol(report, fmt::format("resources[{}].{}", k, slots[s].attribute), **values[s], allowed[s]);
        }
    });
}

}  // namespace

std::vector<ValidationIssue> attribute_issues(const Product& product, const std::string& rules_path) {
    ClipsEngine engine;
    engine.load_file(rules_file(rules_path));
    return attribute_issues_in(engine, product);
}

std::vector<ValidationIssue> catalogue_issues(const ResourceCatalogue& catalogue, const std::string& rules_path) {
    ClipsEngine engine;
    engine.load_file(rules_file(rules_path));
    return catalogue_issues_in(engine, catalogue);
}

SelectionResult select_resources(const Product& product, const ResourceCatalogue& catalogue, const SelectionOptions& options) {
    ClipsEngine engine;
    engine.load_file(rules_file(options.rules_path));
    {
        ValidationReport bad;
        bad.issues = attribute_issues_in(engine, product);
        std::string out = bad.format(product.source);
        bad.issues = catalogue_issues_in(engine, catalogue);
        out += bad.format(catalogue.source);
        if (!out.empty()) {
            if (out.back() == '\n') out.pop_back();
            throw ValidationError(out);
        }
    }
    engine.reset();
    engine.assert_fact(fmt::format("(selection-parameters (mu {}) (g {}) (suction_safety {}))", number(options.mu),
                                   number(options.g), number(options.suction_safety)));
    for (std::size_t k = 0; k < product.parts.size(); ++k) {
        const Part& p = product.parts[k];
        const PartAttributes& a = p.attributes;
        const std::string field = fmt::format("{}: parts[{}].attributes", product.source, k);
        std::string fact = fmt::format("(component (number {}) (component_type {}) (name {})", p.id,
                                       p.type == PartType::Fastener ? "fastener" : "functional_part", ClipsEngine::quote(p.name));
        if (a.mass) fact += " (mass " + number(*a.mass) + ")";
        if (a.shape) fact += " (shape " + symbol(*a.shape, field + ".shape") + ")";
        if (a.length) fact += " (length " + number(*a.length) + ")";
        if (a.breadth) fact += " (breadth " + number(*a.breadth) + ")";
        if (a.height) fact += " (height " + number(*a.height) + ")";
        if (a.diameter) fact += " (diameter " + number(*a.diameter) + ")";
        if (a.fastener_type) fact += " (type " + symbol(*a.fastener_type, field + ".fastener_type") + ")";
        if (a.specification) fact += " (specification " + ClipsEngine::quote(*a.specification) + ")";
        if (a.head_type) fact += " (head_type " + symbol(*a.head_type, field + ".head_type") + ")";
        if (a.head_size_1) fact += " (head_size_1 " + number(*a.head_size_1) + ")";
        if (a.head_size_2) fact += " (head_size_2 " + number(*a.head_size_2) + ")";
        try {
            engine.assert_fact(fact + ")");
        } catch (const RuleError& e) {
            throw ValidationError(fmt::format("{}: part {} '{}': {}", product.source, p.id, p.name, e.what()));
        }
    }
    for (std::size_t k = 0; k < catalogue.resources.size(); ++k) {
        const Resource& r = catalogue.resources[k];
        const std::string field = fmt::format("{}: resources[{}]", catalogue.source, k);
        std::string fact;
        if (r.kind == ResourceKind::Gripper) {
            fact = fmt::format("(gripper_available (number {}) (name {}) (max_opening {}) (gripping_force {}) (fingers {})", k + 1,
                               ClipsEngine::quote(r.name), number(r.max_opening.value_or(0)),
                               number(r.gripping_force.value_or(0)), r.fingers.value_or(is_vacuum(r) ? 0 : 2));
            if (r.cup_diameter) fact += " (cup_diameter " + number(*r.cup_diameter) + ")";
            if (r.shape) fact += " (shape " + symbol(*r.shape, field + ".shape") + ")";
            if (r.tip_type) fact += " (finger_tiptype " + symbol(*r.tip_type, field + ".tip_type") + ")";
            if (r.actuation) fact += " (actuation_type " + symbol(*r.actuation, field + ".actuation") + ")";
        } else {
            fact = fmt::format("(tool_available (number {}) (name {}) (type {}) (size_1 {}) (size_2 {})", k + 1,
                               ClipsEngine::quote(r.name), symbol(r.type.empty() ? "unknown" : r.type, field + ".type"),
                               number(r.size_1.value_or(0)), number(r.size_2.value_or(0)));
            if (r.assembly_type) fact += " (assembly_type " + symbol(*r.assembly_type, field + ".assembly_type") + ")";
        }
        if (r.preference) fact += fmt::format(" (preference {})", *r.preference);
        engine.assert_fact(fact + ")");
    }
    engine.run();

    SelectionResult result;
    std::map<int, std::size_t> index;
    for (const Part& p : product.parts) {
        index[p.id] = result.parts.size();
        result.parts.push_back({p.id, p.name, {}, {}});
    }
    std::map<std::string, std::size_t> order;
    for (std::size_t k = 0; k < catalogue.resources.size(); ++k) order[catalogue.resources[k].name] = k;
    auto collect = [&](const std::string& tmpl, const std::string& part_slot) {
        for (const auto& f : engine.facts(tmpl, {part_slot, "name", "rule", "preference"})) {
            auto& sel = result.parts[index.at(static_cast<int>(f.at(part_slot).number))];
            const std::string name = f.at("name").text;
            if (std::none_of(sel.candidates.begin(), sel.candidates.end(), [&](const Candidate& c) { return c.resource == name; }))
                sel.candidates.push_back({name, f.at("rule").text, static_cast<int>(f.at("preference").number)});
        }
    };
    collect("gripper_selected", "for_comp");
    collect("tool_selected", "for_fastener");
    for (auto& sel : result.parts)
        std::stable_sort(sel.candidates.begin(), sel.candidates.end(), [&](const Candidate& a, const Candidate& b) {
            return std::tie(a.preference, order[a.resource]) < std::tie(b.preference, order[b.resource]);
        });
    for (const auto& f : engine.facts("rejected", {"part", "resource", "reason"})) {
        auto& sel = result.parts[index.at(static_cast<int>(f.at("part").number))];
        const std::string& res = f.at("resource").text;
        sel.rejections.push_back(res.empty() ? f.at("reason").text : res + ": " + f.at("reason").text);
    }
    for (auto& sel : result.parts) {
        std::sort(sel.rejections.begin(), sel.rejections.end());
        sel.undescribed = sel.candidates.empty() && product.part(sel.part).attributes.empty();
    }
    return result;
}

Product apply_selection(const Product& product, const SelectionResult& selection) {
    Product out = product;
    for (const auto& sel : selection.parts) {
        if (sel.candidates.empty()) continue;
        auto& tools = out.parts[static_cast<std::size_t>(sel.part - 1)].tools;
        tools.clear();
        for (const auto& c : sel.candidates) tools.push_back(c.resource);
    }
    return out;
}

nlohmann::json selection_to_json(const SelectionResult& selection) {
    using nlohmann::json;
    json parts = json::array();
    for (const auto& sel : selection.parts) {
        json candidates = json::array();
        for (const auto& c : sel.candidates) candidates.push_back({{"resource", c.resource}, {"rule", c.rule}, {"preference", c.preference}});
        parts.push_back({{"part", sel.part},
                         {"name", sel.name},
                         {"chosen", sel.candidates.empty() ? json(nullptr) : json(sel.candidates.front().resource)},
                         {"candidates", candidates},
                         {"rejections", sel.rejections},
                         {"kept_given_tools", sel.undescribed}});
    }
    return parts;
}

}  // namespace asmplan
