// SPDX-License-Identifier: Apache-2.0
#include "solvers/result_json.hpp"

#include "constraints/shell.hpp"

namespace asmplan {

using nlohmann::json;

json count_to_json(const Count& count) {
    // Exact integers stay numbers while they fit; larger ones become decimal strings.
    if (count.fits_u64()) return count.low64();
    return count.to_string();
}

json metrics_to_json(const Problem& pb, const Metrics& m) {
    json j;
    j["direction_changes"] = m.direction_changes;
    j["tool_changes"] = m.tool_changes;
    j["operation_changes"] = m.operation_changes;
    j["stability_index"] = m.stability_index;
    j["base_first"] = m.base_first;
    j["violations"] = m.violations;
    j["feasible_prefix"] = m.feasible_prefix;
    j["separations"] = m.separations;
    j["travel"] = m.travel;
    j["feasible"] = m.feasible;
    json steps = json::array();
    for (std::size_t k = 0; k < m.steps.size(); ++k) {
        const StepChoice& s = m.steps[k];
        json step;
        step["part"] = s.part;
        step["name"] = pb.product->part(s.part).name;
        step["direction"] = std::string(to_string(s.direction));
        step["tool"] = s.tool >= 0 ? json(pb.tool_names[static_cast<std::size_t>(s.tool)]) : json(nullptr);
        step["operation"] = pb.product->part(s.part).operation;
        step["feasible"] = s.feasible;
        step["missing_predecessors"] = s.missing_predecessors;
        step["direction_change"] = s.direction_change;
        step["tool_change"] = s.tool_change;
        step["operation_change"] = s.operation_change;
        if (pb.is_shell()) {
            step["notation"] = shell_direction_notation(pb, s.part - 1, direction_bit(s.direction), k == 0);
            step["free_notation"] = shell_direction_notation(pb, s.part - 1, s.free_directions, k == 0);
            step["role"] = std::string(to_string(pb.shell_role[static_cast<std::size_t>(s.part - 1)]));
        }
        steps.push_back(step);
    }
    j["steps"] = steps;
    return j;
}

json result_to_json(const Problem& pb, const Objective& objective, const std::string& algorithm, const SolveResult& r,
                    bool with_history) {
    json j;
    j["product"] = pb.product->name;
    j["algorithm"] = algorithm;
    j["objective"] = {{"id", objective.id},
                      {"spec", objective.spec},
                      {"formula", objective.formula},
                      {"sense", objective.sense == Sense::Minimize ? "minimize" : "maximize"}};
    j["status"] = std::string(to_string(r.status));
    j["seed"] = r.seed;
    j["sequence"] = ids_from_sequence(r.best);
    j["value"] = r.value;
    j["cost"] = r.cost;
    j["metrics"] = r.best.empty() ? json(nullptr) : metrics_to_json(pb, r.metrics);
    j["evaluations"] = r.evaluations;
    j["iterations"] = r.iterations;
    j["evaluations_to_best"] = r.evaluations_to_best;
    j["seconds"] = r.seconds;
    j["seconds_to_best"] = r.seconds_to_best;
    if (!r.message.empty()) j["message"] = r.message;
    if (r.exact) {
        const ExactSummary& e = *r.exact;
        json ex;
        ex["complete"] = e.complete;
        ex["states"] = e.states;
        ex["lower_bound"] = e.lower_bound;
        if (e.complete && e.counted) {
            ex["feasible_sequences"] = count_to_json(e.feasible_sequences);
            ex["optimal_sequences"] = count_to_json(e.optimal_sequences);
        }
        if (e.complete) ex["optimal_weighted_cost"] = e.optimal_weighted_cost;
        json list = json::array();
        for (const auto& s : e.optimal_list) list.push_back(ids_from_sequence(s));
        ex["optimal_list"] = list;
        j["exact"] = ex;
    }
    if (!r.ranked.empty()) {
        json ranked = json::array();
        for (std::size_t k = 0; k < r.ranked.size(); ++k) {
            const RankedSequence& s = r.ranked[k];
            json metrics = metrics_to_json(pb, s.metrics);
            metrics.erase("steps");
            ranked.push_back({{"rank", k + 1},
                              {"sequence", ids_from_sequence(s.sequence)},
                              {"value", s.value},
                              {"cost", s.cost},
                              {"metrics", metrics}});
        }
        j["ranked"] = ranked;
        j["ranking_proven"] = r.ranking_proven;
    }
    if (with_history) {
        json h = json::array();
        for (const auto& p : r.history)
            h.push_back(
                {{"evaluations", p.evaluations}, {"iteration", p.iteration}, {"seconds", p.seconds}, {"best_cost", p.best_cost}});
        j["history"] = h;
    }
    return j;
}

}  // namespace asmplan
