// SPDX-License-Identifier: Apache-2.0
#include "model/validation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "util/errors.hpp"

namespace asmplan {

bool ValidationReport::ok() const {
    return std::none_of(issues.begin(), issues.end(), [](const ValidationIssue& i) {
        return i.severity == ValidationIssue::Severity::Error;
    });
}

void ValidationReport::error(std::string field, std::string message) {
    issues.push_back({ValidationIssue::Severity::Error, std::move(field), std::move(message)});
}

void ValidationReport::infeasible(std::string field, std::string message) {
    issues.push_back({ValidationIssue::Severity::Error, std::move(field), std::move(message), true});
}

void ValidationReport::warning(std::string field, std::string message) {
    issues.push_back({ValidationIssue::Severity::Warning, std::move(field), std::move(message)});
}

std::string ValidationReport::format(const std::string& source) const {
    std::string out;
    for (const auto& issue : issues) {
        const char* kind = issue.severity == ValidationIssue::Severity::Error ? "error" : "warning";
        out += fmt::format("{}: {}: {}: {}\n", source.empty() ? "<product>" : source, kind,
                           issue.field, issue.message);
    }
    return out;
}

namespace {

// Checks an n x n matrix's shape and that every value lies in [low, high].
template <typename T>
bool check_square(ValidationReport& report, const std::string& field,
                  const std::vector<std::vector<T>>& m, int n, double low, double high) {
    if (static_cast<int>(m.size()) != n) {
        report.error(field, fmt::format("has {} rows; the product has {} parts, so it must be "
                                        "{} x {}",
                                        m.size(), n, n, n));
        return false;
    }
    bool shape_ok = true;
    for (int i = 0; i < n; ++i) {
        const auto& row = m[static_cast<std::size_t>(i)];
        if (static_cast<int>(row.size()) != n) {
            report.error(fmt::format("{}[{}]", field, i),
                         fmt::format("row {} (part {}) has {} entries; expected {}", i + 1, i + 1,
                                     row.size(), n));
            shape_ok = false;
            continue;
        }
        for (int j = 0; j < n; ++j) {
            const double v = static_cast<double>(row[static_cast<std::size_t>(j)]);
            if (v < low || v > high)
                report.error(fmt::format("{}[{}][{}]", field, i, j),
                             fmt::format("value {} out of range [{}, {}]", v, low, high));
        }
    }
    return shape_ok;
}

}  // namespace

std::vector<int> find_precedence_cycle(const IntMatrix& precedence) {
    const int n = static_cast<int>(precedence.size());
    std::vector<int> state(static_cast<std::size_t>(n), 0);  // 0 new, 1 on stack, 2 done
    std::vector<int> stack;
    std::vector<int> cycle;
    std::function<bool(int)> visit = [&](int i) {
        state[static_cast<std::size_t>(i)] = 1;
        stack.push_back(i);
        const auto& row = precedence[static_cast<std::size_t>(i)];
        for (int j = 0; j < n && j < static_cast<int>(row.size()); ++j) {
            if (row[static_cast<std::size_t>(j)] == 0) continue;
            if (state[static_cast<std::size_t>(j)] == 1) {
                auto it = std::find(stack.begin(), stack.end(), j);
                for (; it != stack.end(); ++it) cycle.push_back(*it + 1);
                cycle.push_back(j + 1);
                return true;
            }
            if (state[static_cast<std::size_t>(j)] == 0 && visit(j)) return true;
        }
        stack.pop_back();
        state[static_cast<std::size_t>(i)] = 2;
        return false;
    };
    for (int i = 0; i < n; ++i)
        if (state[static_cast<std::size_t>(i)] == 0 && visit(i)) return cycle;
    return {};
}

namespace {

// The enclosed-shell model (Song et al. 2014): sizes and ranges here; whether a sequence exists is
// decided on the compiled problem.
void validate_shell(ValidationReport& report, const Product& product) {
    const ShellModel& shell = *product.shell;
    const int n = product.size();
    if (!product.interference.empty())
        report.error("interference", "a shell product states its interference in shell.interference_y or "
                                     "shell.relation_matrix; per-direction matrices cannot be combined with it");
    if (shell.foundation != 0 && (shell.foundation < 1 || shell.foundation > n))
        report.error("shell.foundation", fmt::format("part id {} does not exist (1..{})", shell.foundation, n));
    for (std::size_t k = 0; k < shell.component_codes.size(); ++k)
        if (shell.component_codes[k] < 0)
            report.error(fmt::format("shell.component_codes[{}]", k),
                         fmt::format("must be >= 0; got {}", shell.component_codes[k]));
    const std::string field = shell.relation_matrix.empty() ? "shell.interference_y" : "shell.relation_matrix";
    if (!check_square(report, field, shell.interference_y, n, 0, 1)) return;
    for (int i = 0; i < n; ++i)
        if (shell.interference_y[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] != 0)
            report.warning(fmt::format("{}[{}][{}]", field, i, i),
                           fmt::format("a_ii = 1 for part {}; equation 2 never reads the diagonal", i + 1));
    for (const Part& p : product.parts)
        for (std::size_t k = 0; k < p.directions.size(); ++k)
            if (p.directions[k] != Direction::PlusY && p.directions[k] != Direction::MinusY)
                report.error(fmt::format("parts[{}].directions[{}]", p.id - 1, k),
                             fmt::format("a shell product goes in along Y only; '{}' is not +y or -y",
                                         to_string(p.directions[k])));
    std::vector<int> kind_of(static_cast<std::size_t>(n), -1);
    for (std::size_t s = 0; s < product.subassemblies.size(); ++s) {
        const Subassembly& sub = product.subassemblies[s];
        if (sub.kind == SubassemblyKind::Unspecified)
            report.error(fmt::format("subassemblies[{}].kind", s),
                         "a shell product's subassemblies must say whether they are axial or radial");
        for (int id : sub.parts)
            if (id >= 1 && id <= n) {
                kind_of[static_cast<std::size_t>(id - 1)] = static_cast<int>(sub.kind);
                if (id == shell.foundation)
                    report.error(fmt::format("subassemblies[{}].parts", s),
                                 fmt::format("part {} is the foundation and cannot be in a subassembly", id));
            }
    }
    if (!product.subassemblies.empty())
        for (int i = 0; i < n; ++i)
            if (kind_of[static_cast<std::size_t>(i)] < 0 && i + 1 != shell.foundation)
                report.error("subassemblies",
                             fmt::format("part {} is in no subassembly; give every part but the foundation one (or "
                                         "give none, and asmplan identifies them)",
                                         i + 1));
    if (!product.subassemblies.empty() && shell.foundation == 0)
        report.error("shell.foundation", "required when the subassemblies are given");
}

}  // namespace

ValidationReport validate(const Product& product) {
    ValidationReport report;
    const int n = product.size();
    if (n == 0) {
        report.error("parts", "the product has no parts");
        return report;
    }
    if (product.name.empty()) report.error("name", "the product name is empty");
    else if (product.name.size() > 200) report.error("name", fmt::format("the product name is {} bytes; at most 200", product.name.size()));
    if (n > max_supported_parts) report.error("parts", fmt::format("{} parts; at most {} are supported", n, max_supported_parts));
    // A NUL ends a C string: the rules engine (CLIPS) and every C library would see a shorter
    // name than the file holds.
    const auto no_nul = [&report](const std::string& field, const std::string& text) {
        if (text.find('\0') != std::string::npos) report.error(field, "contains a NUL character");
    };
    no_nul("name", product.name);
    no_nul("description", product.description);
    for (std::size_t s = 0; s < product.subassemblies.size(); ++s)
        no_nul(fmt::format("subassemblies[{}].name", s), product.subassemblies[s].name);

    std::map<int, int> first_index_of_id;
    int bases = 0;
    std::vector<int> toolless;
    std::set<std::string> all_tools;
    for (int k = 0; k < n; ++k) {
        const Part& p = product.parts[static_cast<std::size_t>(k)];
        const std::string field = fmt::format("parts[{}]", k);
        auto [it, inserted] = first_index_of_id.emplace(p.id, k);
        if (!inserted)
            report.error(field + ".id",
                         fmt::format("duplicate id {} (also parts[{}])", p.id, it->second));
        else if (p.id != k + 1)
            report.error(field + ".id", fmt::format("id {} where {} was expected: ids are 1..{} "
                                                    "in the order the parts are listed",
                                                    p.id, k + 1, n));
        if (p.count < 1 || p.count > max_part_count)
            report.error(field + ".count", fmt::format("count {} must lie in [1, {}]", p.count, max_part_count));
        if (!p.mounting.empty() && static_cast<long long>(p.mounting.size()) != p.count)
            report.error(field + ".mounting", fmt::format("gives {} positions for a part of count {} (one per item)",
                                                          p.mounting.size(), p.count));
        for (std::size_t m = 0; m < p.mounting.size(); ++m)
            for (double c : p.mounting[m])
                if (!std::isfinite(c) || std::abs(c) > 1e5) {
                    report.error(fmt::format("{}.mounting[{}]", field, m), "a coordinate is not a number in [-100000, 100000] mm");
                    break;
                }
        no_nul(field + ".name", p.name);
        no_nul(field + ".operation", p.operation);
        for (const auto* text :
             {&p.attributes.shape, &p.attributes.fastener_type, &p.attributes.specification, &p.attributes.head_type})
            if (*text) no_nul(field + ".attributes", **text);
        for (std::size_t t = 0; t < p.tools.size(); ++t) no_nul(fmt::format("{}.tools[{}]", field, t), p.tools[t]);
        if (p.base) ++bases;
        std::set<Direction> seen;
        for (std::size_t d = 0; d < p.directions.size(); ++d)
            if (!seen.insert(p.directions[d]).second)
                report.error(fmt::format("{}.directions[{}]", field, d),
                             fmt::format("direction {} listed twice", to_string(p.directions[d])));
        std::set<std::string> tools;
        for (std::size_t t = 0; t < p.tools.size(); ++t) {
            if (p.tools[t].empty())
                report.error(fmt::format("{}.tools[{}]", field, t), "empty tool name");
            else if (!tools.insert(p.tools[t]).second)
                report.error(fmt::format("{}.tools[{}]", field, t),
                             fmt::format("tool '{}' listed twice", p.tools[t]));
        }
        if (p.tools.empty()) toolless.push_back(k);
        all_tools.insert(p.tools.begin(), p.tools.end());
    }
    if (all_tools.size() > static_cast<std::size_t>(max_distinct_tools))
        report.error("parts[].tools", fmt::format("{} distinct candidate tools; at most {} are supported", all_tools.size(),
                                                  max_distinct_tools));
    // One warning for all tool-less parts: a product without tool data would otherwise bury the
    // other warnings under one line per part.
    if (toolless.size() == 1)
        report.warning(fmt::format("parts[{}].tools", toolless[0]),
                       fmt::format("part {} has no candidate tool; it never causes a tool change",
                                   product.parts[static_cast<std::size_t>(toolless[0])].id));
    else if (toolless.size() == product.parts.size())
        report.warning("parts[].tools", "no part has a candidate tool; tool changes are always 0");
    else if (!toolless.empty()) {
        std::vector<int> ids;
        constexpr std::size_t shown = 20;
        for (std::size_t k = 0; k < std::min(shown, toolless.size()); ++k)
            ids.push_back(product.parts[static_cast<std::size_t>(toolless[k])].id);
        const std::string more = toolless.size() > shown ? fmt::format(" and {} more", toolless.size() - shown) : "";
        report.warning("parts[].tools", fmt::format("parts {}{} have no candidate tool; they never cause a tool change",
                                                    fmt::join(ids, ", "), more));
    }
    if (bases > 1) report.error("parts", fmt::format("{} parts are marked base; at most one may be", bases));

    if (check_square(report, "precedence", product.precedence, n, 0, 1)) {
        bool self = false;
        for (int i = 0; i < n; ++i)
            if (product.precedence[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] != 0) {
                report.error(fmt::format("precedence[{}][{}]", i, i),
                             fmt::format("part {} is listed as its own predecessor", i + 1));
                self = true;
            }
        if (!self) {
            const std::vector<int> cycle = find_precedence_cycle(product.precedence);
            if (!cycle.empty()) {
                std::vector<std::string> steps;
                for (std::size_t k = 0; k + 1 < cycle.size(); ++k)
                    steps.push_back(fmt::format("{} needs {} before it", cycle[k], cycle[k + 1]));
                report.infeasible("precedence", fmt::format("precedence is cyclic: {} (cycle {}), so no sequence can "
                                                            "satisfy it",
                                                            fmt::join(steps, ", "), fmt::join(cycle, " -> ")));
            }
        }
    }
    check_square(report, "stability", product.stability, n, 0, 3);
    if (!product.contact.empty()) check_square(report, "contact", product.contact, n, 0, 1);
    for (const auto& [d, m] : product.interference) {
        const std::string field = fmt::format("interference.{}", to_string(d));
        if (check_square(report, field, m, n, 0, 1))
            for (int i = 0; i < n; ++i)
                if (m[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] != 0)
                    report.error(fmt::format("{}[{}][{}]", field, i, i),
                                 fmt::format("part {} cannot interfere with itself", i + 1));
    }
    if (product.transition_cost)
        check_square(report, "transition_cost", *product.transition_cost, n, 0, 1e12);
    std::set<int> grouped;
    for (std::size_t s = 0; s < product.subassemblies.size(); ++s) {
        const auto& sub = product.subassemblies[s];
        for (std::size_t k = 0; k < sub.parts.size(); ++k) {
            const int id = sub.parts[k];
            const std::string field = fmt::format("subassemblies[{}].parts[{}]", s, k);
            if (id < 1 || id > n)
                report.error(field, fmt::format("part id {} does not exist (1..{})", id, n));
            else if (!grouped.insert(id).second)
                report.error(field, fmt::format("part {} belongs to two subassemblies", id));
        }
    }
    if (product.shell) validate_shell(report, product);
    return report;
}

void require_valid(const Product& product) {
    ValidationReport report = validate(product);
    if (!report.ok()) {
        ValidationReport errors;
        for (const auto& i : report.issues)
            if (i.severity == ValidationIssue::Severity::Error) errors.issues.push_back(i);
        std::string text = errors.format(product.source);
        if (!text.empty() && text.back() == '\n') text.pop_back();
        if (std::all_of(errors.issues.begin(), errors.issues.end(), [](const ValidationIssue& i) { return i.infeasible; })) {
            std::string reasons;
            for (const auto& i : errors.issues) reasons += (reasons.empty() ? "" : "; ") + i.field + ": " + i.message;
            throw InfeasibleProduct(
                fmt::format("{}: no feasible sequence: {}", product.source.empty() ? "<product>" : product.source, reasons));
        }
        throw ValidationError(text);
    }
}

}  // namespace asmplan
