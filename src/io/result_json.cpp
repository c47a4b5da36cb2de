// SPDX-License-Identifier: Apache-2.0
#include "io/result_json.hpp"

#include <fmt/format.h>

#include "constraints/problem.hpp"
#include "util/json_fields.hpp"
#include "io/product_json.hpp"

namespace asmplan {

using nlohmann::json;

json validation_issues_to_json(const ValidationReport& report) {
    json issues = json::array();
    for (const auto& i : report.issues)
        issues.push_back({{"severity", i.severity == ValidationIssue::Severity::Error ? "error" : "warning"},
                          {"field", i.field},
                          {"message", i.message}});
    return issues;
}

PlanFile parse_plan_file(const std::string& text, const std::string& source) {
    const nlohmann::json doc = parse_json_text(text, source);
    if (!doc.is_object() || !doc.contains("sequence") || !doc["sequence"].is_array())
        field_error(source, "sequence", "required array of part ids is missing");
    const auto& ids = doc["sequence"];
    if (ids.size() > static_cast<std::size_t>(max_supported_parts))
        field_error(source, "sequence", fmt::format("{} ids; a product has at most {} parts", ids.size(), max_supported_parts));
    auto id_list = [&](const nlohmann::json& list, const std::string& path) {
        if (!list.is_array()) field_error(source, path, "expected an array of part ids");
        if (list.size() > static_cast<std::size_t>(max_supported_parts))
            field_error(source, path, fmt::format("{} ids; a product has at most {} parts", list.size(), max_supported_parts));
        std::vector<int> out;
        for (std::size_t k = 0; k < list.size(); ++k)
            out.push_back(
                static_cast<int>(integer_field(list[k], source, fmt::format("{}[{}]", path, k), 1, max_supported_parts)));
        return out;
    };
    PlanFile plan;
    plan.sequence = id_list(ids, "sequence");
    if (doc.contains("ranked")) {
        const auto& ranked = doc["ranked"];
        if (!ranked.is_array() || ranked.size() > static_cast<std::size_t>(max_best_count))
            field_error(source, "ranked", fmt::format("expected an array of at most {} ranked sequences", max_best_count));
        for (std::size_t k = 0; k < ranked.size(); ++k) {
            const std::string path = fmt::format("ranked[{}]", k);
            if (!ranked[k].is_object() || !ranked[k].contains("sequence"))
                field_error(source, path + ".sequence", "required array of part ids is missing");
            plan.ranked.push_back(id_list(ranked[k]["sequence"], path + ".sequence"));
        }
        if (doc.contains("ranking_proven")) {
            if (!doc["ranking_proven"].is_boolean()) field_error(source, "ranking_proven", "expected true or false");
            plan.ranking_proven = doc["ranking_proven"].get<bool>();
        }
    }
    if (doc.contains("objective") && doc["objective"].is_object() && doc["objective"].contains("spec"))
        plan.objective = string_field(doc["objective"]["spec"], source, "objective.spec", 1000);
    return plan;
}

nlohmann::json parse_comparison(const std::string& text, const std::string& source) {
    nlohmann::json doc = parse_json_text(text, source);
    if (!doc.is_object() || !doc.contains("summaries") || !doc.contains("runs"))
        field_error(source, "(top level)", "not the output of `asmplan compare --json` (summaries, runs missing)");
    auto optional_string = [&](const nlohmann::json& obj, const char* key, const std::string& path) {
        if (obj.contains(key)) string_field(obj[key], source, path + key, 1000);
    };
    auto optional_number = [&](const nlohmann::json& obj, const char* key, const std::string& path) {
        if (obj.contains(key) && !obj[key].is_null()) number_field(obj[key], source, path + key, -1e300, 1e300);
    };
    if (doc.contains("objective")) {
        if (!doc["objective"].is_object()) field_error(source, "objective", "expected an object");
        for (const char* key : {"spec", "formula", "sense", "id"}) optional_string(doc["objective"], key, "objective.");
    } else {
        doc["objective"] = nlohmann::json::object();
    }
    optional_number(doc, "global_best", "");
    optional_string(doc, "global_best_source", "");
    const auto& summaries = doc["summaries"];
    if (!summaries.is_array() || summaries.size() > 1000) field_error(source, "summaries", "expected an array of at most 1000 summaries");
    for (std::size_t k = 0; k < summaries.size(); ++k) {
        const std::string path = fmt::format("summaries[{}].", k);
        if (!summaries[k].is_object()) field_error(source, path.substr(0, path.size() - 1), "expected an object");
        if (!summaries[k].contains("algorithm")) field_error(source, path + "algorithm", "required");
        string_field(summaries[k]["algorithm"], source, path + "algorithm", 100);
        for (const char* key : {"best_value", "mean_average_value", "mean_best_value", "runs_optimal", "success_percent",
                                "mean_evaluations_to_best", "median_seconds_to_optimum"})
            optional_number(summaries[k], key, path);
    }
    if (doc.contains("significance")) {
        const auto& tests = doc["significance"];
        if (!tests.is_array() || tests.size() > 500000)
            field_error(source, "significance", "expected an array of pairwise tests");
        for (std::size_t k = 0; k < tests.size(); ++k) {
            const std::string path = fmt::format("significance[{}].", k);
            if (!tests[k].is_object()) field_error(source, path.substr(0, path.size() - 1), "expected an object");
            for (const char* key : {"first", "second"}) {
                if (!tests[k].contains(key)) field_error(source, path + key, "required");
                string_field(tests[k][key], source, path + key, 100);
            }
            if (tests[k].contains("better") && !tests[k]["better"].is_null())
                string_field(tests[k]["better"], source, path + "better", 100);
            for (const char* key : {"u", "p_value", "holm_p"}) optional_number(tests[k], key, path);
        }
    }
    const auto& runs = doc["runs"];
    if (!runs.is_array() || runs.size() > 1000000) field_error(source, "runs", "expected an array of at most 1000000 runs");
    std::size_t points = 0;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const std::string path = fmt::format("runs[{}].", k);
        const auto& run = runs[k];
        if (!run.is_object()) field_error(source, path.substr(0, path.size() - 1), "expected an object");
        if (!run.contains("algorithm")) field_error(source, path + "algorithm", "required");
        string_field(run["algorithm"], source, path + "algorithm", 100);
        if (run.contains("evaluations")) number_field(run["evaluations"], source, path + "evaluations", 0, 1e300);
        if (!run.contains("history")) continue;
        if (!run["history"].is_array()) field_error(source, path + "history", "expected an array");
        points += run["history"].size();
        if (points > 10000000) field_error(source, path + "history", "more than 10 million history points in all");
        for (std::size_t h = 0; h < run["history"].size(); ++h) {
            const auto& point = run["history"][h];
            const std::string at = fmt::format("{}history[{}]", path, h);
            if (!point.is_object() || !point.contains("evaluations") || !point.contains("best_cost"))
                field_error(source, at, "expected an object with evaluations and best_cost");
            number_field(point["evaluations"], source, at + ".evaluations", 0, 1e300);
            number_field(point["best_cost"], source, at + ".best_cost", -1e300, 1e300);
        }
    }
    return doc;
}

nlohmann::json blocking_core_to_json(const BlockingCore& core) {
    nlohmann::json parts = nlohmann::json::array();
    for (const CorePart& c : core.parts) {
        nlohmann::json blocked = nlohmann::json::object();
        for (const auto& [d, hits] : c.blocked) blocked[std::string(to_string(d))] = ids_from_sequence(hits);
        parts.push_back({{"part", c.part + 1}, {"needed_before", ids_from_sequence(c.needed_by)}, {"blocked", blocked}});
    }
    return parts;
}

}  // namespace asmplan
